// SUNDIALS CVODE's variable-order BDF with a dense Newton solver (difference-quotient
// Jacobian), for stiff models: the hydraulics' orifices near zero pressure drop and the
// stiff friction regions make explicit steps tiny. Steps one internal CVODE step at a time
// so that the simulation can switch modes, record and test the stop condition between steps.
#pragma once

#include <exception>
#include <memory>

#include "engine/stepper.h"

namespace skidflow {

class CvodeStepper : public Stepper {
 public:
  CvodeStepper(const StepperSettings& settings, int size);
  ~CvodeStepper() override;
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;

  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
            double t_limit) override;
  // After a mode change or a state projection the history is invalid: start anew.
  void Restart() override { restart_ = true; }

  struct Impl;  // the SUNDIALS objects; public only so that the C callback can name it

 private:
  std::unique_ptr<Impl> impl_;
  StepperSettings settings_;
  bool restart_ = true;
  long extra_evaluations_ = 0;
  long base_steps_ = 0, base_failures_ = 0, base_evaluations_ = 0;
};

}  // namespace skidflow
