#include <catch2/catch.hpp>
#include <map>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

TEST_CASE("the evaluation order respects every feedthrough edge", "[schedule]") {
  // Blocks listed in reverse dependency order, with a feedback loop closed by an integrator.
  std::string json = DiagramJson(R"(
    {"id": "e5", "type": "function", "out": "E", "unit": "1/s", "expr": "(D + C)/1[s]"},
    {"id": "e4", "type": "function", "out": "D", "unit": "1", "expr": "2*C + B"},
    {"id": "e3", "type": "function", "out": "C", "unit": "1", "expr": "B*A"},
    {"id": "e2", "type": "lookup_1d", "out": "B", "unit": "1", "in": "A", "ends": "clamp",
     "x": {"unit": "1", "values": [0, 1]}, "y": {"unit": "1", "values": [0, 2]}},
    {"id": "e1", "type": "function", "out": "A", "unit": "1", "expr": "X + 1"},
    {"id": "i1", "type": "integrator", "out": "X", "unit": "1", "in": "E"})");
  Model model = LinkDiagramText(json);
  std::map<int, std::size_t> position_of_producer;  // slot -> position in the order
  for (std::size_t i = 0; i < model.blocks().size(); ++i) position_of_producer[model.blocks()[i]->output_slot()] = i;
  std::size_t feedthrough_edges = 0;
  for (std::size_t i = 0; i < model.blocks().size(); ++i)
    for (const Block::Input& in : model.blocks()[i]->inputs()) {
      if (!in.feedthrough) continue;
      ++feedthrough_edges;
      CHECK(position_of_producer.at(in.slot) < i);
    }
  CHECK(feedthrough_edges == 8);  // e5: D, C; e4: C, B; e3: B, A; e2: A; e1: X; integrator: none
  // e1 reads X, which the integrator gives from its state: X is no feedthrough edge, but
  // e1's input X is itself feedthrough; the integrator's own input E is not.
  const Block& integrator = BlockById(model, "i1");
  REQUIRE(integrator.inputs().size() == 1);
  CHECK_FALSE(integrator.inputs()[0].feedthrough);
}

TEST_CASE("an algebraic loop is reported hop by hop with a hint", "[schedule][bad-input]") {
  std::string json = DiagramJson(R"(
    {"id": "1.9", "type": "function", "out": "TBT", "unit": "lbf*in", "expr": "2*RBT*FB*0.1"},
    {"id": "1.5", "type": "function", "out": "FKP", "unit": "lbf", "expr": "abs(TBT)*0.15/RBT"},
    {"id": "1.1", "type": "function", "out": "FB", "unit": "lbf", "expr": "PB*13.3[in^2] - FKP"})",
                                 R"("RBT": {"value": 6.25, "unit": "in", "source": "report 1.9"})",
                                 R"({"name": "PB", "unit": "psi"})");
  std::string message = LinkErrorOf(json);
  CHECK_THAT(message, Contains("algebraic loop of 3 block(s), each output feeding the next directly:\n"
                               "  block 1.9 --TBT--> block 1.5\n"
                               "  block 1.5 --FKP--> block 1.1\n"
                               "  block 1.1 --FB--> block 1.9\n"
                               "hint: an integrator, a lag or a delay on the loop breaks it"));
}

TEST_CASE("a block that reads its own output is a loop of one", "[schedule][bad-input]") {
  std::string json = DiagramJson(R"({"id": "7", "type": "function", "out": "A", "unit": "1", "expr": "A/2 + 1"})");
  CHECK_THAT(LinkErrorOf(json), Contains("algebraic loop of 1 block(s)") && Contains("block 7 --A--> block 7"));
}

TEST_CASE("a relay and a lag break loops as an integrator does", "[schedule]") {
  std::string json = DiagramJson(R"(
    {"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "S", "on_above": 1, "off_below": -1,
     "on_value": 1, "off_value": -1},
    {"id": "l", "type": "lag", "out": "L", "unit": "1", "in": "S", "tau": 0.1},
    {"id": "s", "type": "function", "out": "S", "unit": "1", "expr": "R + L"})");
  CHECK(LinkErrorOf(json) == "");
}
