#include "engine/expr/compile.h"

#include <stdexcept>

namespace skidflow {

CompiledExpression CompileExpression(const std::string& text, const CompileRules& rules) {
  using Failure = CompiledExpression::Failure;
  CompiledExpression c;
  auto fail = [&](Failure failure, std::string problem) {
    c.failure = failure;
    c.problem = std::move(problem);
    return std::move(c);
  };
  try {
    c.expression = std::make_unique<Expression>(text);
  } catch (const std::invalid_argument& e) {  // ExpressionSyntaxError, and its length limit
    return fail(Failure::kSyntax, e.what());
  }
  c.unknown = c.expression->Resolve(rules.resolve);
  if (!c.unknown.empty()) return fail(Failure::kUnknownNames, "");
  if (rules.dimensions != CompileRules::Dimensions::kSkip) {
    try {
      c.dimension = c.expression->InferDimension();
    } catch (const DimensionError& e) {
      return fail(Failure::kDimension, e.what());
    }
    if (rules.dimensions == CompileRules::Dimensions::kExpect && !c.dimension.any &&
        c.dimension.dimension != rules.expected)
      return fail(Failure::kMismatch, "'" + text + "' has dimension " + c.dimension.dimension.ToString() + " but " +
                                          rules.expected_is);
  }
  if (!rules.fold) return c;
  c.expression->FoldConstants();
  if (!rules.program) return c;
  try {
    c.program = ExpressionProgram(*c.expression);
  } catch (const std::invalid_argument& e) {  // deeper than the machine's stack
    return fail(Failure::kProgram, e.what());
  }
  return c;
}

}  // namespace skidflow
