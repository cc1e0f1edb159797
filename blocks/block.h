// The primitive block: one node of a diagram, usually one numbered equation of the report.
//
// A block reads signals and writes one output signal, all held in the model's flat signal
// array `y`; a block with state (integrators, lags) owns a slice of the state vector `x` and
// writes its derivative into `xdot`. It declares for each input whether its output depends on
// that input directly (feedthrough). Only feedthrough edges enter the schedule, so a block
// whose output depends only on its state or mode (an integrator, a lag, a relay) breaks an
// algebraic loop, as an integrator did on the analog patchboard.
//
// Modes (a relay's on/off, a clamp's active limit, a step source's before/after) change only
// in UpdateMode, which the simulation calls between accepted steps, never inside a step's
// stages: within a step every block is a smooth function of t and x.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace skidflow {

class CodeWriter;  // engine/expr/code_writer.h

struct EvalContext {
  double t;
  const double* x;  // all states
  double* xdot;     // all state derivatives
  double* y;        // all signals
};

// What a block is, where it came from, and what the report says of it.
struct BlockInfo {
  std::string id;          // unique in its diagram; by convention the equation number
  std::string eq;          // equation number (defaults to id)
  std::string type;        // registry name: "function", "integrator", ...
  std::string instance;    // module instance in the case ("" for a lone diagram)
  std::string output;      // global name of the output signal
  std::string provenance;  // seed, reading, reconstructed (or "" for examples)
  std::string reason;      // why, when provenance is not seed
  std::string unchecked;   // reason its dimensions are not checked, or ""
  std::string label;       // what a drawing shows: the expression, the table, the limits
  Location where;          // file and JSON pointer of the block
};

class Block {
 public:
  struct Input {
    std::string name;  // global signal name
    int slot;
    bool feedthrough;
  };

  virtual ~Block() = default;

  const BlockInfo& info() const { return info_; }
  BlockInfo& mutable_info() { return info_; }
  const std::vector<Input>& inputs() const { return inputs_; }
  int output_slot() const { return output_slot_; }
  virtual int num_states() const { return 0; }
  int state_index() const { return state_index_; }
  void set_state_index(int index) { state_index_ = index; }
  // True for blocks whose drawing is an integrator triangle.
  virtual bool draws_as_integrator() const { return false; }

  // Writes y[output_slot()] from the inputs, the block's state and its mode.
  virtual void CalcOutput(const EvalContext& c) const = 0;
  // Writes xdot for the block's states. Called after every CalcOutput of the evaluation.
  virtual void CalcDerivative(const EvalContext& /*c*/) const {}
  // The same two as C++ statements for native evaluation (engine/expr/code_writer.h): each must
  // compute exactly what CalcOutput and CalcDerivative compute, operation for operation.
  virtual void EmitOutput(CodeWriter& w) const = 0;
  virtual void EmitDerivative(CodeWriter& /*w*/) const {}
  // Writes the block's initial states (x points at the block's first state).
  virtual void InitialState(double* /*x*/) const {}
  // Overrides the initial value of the (single) state; false if the block has no state.
  virtual bool SetInitialValue(double /*value*/) { return false; }
  // Restores the mode a run starts in (t is the start time).
  virtual void ResetMode(double /*t*/) {}
  // Between steps: sets the mode from the current signals (and may project the state back
  // inside a limit). Returns true if the mode changed, so that the derivative must be
  // evaluated again and a multistep solver restarted; a projection alone does not count.
  virtual bool UpdateMode(double /*t*/, double* /*x*/, const double* /*y*/) { return false; }
  // Switching functions, for solvers that locate mode changes by root-finding (CVODE): each
  // changes sign where UpdateMode would switch the mode, given the present mode. Written
  // from the signals of an evaluation at the point asked.
  virtual int num_roots() const { return 0; }
  virtual void Roots(const EvalContext& /*c*/, double* /*g*/) const {}
  // Whether UpdateMode and NextBreakpoint do anything, so that the simulation asks only
  // those blocks between steps.
  virtual bool has_modes() const { return false; }
  virtual bool has_breakpoints() const { return false; }
  // The earliest time after t at which the block changes abruptly by itself (a step
  // source's switching time), so that the solver can land on it; infinity if none.
  virtual double NextBreakpoint(double /*t*/) const { return std::numeric_limits<double>::infinity(); }
  // Why the output is not finite at these signals: names the sub-expression or the inputs.
  virtual std::string ExplainNonFinite(const EvalContext& c) const;

 protected:
  // Builders fill these.
  BlockInfo info_;
  std::vector<Input> inputs_;
  int output_slot_ = -1;
  int state_index_ = -1;

  friend class BlockBuilder;
};

}  // namespace skidflow
