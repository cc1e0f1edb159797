// The linked model: every block of every module instance in one evaluation order, over one
// flat signal array and one flat state vector. Built by Link (engine/model/linker.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/block.h"
#include "engine/expr/expression.h"
#include "engine/core/units.h"

namespace skidflow {

// Another way to compute what the blocks compute: Model::Evaluate calls it in place of the
// blocks one by one (engine/run/native_evaluation.h implements it with compiled code).
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Writes every signal into y and every state derivative into xdot at (t, x), exactly as
  // the blocks evaluated in order would.
  virtual void Evaluate(double t, const double* x, double* xdot, double* y) const = 0;
  // Whether the evaluator was made for this run (false if it was found ready, e.g. cached).
  virtual bool made_now() const = 0;
};

struct SignalInfo {
  std::string name;  // global name
  Unit unit;         // the producer's declared unit (values are held in internal units)
  std::string description;
  int producer = -1;      // index into Model::blocks(); -1 for an open (external) input
  std::string instance;   // instance of the producer ("" for external)
  bool interface = false;  // an interface signal of some module
};

struct InstanceInfo {
  std::string name;
  std::string diagram_path, diagram_name, title, source;
  std::vector<std::string> inputs, outputs;  // global names of its interface signals
};

class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  int num_signals() const { return static_cast<int>(signals_.size()); }
  int num_states() const { return num_states_; }
  const std::vector<SignalInfo>& signals() const { return signals_; }
  // In evaluation (topological) order.
  const std::vector<std::unique_ptr<Block>>& blocks() const { return blocks_; }
  const std::vector<InstanceInfo>& instances() const { return instances_; }
  // -1 if there is no such signal.
  int FindSignal(const std::string& name) const;
  const Block* FindBlock(const std::string& instance, const std::string& id) const;
  // A global signal as an expression binding (for stop conditions, guesses, metrics); nothing
  // if there is no such signal.
  std::optional<Expression::Binding> BindSignal(const std::string& name) const;

  void InitialState(double* x) const;
  void ResetModes(double t);
  // Evaluates every block at (t, x): signals into y(), derivatives into xdot.
  void Evaluate(double t, const double* x, double* xdot);
  // From now on Evaluate runs this evaluator (compiled code: UseNativeEvaluation,
  // engine/run/native_evaluation.h) instead of the blocks one by one; nullptr returns to the
  // blocks. Diagnostics and per-block evaluation always use the blocks.
  void UseEvaluator(std::shared_ptr<const Evaluator> evaluator) { evaluator_ = std::move(evaluator); }
  bool evaluates_natively() const { return evaluator_ != nullptr; }
  bool native_compiled_now() const { return evaluator_ && evaluator_->made_now(); }
  const double* y() const { return y_.data(); }
  double* mutable_y() { return y_.data(); }
  // Between steps, with y() evaluated at (t, x): lets every block with modes switch.
  // Returns true if a mode or a state changed (the derivative must then be evaluated again).
  bool UpdateModes(double t, double* x);
  // The switching functions of all blocks (Block::Roots), from the signals of the last
  // evaluation, which must have been at (t, x).
  int num_roots() const { return num_roots_; }
  void Roots(double t, const double* x, double* g);
  // The earliest block breakpoint after t (infinity if none).
  double NextBreakpoint(double t) const;
  // Evaluates block by block at (t, x) and describes the first block whose output or
  // derivative is not finite, with its inputs; "" if everything is finite.
  std::string DiagnoseNonFinite(double t, const double* x);
  // Evaluates one block alone with its inputs set to `inputs` (global name, internal value);
  // states are those of `x` (or zero). For per-equation tests. Throws on an unknown name.
  double EvaluateBlock(const Block& block, const std::vector<std::pair<std::string, double>>& inputs,
                       double t = 0.0, const std::vector<double>& x = {});
  // The derivative a stateful block writes when evaluated as above.
  double EvaluateBlockDerivative(const Block& block,
                                 const std::vector<std::pair<std::string, double>>& inputs,
                                 const std::vector<double>& x);

  long evaluations() const { return evaluations_; }
  // A one-line description of a block for messages: "block 1.9 (eq 1.9) of brake, TBT".
  static std::string Describe(const Block& block);

 private:
  friend class Linker;
  std::vector<SignalInfo> signals_;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<Block*> stateful_;
  std::vector<Block*> moded_;  // blocks with modes, in order
  std::vector<Block*> timed_;  // blocks with breakpoints
  std::vector<const Block*> rooted_;  // blocks with switching functions
  int num_roots_ = 0;
  std::vector<InstanceInfo> instances_;
  std::vector<double> y_;
  std::shared_ptr<const Evaluator> evaluator_;
  int num_states_ = 0;
  long evaluations_ = 0;
};

}  // namespace skidflow
