// The dimension checker: every function block is proved homogeneous at load, and the message
// names the equation, the sub-expression and both dimensions.
#include <catch2/catch.hpp>

#include "engine/report/summary.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {
const char* kParameters = R"(
  "HB1": {"value": 0.05, "unit": "1", "source": "report 1.5"},
  "RBI": {"value": 4.40, "unit": "in", "source": "report 1.5"},
  "RBO": {"value": 8.25, "unit": "in", "source": "report 1.5"},
  "MUK": {"value": 0.15, "unit": "1", "source": "report 1.5"},
  "CB1": {"value": 6.2e5, "unit": "lbf/in", "source": "report 1.14"},
  "SB1": {"value": 0.1165, "unit": "in", "source": "report 1.16"},
  "KB": {"value": 0.03, "unit": "s/in", "source": "report 1.10"})";
const char* kInputs = R"({"name": "TBT", "unit": "lbf*in"}, {"name": "XP", "unit": "in"},
                         {"name": "VB", "unit": "in/s"}, {"name": "GF", "unit": "1"})";

// The link error of one function block `expr` whose output has `unit`.
std::string ErrorOf(const std::string& expr, const std::string& unit, const std::string& extra = "") {
  return LinkErrorOf(DiagramJson(R"({"id": "1.5", "type": "function", "out": "Y", "unit": ")" + unit +
                                     R"(", "expr": ")" + expr + "\"" + extra + "}",
                                 kParameters, kInputs));
}
}  // namespace

TEST_CASE("homogeneous expressions pass the check", "[dimension]") {
  // eq 1.5 as the report writes it: |TBT| * GF * MUK * (HB1/RBI + 1/RBO) is a force.
  CHECK(ErrorOf("abs(TBT)*GF*MUK*(HB1/RBI + 1/RBO)", "lbf") == "");
  CHECK(ErrorOf("XP > SB1 ? CB1*(XP - SB1) : 0", "lbf") == "");  // a bare 0 fits any dimension
  CHECK(ErrorOf("exp(-KB*VB)", "1") == "");
  CHECK(ErrorOf("sqrt(CB1*XP)", "lbf^0.5") == "");
  CHECK(ErrorOf("min(XP, SB1) + max(0, XP)", "in") == "");
  CHECK(ErrorOf("sign(VB)*abs(XP)^2", "in^2") == "");
  CHECK(ErrorOf("XP <= 0.1[in] && VB > 1[ft/s]", "1") == "");
  CHECK(ErrorOf("atan2(XP, SB1)", "rad") == "");
  CHECK(ErrorOf("CB1*XP", "kip") == "");  // any unit of the right dimension
}

TEST_CASE("inhomogeneous expressions are rejected with the sub-expression", "[dimension][bad-input]") {
  CHECK_THAT(ErrorOf("abs(TBT)*GF*MUK*(HB1/RBI + 1)", "lbf"),
             Contains("/blocks/0/expr: eq 1.5: 'HB1/RBI + 1' adds 1/in to a dimensionless term"));
  CHECK_THAT(ErrorOf("XP - VB", "in"), Contains("'XP - VB' subtracts in/s from in"));
  CHECK_THAT(ErrorOf("XP > 0.1", "1"), Contains("'XP > 0.1' compares in with a dimensionless term"));
  CHECK_THAT(ErrorOf("exp(-VB)", "1"),
             Contains("'-VB' is the argument of exp, which must be dimensionless but has dimension in/s"));
  CHECK_THAT(ErrorOf("sin(XP)", "1"), Contains("'XP' is the argument of sin"));
  CHECK_THAT(ErrorOf("XP > SB1 ? CB1 : XP", "lbf/in"),
             Contains("has branches of unlike dimensions: lbf/in and in"));
  CHECK_THAT(ErrorOf("min(XP, VB)", "in"), Contains("mixes in and in/s in min"));
  CHECK_THAT(ErrorOf("XP^VB", "in"), Contains("'VB' is an exponent with dimension in/s"));
  CHECK_THAT(ErrorOf("XP^GF", "in"), Contains("raises in to an exponent that varies"));
  CHECK_THAT(ErrorOf("CB1*XP", "lbf*in"),
             Contains("'CB1*XP' has dimension lbf but its output Y is declared lbf*in (lbf*in)"));
}

TEST_CASE("a block may skip the check only with a written reason, and is listed", "[dimension]") {
  CHECK_THAT(ErrorOf("XP + VB", "in", R"(, "unchecked": "")"),
             Contains("may skip the dimension check only with a written reason"));
  std::string json = DiagramJson(
      R"({"id": "9.1", "type": "function", "out": "Y", "unit": "in", "expr": "XP + 0.5*XP^0.8",
          "unchecked": "empirical fit in inch units, as published"})",
      kParameters, kInputs);
  Model model = LinkDiagramText(json);
  CHECK_THAT(UncheckedBlocksText(model), Contains("block 9.1") && Contains("empirical fit in inch units"));
}

TEST_CASE("parameters and constant fields are checked too", "[dimension][bad-input]") {
  std::string bad_parameter = DiagramJson(
      R"({"id": "1", "type": "constant", "out": "Y", "unit": "lbf", "value": "FBR0"})",
      R"("ABP": {"value": 13.3, "unit": "in^2", "source": "1.12"},
         "FBR0": {"value": "ABP*100", "unit": "lbf", "source": "1.16"})");
  CHECK_THAT(LinkErrorOf(bad_parameter),
             Contains("parameter FBR0: 'ABP*100' has dimension in^2 but the parameter is declared lbf"));
  std::string good_parameter = DiagramJson(
      R"({"id": "1", "type": "constant", "out": "Y", "unit": "lbf", "value": "FBR0"})",
      R"("ABP": {"value": 13.3, "unit": "in^2", "source": "1.12"},
         "FBR0": {"value": "ABP*100[psi]", "unit": "lbf", "source": "1.16"})");
  Model model = LinkDiagramText(good_parameter);
  CHECK_THAT(model.EvaluateBlock(BlockById(model, "1"), {}), Catch::Matchers::WithinRel(1330.0, 1e-12));
  std::string bad_field = DiagramJson(
      R"({"id": "1", "type": "integrator", "out": "Y", "unit": "in", "in": "V", "initial": "ABP"},
         {"id": "2", "type": "constant", "out": "V", "unit": "in/s", "value": 0})",
      R"("ABP": {"value": 13.3, "unit": "in^2", "source": "1.12"})");
  CHECK_THAT(LinkErrorOf(bad_field), Contains("/blocks/0/initial: eq 1: 'ABP' has dimension in^2 but in is needed"));
  std::string bad_integrator = DiagramJson(
      R"({"id": "1", "type": "integrator", "out": "Y", "unit": "in", "in": "V"},
         {"id": "2", "type": "constant", "out": "V", "unit": "in", "value": 0})");
  CHECK_THAT(LinkErrorOf(bad_integrator),
             Contains("integrating in over time gives in*s, but the output is declared in"));
}
