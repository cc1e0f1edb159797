// Dormand-Prince 5(4) with error control (Hairer, Norsett & Wanner, Solving ODEs I, II.4-II.5):
// fifth-order solution, embedded fourth-order error estimate, first-same-as-last; a step
// across a switching root is cut back to the root (engine/solvers/event_locator.h).
#pragma once

#include "engine/solvers/event_locator.h"
#include "engine/solvers/stepper.h"

namespace skidflow {

class Dopri5Stepper : public Stepper {
 public:
  Dopri5Stepper(const StepperSettings& settings, int size);
  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
            double t_limit) override;
  void Restart() override {
    h_ = 0.0;
    events_.Forget();
  }

 private:
  // One accepted step to t_limit at the latest.
  void Advance(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f, double t_limit);
  double InitialStep(OdeSystem& system, double t, const std::vector<double>& x,
                     const std::vector<double>& f, double h_max);
  double ErrorNorm(const std::vector<double>& x0, const std::vector<double>& x1) const;

  StepperSettings settings_;
  double h_ = 0.0;  // proposed next step; 0 before the first
  std::vector<double> k2_, k3_, k4_, k5_, k6_, k7_, stage_, x5_, error_;
  EventLocator events_;  // a step across a switching root ends at the root
};

}  // namespace skidflow
