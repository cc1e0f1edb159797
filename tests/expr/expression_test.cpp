#include <catch2/catch.hpp>
#include <cmath>

#include "engine/expr/expression.h"
#include "engine/expr/expression_program.h"

using namespace skidflow;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
// Compiles `text` over signals a = y[0], b = y[1], c = y[2] and a parameter k = 10 and
// evaluates both the compiled program and the tree; the two must agree.
double Eval(const std::string& text, std::vector<double> y) {
  Expression e(text);
  auto unknown = e.Resolve([](const std::string& n) -> std::optional<Expression::Binding> {
    if (n == "a") return Expression::Binding{true, 0, 0, Dimension()};
    if (n == "b") return Expression::Binding{true, 0, 1, Dimension()};
    if (n == "c") return Expression::Binding{true, 0, 2, Dimension()};
    if (n == "k") return Expression::Binding{false, 10.0, -1, Dimension()};
    return std::nullopt;
  });
  REQUIRE(unknown.empty());
  double tree = EvaluateTree(e.root(), y.data());
  e.FoldConstants();
  double compiled = ExpressionProgram(e).Evaluate(y.data());
  if (std::isnan(tree)) CHECK(std::isnan(compiled));
  else CHECK(compiled == tree);
  return compiled;
}
}  // namespace

TEST_CASE("expressions follow the usual precedence", "[expression]") {
  std::vector<double> y{2, 3, -4};
  CHECK(Eval("a + b * c", y) == 2 + 3 * -4);
  CHECK(Eval("(a + b) * c", y) == (2 + 3) * -4);
  CHECK(Eval("-a^2", y) == -4);       // ^ binds tighter than unary minus
  CHECK(Eval("a^b^2", y) == 512);     // right-associative: 2^(3^2)
  CHECK(Eval("a - b - c", y) == 2 - 3 + 4);
  CHECK(Eval("k / a / b", y) == 10.0 / 2 / 3);
  CHECK(Eval("a < b && b < c", y) == 0);
  CHECK(Eval("a < b || b < c", y) == 1);
  CHECK(Eval("a < b and not (b < c)", y) == 1);
  CHECK(Eval("a >= 2 ? b : c", y) == 3);
  CHECK(Eval("a > 2 ? b : c > 0 ? 1 : -1", y) == -1);
  CHECK(Eval("a == 2", y) == 1);
  CHECK(Eval("a != 2", y) == 0);
}

TEST_CASE("expression functions give their textbook values", "[expression]") {
  std::vector<double> y{0.5, -2, 9};
  CHECK(Eval("abs(b)", y) == 2);
  CHECK(Eval("sign(b) + sign(0*a) + sign(a)", y) == 0);
  CHECK(Eval("sqrt(c)", y) == 3);
  CHECK_THAT(Eval("exp(a)", y), WithinRel(std::exp(0.5), 1e-15));
  CHECK_THAT(Eval("log(c)", y), WithinRel(std::log(9.0), 1e-15));
  CHECK(Eval("min(a, b, c)", y) == -2);
  CHECK(Eval("max(a, b, c)", y) == 9);
  CHECK_THAT(Eval("atan2(a, a)", y), WithinRel(std::atan(1.0), 1e-15));
  CHECK(Eval("clamp(c, b, a)", y) == 0.5);
  CHECK(Eval("if(a > 0, k, 0)", y) == 10);
  CHECK(Eval("hypot(3, 4)", y) == 5);
  CHECK_THAT(Eval("sin(pi/6) + cos(0)", y), WithinRel(1.5, 1e-15));
  CHECK(Eval("pow(c, 0.5)", y) == 3);
}

TEST_CASE("a number with a unit is converted at load", "[expression][units]") {
  Expression e("1[ft/s]");
  CHECK(e.root().value == 12.0);  // in/s
  CHECK(e.root().dim.dimension == Dimension::Length() / Dimension::Time());
  CHECK_THROWS_WITH(Expression("1[furlong]"), Contains("unknown unit 'furlong'"));
}

TEST_CASE("syntax errors give the position in the expression", "[expression][bad-input]") {
  CHECK_THROWS_WITH(Expression("a * (b + c"), Contains("position 11") && Contains("expected ')'"));
  CHECK_THROWS_WITH(Expression("a + * b"), Contains("position 5") && Contains("unexpected '*'"));
  CHECK_THROWS_WITH(Expression("foo(a)"), Contains("unknown function 'foo'") && Contains("position 1"));
  CHECK_THROWS_WITH(Expression("atan2(a)"), Contains("atan2 takes 2 argument(s), got 1"));
  CHECK_THROWS_WITH(Expression("a b"), Contains("position 3") && Contains("unexpected 'b'"));
  CHECK_THROWS_WITH(Expression("  "), Contains("the expression is empty"));
  CHECK_THROWS_WITH(Expression("a ? b"), Contains("expected ':'"));
}

TEST_CASE("an expression lists its names once each, in order", "[expression]") {
  Expression e("FB*MUBS + 2*FB - pi*RBT");
  CHECK(e.Names() == std::vector<std::string>{"FB", "MUBS", "RBT"});
}

TEST_CASE("a non-finite value is explained by its innermost cause", "[expression]") {
  Expression e("k * a / b");
  e.Resolve([](const std::string& n) -> std::optional<Expression::Binding> {
    if (n == "a") return Expression::Binding{true, 0, 0, Dimension()};
    if (n == "b") return Expression::Binding{true, 0, 1, Dimension()};
    return Expression::Binding{false, 2.0, -1, Dimension()};
  });
  std::vector<double> y{1.0, 0.0};
  std::string why = e.ExplainNonFinite(y.data(), [](int slot) { return slot == 0 ? std::string("a") : std::string("b"); });
  CHECK_THAT(why, Contains("'k * a / b' divides by zero") && Contains("'b' = 0"));
}

TEST_CASE("constant powers compile to exact forms without pow", "[expression]") {
  // x^0.5 = sqrt(x), x^0.25 = sqrt(sqrt(x)), x^3 = x*x*x, x^-1 = 1/x: the same values as pow
  // to the last bit or two.
  for (const char* text : {"a^0.5", "a^0.25", "a^3", "a^-1", "a^2", "a^1.7"}) {
    INFO(text);
    Expression e(text);
    e.Resolve([](const std::string&) -> std::optional<Expression::Binding> { return Expression::Binding{true, 0, 0, Dimension()}; });
    std::vector<double> y{2.7};
    double tree = EvaluateTree(e.root(), y.data());
    CHECK_THAT(ExpressionProgram(e).Evaluate(y.data()), WithinRel(tree, 4e-16));
  }
}
