// Block type "function". An expression over signals and parameters ("expr"), compiled once at load: one rectangle of the report's flow diagrams.

#include "blocks/block_types.h"

#include "engine/expr/expression_program.h"
#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {

bool IsComparison(const ExprNode& n) {
  return n.kind == ExprNode::Kind::kBinary &&
         (n.symbol == "<" || n.symbol == "<=" || n.symbol == ">" || n.symbol == ">=");
}

class FunctionBlock : public Block {
 public:
  void SetExpression(std::unique_ptr<Expression> expression) {
    expression_ = std::move(expression);
    program_ = ExpressionProgram(*expression_);
  }

  // A switching block, `p < q ? a : b`: within a step it keeps the branch its mode chose;
  // the mode changes between steps, where p - q changes sign (located by root-finding under
  // CVODE), so that no step straddles the jump between the branches.
  void MakeSwitching() {
    const ExprNode& root = expression_->root();
    const ExprNode& condition = *root.args[0];
    condition_ = ExpressionProgram(*expression_, condition);
    left_ = ExpressionProgram(*expression_, *condition.args[0]);
    right_ = ExpressionProgram(*expression_, *condition.args[1]);
    when_true_ = ExpressionProgram(*expression_, *root.args[1]);
    when_false_ = ExpressionProgram(*expression_, *root.args[2]);
    switching_ = true;
  }

  void CalcOutput(const EvalContext& c) const override {
    if (!switching_) {
      c.y[output_slot_] = program_.Evaluate(c.y);
      return;
    }
    // Before the first mode update (the start, the trim) the condition is evaluated live.
    const double mode = c.m[mode_index_];
    const double take_true = mode < 0.0 ? condition_.Evaluate(c.y) : mode;
    c.y[output_slot_] = take_true != 0.0 ? when_true_.Evaluate(c.y) : when_false_.Evaluate(c.y);
  }
  void EmitOutput(CodeWriter& w) const override {
    const ExprNode& root = expression_->root();
    if (!switching_) {
      w.Statement(w.Y(output_slot_) + " = " + w.Expression(root) + ";");
      return;
    }
    const std::string mode = w.Mode(mode_index_);
    w.Statement(w.Y(output_slot_) + " = (" + mode + " < 0.0 ? " + w.Expression(*root.args[0]) + " : " +
                mode + ") != 0.0 ? " + w.Expression(*root.args[1]) + " : " +
                w.Expression(*root.args[2]) + ";");
  }

  // One mode when switching: -1 not yet chosen; 1 the true branch; 0 the false branch.
  int num_modes() const override { return switching_ ? 1 : 0; }
  void ResetMode(double /*t*/, const double* /*x*/, double* m) const override { m[mode_index_] = -1.0; }
  bool UpdateMode(double /*t*/, double* /*x*/, const double* y, double* m) const override {
    if (!switching_) return false;
    double& mode = m[mode_index_];
    const double before = mode;
    mode = condition_.Evaluate(y) != 0.0 ? 1.0 : 0.0;
    return before >= 0.0 && mode != before;  // the first choice follows the live value
  }
  int num_roots() const override { return switching_ ? 1 : 0; }
  void Roots(const EvalContext& c, double* g) const override {
    g[0] = left_.Evaluate(c.y) - right_.Evaluate(c.y);
  }

  std::string ExplainNonFinite(const EvalContext& c) const override {
    return expression_->ExplainNonFinite(c.y, [this](int slot) {
      for (const Input& in : inputs_)
        if (in.slot == slot) return in.name;
      return std::string("?");
    });
  }

 private:
  std::unique_ptr<Expression> expression_;
  ExpressionProgram program_;
  bool switching_ = false;
  ExpressionProgram condition_, left_, right_, when_true_, when_false_;
};

}  // namespace

std::unique_ptr<Block> MakeFunctionBlock(BlockBuilder& builder) {
  builder.AllowKeys({"expr", "switching"});
  bool switching = false;
  if (const Json* s = builder.reader().Get("switching")) {
    if (!s->is_boolean()) builder.Problem("switching", "expected true or false");
    else switching = s->get<bool>();
  }
  auto block = std::make_unique<FunctionBlock>();
  std::unique_ptr<Expression> expression = builder.CompileExpression(*block, "expr");
  if (!expression) return nullptr;
  std::string text = expression->text();
  if (switching) {
    const ExprNode& root = expression->root();
    if (root.kind != ExprNode::Kind::kConditional || !IsComparison(*root.args[0])) {
      builder.Problem("switching", "a switching block's expression must be a comparison choosing "
                                   "between two branches, 'p < q ? a : b' (also <=, >, >=)");
      return nullptr;
    }
  }
  block->SetExpression(std::move(expression));
  if (switching) block->MakeSwitching();
  builder.Finish(*block);
  block->mutable_info().label = text;
  return block;
}

}  // namespace skidflow
