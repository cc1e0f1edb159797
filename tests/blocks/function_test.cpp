#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinRel;

TEST_CASE("a function block evaluates its expression with parameters folded in", "[blocks]") {
  // Eq 1.9, TBT = 2*RBT*NR*FB*MUBS: RBT = 6.25 in, NR = 7, FB = 1000 lbf, MUBS = 0.1 gives
  // 2*6.25*7*1000*0.1 = 8750 lbf*in.
  std::string json = DiagramJson(
      R"({"id": "1.9", "type": "function", "out": "TBT", "unit": "lbf*in", "expr": "2*RBT*NR*FB*MUBS"})",
      R"("RBT": {"value": 6.25, "unit": "in", "source": "report 1.9"}, "NR": {"value": 7, "unit": "1", "source": "1.9"})",
      R"({"name": "FB", "unit": "lbf"}, {"name": "MUBS", "unit": "1"})");
  Model m = LinkDiagramText(json);
  const Block& b = BlockById(m, "1.9");
  CHECK(b.inputs().size() == 2);  // the parameters are no inputs
  CHECK_THAT(m.EvaluateBlock(b, {{"FB", 1000.0}, {"MUBS", 0.1}}), WithinRel(8750.0, 1e-14));
}

TEST_CASE("a function's parameters may be given in other units", "[blocks][units]") {
  // RBT = 0.5 ft is 6 in: TBT = 2*6*1*100*1 = 1200 lbf*in, whatever unit the output shows.
  std::string json = DiagramJson(
      R"({"id": "1.9", "type": "function", "out": "TBT", "unit": "lbf*ft", "expr": "2*RBT*FB"})",
      R"("RBT": {"value": 0.5, "unit": "ft", "source": "test"})", R"({"name": "FB", "unit": "lbf"})");
  Model m = LinkDiagramText(json);
  CHECK_THAT(m.EvaluateBlock(BlockById(m, "1.9"), {{"FB", 100.0}}), WithinRel(1200.0, 1e-14));
  CHECK_THAT(m.signals()[m.FindSignal("TBT")].unit.FromInternal(1200.0), WithinRel(100.0, 1e-14));
}
