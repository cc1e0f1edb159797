// The solvers by name: the one place that knows which steppers exist and which names the
// settings that choose among them take, for the case reader, the command line, --help and the
// simulation alike.
//
// The settings keep these names as text (StepperSettings::solver = "cvode") rather than as
// enums: they come from text (a case, a flag) and go back to text (the summary, messages), and
// only the factory and the CVODE stepper branch on them. Each list below is the one spelling
// of its names: validating, listing a name in a message or in --help all read it, and
// MakeStepper refuses a name not in it.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "engine/solvers/stepper.h"

namespace skidflow {

// A name a setting may take, and what it means (one line for --help).
struct NamedChoice {
  std::string_view name;
  std::string_view help;
};
using NameTable = std::span<const NamedChoice>;

NameTable SolverNames();          // rk4, dopri5, cvode
NameTable LinearSolverNames();    // auto, small_lu, klu
NameTable RtolReferenceNames();   // largest, current
NameTable EvaluationNames();      // interpreted, native

bool IsNameIn(NameTable table, std::string_view name);
// "rk4, dopri5 or cvode"; quoted: "\"rk4\", \"dopri5\" or \"cvode\"" (as JSON writes them).
std::string NameList(NameTable table, bool quoted = false);

// Whether the solver's dt is its fixed step (rk4) rather than its first step (dopri5, cvode:
// chosen automatically where dt is 0). A dt written for one meaning is no value for the other.
bool DtIsFixedStep(std::string_view solver);

// Throws std::invalid_argument for an unknown solver, linear solver or rtol reference name,
// and for rk4 without a positive dt.
std::unique_ptr<Stepper> MakeStepper(const StepperSettings& settings, int size);

}  // namespace skidflow
