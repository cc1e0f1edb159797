// Classical fourth-order Runge-Kutta with a fixed step.
#pragma once

#include "engine/solvers/stepper.h"

namespace skidflow {

class Rk4Stepper : public Stepper {
 public:
  Rk4Stepper(double dt, int size);
  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
            double t_limit) override;

 private:
  double dt_;
  // Times are t_base_ + k*dt_ from the last point not reached by a whole step (the start, a
  // breakpoint), so that rounding does not accumulate in t.
  double t_base_ = 0.0, t_last_ = 0.0;
  long k_ = 0;
  std::vector<double> k2_, k3_, k4_, stage_;
};

}  // namespace skidflow
