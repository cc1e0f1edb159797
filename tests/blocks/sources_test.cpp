// constant, clock, step and ramp.
#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("a constant is converted from its output unit", "[blocks]") {
  Model m = LinkDiagramText(DiagramJson(R"({"id": "k", "type": "constant", "out": "V", "unit": "kt", "value": 100})"));
  // 100 kt = 100 * 20.25372 in/s.
  CHECK_THAT(m.EvaluateBlock(BlockById(m, "k"), {}), WithinRel(2025.372, 1e-6));
}

TEST_CASE("the clock gives the time, in seconds only", "[blocks]") {
  Model m = LinkDiagramText(DiagramJson(R"({"id": "c", "type": "clock", "out": "T", "unit": "s"})"));
  CHECK(m.EvaluateBlock(BlockById(m, "c"), {}, 2.5) == 2.5);
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "c", "type": "clock", "out": "T", "unit": "in"})")),
             Contains("a clock's output is a time"));
}

TEST_CASE("a ramp follows the report's eq 2.1 and a step switches at its time", "[blocks]") {
  // Eq 2.1: PCOM = (PCP - PR)*T/TCP + PR for 0 <= T <= TCP, PCP after; PR = 50, PCP = 3000,
  // TCP = 0.5: at T = 0.2, PCOM = 2950*0.4 + 50 = 1230 psi.
  std::string json = DiagramJson(R"(
    {"id": "2.1", "type": "ramp", "out": "PCOM", "unit": "psi", "from": "PR", "to": "PCP", "duration": "TCP"},
    {"id": "s", "type": "step", "out": "U", "unit": "1", "time": 0.3, "before": 2, "after": 5})",
    R"("PR": {"value": 50, "unit": "psi", "source": "test"}, "PCP": {"value": 3000, "unit": "psi", "source": "test"},
       "TCP": {"value": 0.5, "unit": "s", "source": "test"})");
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.05;
  run.t_end = 1.0;
  RecordSettings record;
  record.signals = {"PCOM", "U"};
  record.interval = 0.1;
  RunResult r = RunDiagramText(json, run, record);
  std::vector<double> p = Column(r, "PCOM"), u = Column(r, "U");
  CHECK_THAT(p[2], WithinRel(1230.0, 1e-12));
  CHECK_THAT(p[7], WithinRel(3000.0, 1e-12));
  CHECK(p[0] == 50.0);
  CHECK(u[2] == 2.0);
  CHECK(u[3] == 5.0);  // at t = 0.3, after the switch (landed on, then switched between steps)
  CHECK(u[9] == 5.0);
}
