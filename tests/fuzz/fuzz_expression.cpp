// libFuzzer target: the expression language (engine/expr/expression.h) on any text: parse,
// resolve every name (a name starting with a capital is a signal in inches, any other a
// constant 2 s), infer the dimension, evaluate, fold and compile. Syntax and dimension errors
// (std::invalid_argument) are answers; anything else is a finding.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/expr/expression.h"
#include "engine/expr/expression_program.h"

using namespace skidflow;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<double> signals(8, 0.5);
  try {
    Expression expr(text);
    (void)expr.Names();
    const Dimension inch = ParseUnit("in").dimension, second = ParseUnit("s").dimension;
    int next_slot = 0;
    std::vector<std::string> unknown = expr.Resolve([&](const std::string& name) {
      Expression::Binding b;
      if (std::isupper(static_cast<unsigned char>(name[0]))) {
        b.is_signal = true;
        b.slot = next_slot++ % static_cast<int>(signals.size());
        b.dimension = inch;
      } else {
        b.value = 2.0;
        b.dimension = second;
      }
      return std::optional<Expression::Binding>(b);
    });
    if (!unknown.empty()) return 0;
    (void)expr.InferDimension();
    (void)EvaluateTree(expr.root(), signals.data());
    (void)expr.ExplainNonFinite(signals.data(), [](int slot) { return std::to_string(slot); });
    expr.FoldConstants();
    ExpressionProgram program(expr);
    (void)program.Evaluate(signals.data());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
