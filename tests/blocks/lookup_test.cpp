#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
std::string Table1d(const std::string& ends) {
  return DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "F", "unit": "lbf", "in": "S", "ends": ")" + ends + R"(",
    "x": {"unit": "in", "values": [0, 1, 3]}, "y": {"unit": "kip", "values": [0, 2, 3]}})", "",
                     R"({"name": "S", "unit": "in"})");
}
}  // namespace

TEST_CASE("a 1-D table interpolates linearly and ends as it says", "[blocks]") {
  Model clamp = LinkDiagramText(Table1d("clamp"));
  const Block& c = BlockById(clamp, "t");
  // Between (1, 2 kip) and (3, 3 kip): at 2 in, 2.5 kip = 2500 lbf.
  CHECK_THAT(clamp.EvaluateBlock(c, {{"S", 2.0}}), WithinRel(2500.0, 1e-14));
  CHECK_THAT(clamp.EvaluateBlock(c, {{"S", 0.25}}), WithinRel(500.0, 1e-14));
  CHECK(clamp.EvaluateBlock(c, {{"S", -1.0}}) == 0.0);
  CHECK_THAT(clamp.EvaluateBlock(c, {{"S", 5.0}}), WithinRel(3000.0, 1e-14));
  Model extra = LinkDiagramText(Table1d("extrapolate"));
  const Block& e = BlockById(extra, "t");
  CHECK_THAT(extra.EvaluateBlock(e, {{"S", -1.0}}), WithinRel(-2000.0, 1e-14));  // slope 2000 lbf/in
  CHECK_THAT(extra.EvaluateBlock(e, {{"S", 5.0}}), WithinRel(4000.0, 1e-14));    // slope 500 lbf/in
}

TEST_CASE("a 1-D table gives its slope when asked", "[blocks]") {
  // Slopes of the table above: 2000 lbf/in on [0, 1], 500 lbf/in on [1, 3]; 0 beyond clamped ends.
  std::string json = DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "K", "unit": "lbf/in", "in": "S", "ends": "clamp",
    "derivative": true, "x": {"unit": "in", "values": [0, 1, 3]}, "y": {"unit": "kip", "values": [0, 2, 3]}})", "",
                                 R"({"name": "S", "unit": "in"})");
  Model m = LinkDiagramText(json);
  const Block& b = BlockById(m, "t");
  CHECK_THAT(m.EvaluateBlock(b, {{"S", 0.5}}), WithinRel(2000.0, 1e-14));
  CHECK_THAT(m.EvaluateBlock(b, {{"S", 2.0}}), WithinRel(500.0, 1e-14));
  CHECK(m.EvaluateBlock(b, {{"S", 4.0}}) == 0.0);
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "K", "unit": "lbf", "in": "S", "ends": "clamp",
    "derivative": true, "x": {"unit": "in", "values": [0, 1]}, "y": {"unit": "lbf", "values": [0, 2]}})", "", R"({"name": "S", "unit": "in"})")),
             Catch::Matchers::Contains("the table's slope is lbf/in but the output is lbf"));
}

TEST_CASE("a 1-D table checks its data", "[blocks][bad-input]") {
  CHECK_THAT(LinkErrorOf(Table1d("wrap")), Contains("/blocks/0/ends: eq t: expected \"clamp\" or \"extrapolate\""));
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "F", "unit": "lbf", "in": "S", "ends": "clamp",
    "x": {"unit": "in", "values": [0, 1, 1]}, "y": {"unit": "lbf", "values": [0, 2, 3]}})", "", R"({"name": "S", "unit": "in"})")),
             Contains("/blocks/0/x/values/2: eq t: breakpoints must increase strictly"));
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "F", "unit": "lbf", "in": "S", "ends": "clamp",
    "x": {"unit": "in", "values": [0, 1]}, "y": {"unit": "lbf", "values": [0, 2, 3]}})", "", R"({"name": "S", "unit": "in"})")),
             Contains("has 3 values for 2 breakpoints"));
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "t", "type": "lookup_1d", "out": "F", "unit": "lbf", "in": "S", "ends": "clamp",
    "x": {"unit": "s", "values": [0, 1]}, "y": {"unit": "lbf", "values": [0, 2]}})", "", R"({"name": "S", "unit": "in"})")),
             Contains("the input is in but the table's breakpoints are s"));
}

TEST_CASE("a 2-D table interpolates bilinearly", "[blocks]") {
  // z = x + 10*y on a grid: bilinear interpolation reproduces a bilinear function exactly.
  std::string json = DiagramJson(R"({"id": "t", "type": "lookup_2d", "out": "Z", "unit": "1", "in": ["U", "V"], "ends": "clamp",
    "x": {"unit": "1", "values": [0, 1, 2]}, "y": {"unit": "1", "values": [0, 1]},
    "z": {"unit": "1", "values": [[0, 10], [1, 11], [2, 12]]}})", "",
                                 R"({"name": "U", "unit": "1"}, {"name": "V", "unit": "1"})");
  Model m = LinkDiagramText(json);
  const Block& b = BlockById(m, "t");
  CHECK_THAT(m.EvaluateBlock(b, {{"U", 1.5}, {"V", 0.25}}), WithinRel(1.5 + 2.5, 1e-14));
  CHECK_THAT(m.EvaluateBlock(b, {{"U", 3.0}, {"V", 2.0}}), WithinRel(12.0, 1e-14));  // clamped
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "t", "type": "lookup_2d", "out": "Z", "unit": "1", "in": ["U", "V"], "ends": "clamp",
    "x": {"unit": "1", "values": [0, 1]}, "y": {"unit": "1", "values": [0, 1]},
    "z": {"unit": "1", "values": [[0, 10]]}})", "", R"({"name": "U", "unit": "1"}, {"name": "V", "unit": "1"})")),
             Contains("expected 2 rows, one per x breakpoint"));
}
