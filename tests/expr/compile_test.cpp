// The one compile path of an expression (engine/expr/compile.h): its stages run in order and
// stop at the first that fails. The values are hand calculations of the expressions.
#include <catch2/catch.hpp>

#include "engine/expr/compile.h"

using namespace skidflow;
using Catch::Matchers::Contains;
using Failure = CompiledExpression::Failure;

namespace {

// P, a parameter of 3 (dimensionless); S, a signal in slot 1 of dimension length.
CompileRules Rules(int* calls = nullptr) {
  CompileRules rules;
  rules.resolve = [calls](const std::string& name) -> std::optional<Expression::Binding> {
    if (calls) ++*calls;
    if (name == "P") return Expression::Binding{false, 3.0, -1, Dimension()};
    if (name == "S") return Expression::Binding{true, 0.0, 1, Dimension::Length()};
    return std::nullopt;
  };
  return rules;
}

}  // namespace

TEST_CASE("an expression compiles to a program that evaluates it", "[expr][compile]") {
  CompileRules rules = Rules();
  rules.dimensions = CompileRules::Dimensions::kExpect;
  rules.expected = Dimension::Length();
  rules.expected_is = "a length is needed";
  CompiledExpression c = CompileExpression("P*S + 2*P*S", rules);
  REQUIRE(c.ok());
  const double signals[] = {0.0, 5.0};
  CHECK(c.program.Evaluate(signals) == 45.0);  // 3*5 + 2*3*5
  CHECK(c.dimension.dimension == rules.expected);
}

TEST_CASE("the compile path stops at its first failing stage", "[expr][compile][bad-input]") {
  SECTION("syntax: the names are not resolved") {
    int calls = 0;
    CompiledExpression c = CompileExpression("P +* S", Rules(&calls));
    CHECK(c.failure == Failure::kSyntax);
    CHECK(calls == 0);
    CHECK_FALSE(c.problem.empty());
  }
  SECTION("unknown names: every one, in order, the message left to the caller") {
    CompiledExpression c = CompileExpression("Q + S + R", Rules());
    CHECK(c.failure == Failure::kUnknownNames);
    CHECK(c.unknown == std::vector<std::string>{"Q", "R"});
    CHECK(c.problem.empty());
  }
  SECTION("an inhomogeneous sum") {
    CompiledExpression c = CompileExpression("S + P", Rules());
    CHECK(c.failure == Failure::kDimension);
    CHECK_THAT(c.problem, Contains("S + P"));
  }
  SECTION("another dimension than the expected one") {
    CompileRules rules = Rules();
    rules.dimensions = CompileRules::Dimensions::kExpect;
    rules.expected_is = "the parameter is declared 1";
    CompiledExpression c = CompileExpression("2*S", rules);
    CHECK(c.failure == Failure::kMismatch);
    CHECK_THAT(c.problem, Contains("'2*S' has dimension") && Contains("but the parameter is declared 1"));
  }
  SECTION("a bare 0 fits any expected dimension") {
    CompileRules rules = Rules();
    rules.dimensions = CompileRules::Dimensions::kExpect;
    rules.expected = Dimension::Length();
    CHECK(CompileExpression("0", rules).ok());
  }
}

TEST_CASE("an unchecked expression is not inferred, and a constant may stay unfolded", "[expr][compile]") {
  CompileRules rules = Rules();
  rules.dimensions = CompileRules::Dimensions::kSkip;
  CHECK(CompileExpression("S + P", rules).ok());  // inhomogeneous, but not checked
  CompileRules constant = Rules();
  constant.fold = false;
  CompiledExpression c = CompileExpression("P^2 + 1", constant);
  REQUIRE(c.ok());
  CHECK(c.expression->root().kind == ExprNode::Kind::kBinary);  // the tree as parsed
  CHECK(c.expression->ConstantValue() == 10.0);                  // 3^2 + 1
  CHECK(c.program.size() == 0);                                  // no program without folding
}
