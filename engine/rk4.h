// Classical fourth-order Runge-Kutta with a fixed step.
#pragma once

#include "engine/stepper.h"

namespace skidflow {

class Rk4Stepper : public Stepper {
 public:
  Rk4Stepper(double dt, int size);
  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
            double t_limit) override;

 private:
  double dt_;
  std::vector<double> k2_, k3_, k4_, stage_;
};

}  // namespace skidflow
