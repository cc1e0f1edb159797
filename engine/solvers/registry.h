// The solvers by name: the one place that knows which steppers exist and what their settings
// names mean, for the case reader, the command line and the simulation alike.
#pragma once

#include <memory>
#include <string>

#include "engine/solvers/stepper.h"

namespace skidflow {

bool IsLinearSolverName(const std::string& name);  // "auto", "small_lu" or "klu"
bool IsRtolReferenceName(const std::string& name);  // "largest" or "current"

// Throws std::invalid_argument for an unknown solver or linear solver name.
std::unique_ptr<Stepper> MakeStepper(const StepperSettings& settings, int size);

}  // namespace skidflow
