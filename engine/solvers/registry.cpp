#include "engine/solvers/registry.h"

#include <stdexcept>

#include "engine/solvers/cvode/cvode_stepper.h"
#include "engine/solvers/dopri5.h"
#include "engine/solvers/rk4.h"

namespace skidflow {

bool IsLinearSolverName(const std::string& name) { return name == "auto" || name == "small_lu" || name == "klu"; }

bool IsRtolReferenceName(const std::string& name) { return name == "largest" || name == "current"; }

std::unique_ptr<Stepper> MakeStepper(const StepperSettings& settings, int size) {
  if (!IsRtolReferenceName(settings.rtol_relative_to))
    throw std::invalid_argument("unknown rtol reference '" + settings.rtol_relative_to + "' (known: largest, current)");
  if (!IsLinearSolverName(settings.linear_solver))
    throw std::invalid_argument("unknown linear solver '" + settings.linear_solver + "' (known: auto, small_lu, klu)");
  if (settings.solver == "rk4") {
    if (!(settings.dt > 0.0)) throw std::invalid_argument("the rk4 solver needs a positive step dt");
    return std::make_unique<Rk4Stepper>(settings.dt, size);
  }
  if (settings.solver == "dopri5") return std::make_unique<Dopri5Stepper>(settings, size);
  if (settings.solver == "cvode") return std::make_unique<CvodeStepper>(settings, size);
  throw std::invalid_argument("unknown solver '" + settings.solver + "' (known: rk4, dopri5, cvode)");
}

}  // namespace skidflow
