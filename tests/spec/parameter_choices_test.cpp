// A parameter with "choices" takes one of their numbers, by number or by name (the runway's
// SURFACE: 1 dry .. 5 ice); anything else is refused with the list.
#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {

// The runway diagram alone, its inputs open, with one --set.
Model LinkRunway(const std::string& set) {
  LinkOptions options;
  options.open_inputs = true;
  options.overrides.push_back(ParseSetArgument(set));
  return Link(SingleDiagramCase(SourcePath("diagrams/runway_flywheel.json")), options);
}

std::string RunwayError(const std::string& set) {
  try {
    LinkRunway(set);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a runway surface is chosen by name or by its code, as the diagram lists them", "[spec][choices]") {
  // Block 9.0 is the constant SURF = SURFACE; the diagram lists wet as 2 and ice as 5.
  Model wet = LinkRunway("SURFACE=wet");
  CHECK(wet.EvaluateBlock(BlockById(wet, "9.0"), {}) == 2.0);
  Model ice = LinkRunway("SURFACE=5");
  CHECK(ice.EvaluateBlock(BlockById(ice, "9.0"), {}) == 5.0);
}

TEST_CASE("a surface that is not one of the choices is refused with the list", "[spec][choices]") {
  const std::string list = "is not one of its choices: dry (1), wet (2), flooded (3), snow (4), ice (5)";
  // Formerly a clamped lookup: 7 meant ice, 2.5 blended wet and flooded.
  CHECK_THAT(RunwayError("SURFACE=7"), Contains("--set SURFACE=7") && Contains("parameter SURFACE: 7 " + list));
  CHECK_THAT(RunwayError("SURFACE=2.5"), Contains("parameter SURFACE: 2.5 " + list));
  CHECK_THAT(RunwayError("SURFACE=sand"), Contains("parameter SURFACE: 'sand' " + list));
}

TEST_CASE("a diagram's choices are names with numbers", "[spec][choices]") {
  std::string message = LinkErrorOf(R"({"name": "d", "title": "t", "source": "s",
    "parameters": {"K": {"value": 1, "unit": "1", "source": "s", "choices": {"one": 1, "two": "2", "3x": 3}}},
    "blocks": [{"id": "1", "type": "constant", "out": "Y", "value": "K"}]})");
  CHECK_THAT(message, Contains("/parameters/K/choices") && Contains("choice 'two': expected a number"));
  CHECK_THAT(message, Contains("'3x' is not a choice name"));
  CHECK_THAT(LinkErrorOf(R"({"name": "d", "title": "t", "source": "s",
    "parameters": {"K": {"value": 3, "unit": "1", "source": "s", "choices": {"one": 1, "two": 2}}},
    "blocks": [{"id": "1", "type": "constant", "out": "Y", "value": "K"}]})"),
             Contains("parameter K: 3 is not one of its choices: one (1), two (2)"));
}
