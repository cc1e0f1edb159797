#include "blocks/function.h"

#include "engine/native_code.h"

#include "engine/expression_program.h"

namespace skidflow {

namespace {
class FunctionBlock : public Block {
 public:
  void SetExpression(std::unique_ptr<Expression> expression) {
    expression_ = std::move(expression);
    program_ = ExpressionProgram(*expression_);
  }

  void CalcOutput(const EvalContext& c) const override {
    c.y[output_slot_] = program_.Evaluate(c.y);
  }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = " + w.Expression(expression_->root()) + ";");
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
};
}  // namespace

std::unique_ptr<Block> MakeFunctionBlock(BlockBuilder& builder) {
  builder.AllowKeys({"expr"});
  auto block = std::make_unique<FunctionBlock>();
  std::unique_ptr<Expression> expression = builder.CompileExpression(*block, "expr");
  if (!expression) return nullptr;
  std::string text = expression->text();
  block->SetExpression(std::move(expression));
  builder.Finish(*block);
  block->mutable_info().label = text;
  return block;
}

}  // namespace skidflow
