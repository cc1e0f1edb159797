// Static equilibrium at the start of a run (the idea of the report's Figure 23: start on the
// gear, not above it). Newton's method on the model itself: the initial values of chosen
// states (positions) are varied until the derivatives of other chosen states (velocities)
// vanish, i.e. the accelerations are zero with every rate as the case set it.
#pragma once

#include <string>
#include <vector>

#include "engine/model/model.h"

namespace skidflow {

struct TrimProblem {
  std::vector<int> vary;  // state indices whose values are solved for
  std::vector<int> zero;  // state indices whose derivatives must vanish
};

// Resolves signal names to the states of integrator-type blocks; throws InputError naming
// any that is not a state.
TrimProblem ResolveTrim(const Model& model, const std::vector<std::string>& vary,
                        const std::vector<std::string>& zero, const Location& where);

// Solves in place from `x`, evaluating with the run's modes (its signals are overwritten);
// returns the number of Newton iterations. Throws SimulationError with the residuals if it
// does not converge.
int Trim(const Model& model, RunState& state, const TrimProblem& problem, double t, std::vector<double>& x);

}  // namespace skidflow
