#include "engine/solvers/registry.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/solvers/cvode/cvode_stepper.h"
#include "engine/solvers/dopri5.h"
#include "engine/solvers/rk4.h"

namespace skidflow {

namespace {

constexpr std::array<NamedChoice, 3> kSolvers{{
    {"rk4", "classical Runge-Kutta, the fixed step dt"},
    {"dopri5", "Dormand-Prince 5(4), adaptive to rtol and atol"},
    {"cvode", "SUNDIALS' BDF with Newton iterations, for stiff models"},
}};
// "auto"'s limit is kSmallLuLimit's, said once.
const std::string kAutoHelp = "small_lu up to " + std::to_string(kSmallLuLimit) + " states, klu above";
const std::array<NamedChoice, 3> kLinearSolvers{{
    {"auto", kAutoHelp},
    {"small_lu", "this project's sparse LU, for small systems"},
    {"klu", "SuiteSparse's KLU"},
}};
constexpr std::array<NamedChoice, 2> kRtolReferences{{
    {"largest", "each state's largest magnitude so far"},
    {"current", "each state's magnitude now, SUNDIALS' own weights"},
}};
constexpr std::array<NamedChoice, 2> kEvaluations{{
    {"interpreted", "block by block"},
    {"native", "compiled by the system's C++ compiler and cached; the same numbers, faster"},
}};

}  // namespace

NameTable SolverNames() { return kSolvers; }
NameTable LinearSolverNames() { return kLinearSolvers; }
NameTable RtolReferenceNames() { return kRtolReferences; }
NameTable EvaluationNames() { return kEvaluations; }

bool IsNameIn(NameTable table, std::string_view name) {
  for (const NamedChoice& c : table)
    if (c.name == name) return true;
  return false;
}

std::string NameList(NameTable table, bool quoted) {
  std::string out;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0) out += i + 1 == table.size() ? " or " : ", ";
    std::string name(table[i].name);
    out += quoted ? "\"" + name + "\"" : name;
  }
  return out;
}

bool DtIsFixedStep(std::string_view solver) { return solver == "rk4"; }

std::unique_ptr<Stepper> MakeStepper(const StepperSettings& settings, int size) {
  if (!IsNameIn(RtolReferenceNames(), settings.rtol_relative_to))
    throw std::invalid_argument("unknown rtol reference '" + settings.rtol_relative_to + "' (known: " +
                                NameList(RtolReferenceNames()) + ")");
  if (!IsNameIn(LinearSolverNames(), settings.linear_solver))
    throw std::invalid_argument("unknown linear solver '" + settings.linear_solver + "' (known: " +
                                NameList(LinearSolverNames()) + ")");
  if (settings.solver == "rk4") {
    if (!(settings.dt > 0.0)) throw std::invalid_argument("the rk4 solver needs a positive step dt");
    return std::make_unique<Rk4Stepper>(settings.dt, size);
  }
  if (settings.solver == "dopri5") return std::make_unique<Dopri5Stepper>(settings, size);
  if (settings.solver == "cvode") return std::make_unique<CvodeStepper>(settings, size);
  throw std::invalid_argument("unknown solver '" + settings.solver + "' (known: " + NameList(SolverNames()) + ")");
}

}  // namespace skidflow
