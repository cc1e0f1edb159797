// limiter, dead zone, relay and switch.
#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

TEST_CASE("a limiter clamps and a dead zone removes its band", "[blocks]") {
  std::string json = DiagramJson(R"(
    {"id": "l", "type": "limiter", "out": "L", "unit": "psi", "in": "P", "lower": 0, "upper": 3000},
    {"id": "d", "type": "dead_zone", "out": "D", "unit": "psi", "in": "P", "lower": -100, "upper": 100})", "",
                                 R"({"name": "P", "unit": "psi"})");
  Model m = LinkDiagramText(json);
  const Block& l = BlockById(m, "l");
  const Block& d = BlockById(m, "d");
  CHECK(m.EvaluateBlock(l, {{"P", -5.0}}) == 0.0);
  CHECK(m.EvaluateBlock(l, {{"P", 1500.0}}) == 1500.0);
  CHECK(m.EvaluateBlock(l, {{"P", 3500.0}}) == 3000.0);
  CHECK(m.EvaluateBlock(d, {{"P", 50.0}}) == 0.0);
  CHECK(m.EvaluateBlock(d, {{"P", 150.0}}) == 50.0);
  CHECK(m.EvaluateBlock(d, {{"P", -250.0}}) == -150.0);
}

TEST_CASE("a relay switches at its thresholds, with hysteresis, between steps", "[blocks]") {
  // The input is a triangle 0 -> 2 -> -2 -> 0 over 4 s (slope 1, -1 ... ): on at u >= 1
  // (t = 1), off at u <= -1 (t = 3).
  std::string json = DiagramJson(R"(
    {"id": "c", "type": "clock", "out": "T", "unit": "s"},
    {"id": "u", "type": "function", "out": "U", "unit": "1", "expr": "T < 1[s] ? T/1[s] : T < 3[s] ? 2 - T/1[s] : T/1[s] - 4"},
    {"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "U", "on_above": 0.999, "off_below": -0.999,
     "on_value": 1, "off_value": 0})");
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.01;
  run.t_end = 4.0;
  RecordSettings record;
  record.signals = {"U", "R"};
  record.interval = 0.25;
  RunResult r = RunDiagramText(json, run, record);
  std::vector<double> relay = Column(r, "R");
  std::vector<double> t = Column(r, "t");
  // u reaches 0.999 inside the step ending at t = 1 and -0.999 inside the one ending at t = 3;
  // the relay switches at those steps' ends, and between the thresholds holds its state: on
  // at t = 2 (u = 0), off at t = 3.5 (u = -0.5) and at t = 0.5 (u = 0.5).
  for (std::size_t i = 0; i < t.size(); ++i) {
    INFO("t = " << t[i]);
    bool expected_on = t[i] >= 1.0 - 1e-9 && t[i] < 3.0 - 1e-9;
    CHECK(relay[i] == (expected_on ? 1.0 : 0.0));
  }
}

TEST_CASE("a relay needs off_below below on_above", "[blocks][bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "U", "on_above": 1,
    "off_below": 2, "on_value": 1, "off_value": 0})", "", R"({"name": "U", "unit": "1"})")),
             Contains("needs off_below below on_above"));
}

TEST_CASE("a switch passes one of two signals", "[blocks]") {
  std::string json = DiagramJson(R"({"id": "s", "type": "switch", "out": "Y", "unit": "in", "control": "C",
    "threshold": 0.5, "above": "A", "otherwise": "B"})", "",
                                 R"({"name": "C", "unit": "1"}, {"name": "A", "unit": "in"}, {"name": "B", "unit": "in"})");
  Model m = LinkDiagramText(json);
  const Block& s = BlockById(m, "s");
  CHECK(m.EvaluateBlock(s, {{"C", 0.5}, {"A", 1.0}, {"B", 2.0}}) == 1.0);
  CHECK(m.EvaluateBlock(s, {{"C", 0.4}, {"A", 1.0}, {"B", 2.0}}) == 2.0);
}
