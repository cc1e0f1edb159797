// The linear model of a linked model about an operating point (issue: compatibility
// analysis): x' = A x + B u, y = C x + D u, in deviations from the point, for inputs and
// outputs named by the user. Any signal may be an input: its perturbation is added where the
// signal is produced, so that every block reading it sees it (as the report's analog sine
// tests injected a signal into the patchboard). Any signal may be an output.
//
// The Jacobians are central differences, evaluated block by block with the modes (relays,
// stick/slip branches, limited-integrator clamps) frozen as they are at the point: the
// linear model is that of the present mode, and says so. Differencing rule: for state j the
// step is h_j = eps^(1/3) * max(|x_j|, s_j), s_j the state's scale (given by the caller, else
// 1 in internal units), which balances the truncation error (h^2) against the rounding error
// (eps/h) of the quotient; for an input, the same rule with the signal's value at the point.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "engine/core/units.h"
#include "engine/model/model.h"
#include "engine/model/run_state.h"

namespace skidflow {

struct LinearSignal {
  std::string name;      // global name: a state's integrator output, or any signal
  std::string instance;  // the module instance that produces it ("" for an open input)
  Unit unit;             // its declared unit; matrices are in internal units
  int slot = -1;         // in the model's signal array
  double value = 0.0;    // at the operating point, internal units
  double step = 0.0;     // the differencing step used, internal units
};

struct LinearModel {
  double t = 0.0;  // time of the operating point
  std::vector<LinearSignal> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;  // internal units
};

// Linearizes `model` about (t, x) with the modes of `state` (a run's, as it left them, or a
// new one's). `inputs` and `outputs` are global signal names; `scale` (may be empty) gives each
// state's magnitude scale for the steps. Throws InputError naming any unknown signal. The
// state's signals are left as they are at the point; open inputs keep the values they have in
// it.
LinearModel Linearize(const Model& model, RunState& state, double t, const std::vector<double>& x,
                      const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                      const std::vector<double>& scale = {});

}  // namespace skidflow
