// Classical fourth-order Runge-Kutta with a fixed step, cut short at a switching root
// (engine/solvers/event_locator.h); the next step goes on to the grid point it was bound for.
#pragma once

#include "engine/solvers/event_locator.h"
#include "engine/solvers/stepper.h"

namespace skidflow {

class Rk4Stepper : public Stepper {
 public:
  Rk4Stepper(double dt, int size);
  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
            double t_limit) override;
  void Restart() override { events_.Forget(); }

 private:
  double dt_;
  // One step to t_limit at the latest.
  void Advance(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f, double t_limit);
  // Times are t_base_ + k*dt_ from the last point not reached by a whole step (the start, a
  // breakpoint), so that rounding does not accumulate in t; rebase_: count from the present t.
  double t_base_ = 0.0, t_last_ = 0.0;
  long k_ = 0;
  bool rebase_ = true;
  std::vector<double> k2_, k3_, k4_, stage_;
  EventLocator events_;  // a step across a switching root ends at the root
};

}  // namespace skidflow
