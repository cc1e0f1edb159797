// The case's trim (start in equilibrium) and metrics (what a run reports): their results on
// problems with known answers, and their errors on bad input.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/core/error.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// A mass on a spring under gravity, M*XDD = -K*X - M*g, and a clock: equilibrium X = -M*g/K.
const std::string kSpring = DiagramJson(R"(
  {"id": "a", "type": "function", "out": "XDD", "unit": "in/s^2", "expr": "(-K*X - C*XD)/M - 1[g0]"},
  {"id": "v", "type": "integrator", "out": "XD", "unit": "in/s", "in": "XDD", "initial": 0},
  {"id": "x", "type": "integrator", "out": "X", "unit": "in", "in": "XD", "initial": 0},
  {"id": "c", "type": "clock", "out": "T", "unit": "s"})",
  R"("K": {"value": 1000, "unit": "lbf/in", "source": "test"}, "M": {"value": 386.08858, "unit": "lbm", "source": "test: 1 lbf*s^2/in"},
     "C": {"value": 10, "unit": "lbf*s/in", "source": "test"})");

RunResult RunSpring(const std::string& extra) {
  std::string diagram = WriteTemp("spring.json", kSpring);
  return RunCaseText(R"({"name": "s", "title": "spring", "modules": [{"instance": "m", "diagram": ")" + diagram + R"("}],
    "run": {"solver": "dopri5", "rtol": 1e-10, "atol": 1e-12, "t_end": 1},
    "record": {"signals": ["m.X", "m.XD"], "interval": 0.01})" + extra + "}");
}
}  // namespace

TEST_CASE("trim starts the run in static equilibrium", "[trim]") {
  // X = -M*g/K = -1*386.09/1000 in; then nothing moves.
  RunResult r = RunSpring(R"(, "trim": {"vary": ["m.X"], "zero": ["m.XD"]})");
  CHECK_THAT(Column(r, "m.X").front(), WithinRel(-0.38608858, 1e-9));
  CHECK_THAT(FinalValue(r, "m.X"), WithinRel(-0.38608858, 1e-9));
  CHECK(r.trim_iterations >= 1);
}

TEST_CASE("bad trims are reported", "[trim][bad-input]") {
  CHECK_THROWS_WITH(RunSpring(R"(, "trim": {"vary": ["m.XDD"], "zero": ["m.XD"]})"),
                    Contains("/trim/vary/0: 'm.XDD' is not the output of an integrator or lag, so it is no state to trim"));
  CHECK_THROWS_WITH(RunSpring(R"(, "trim": {"vary": ["m.X", "m.XD"], "zero": ["m.XD"]})"),
                    Contains("trim needs as many states to vary (2) as derivatives to zero (1)"));
  CHECK_THROWS_WITH(RunSpring(R"(, "trim": {"vary": ["m.X"], "zero": ["m.XD"], "guess": {"m.X": "nope*2"}})"),
                    Contains("the guess names 'nope', which is no signal of the case"));
  // No equilibrium: X's derivative is XD, which varying X cannot change (singular).
  CHECK_THROWS_WITH(RunSpring(R"(, "initial": {"m.XD": 1}, "trim": {"vary": ["m.X"], "zero": ["m.X"]})"), Contains("trim:"));
}

TEST_CASE("metrics give the known values of a known motion", "[metrics]") {
  // From X(0) = 0, XD(0) = 0 the mass falls toward -0.386 in and rings at sqrt(K/M) = 31.6 rad/s
  // (5.03 cps) with damping ratio C/(2*sqrt(K*M)) = 0.158: the dominant frequency is the
  // damped one, 5.03*sqrt(1 - 0.158^2) = 4.97 cps; T's mean over 1 s is 0.5 s; its integral 0.5 s^2.
  std::string metrics = R"(, "metrics": [
    {"id": "XMIN", "signal": "m.X", "take": "min", "unit": "in"},
    {"id": "XEND", "signal": "m.X", "take": "final", "unit": "in"},
    {"id": "TMEAN", "signal": "m.T", "take": "mean", "unit": "s"},
    {"id": "TINT", "signal": "m.T", "take": "integral", "unit": "s^2"},
    {"id": "FREQ", "signal": "m.X", "take": "dominant_frequency", "unit": "Hz"},
    {"id": "UP", "signal": "m.XD", "take": "rising_count", "level": 0, "unit": "1"},
    {"id": "RATIO", "take": "expr", "expr": "XMIN/XEND", "unit": "1"},
    {"id": "LATE", "signal": "m.T", "take": "min", "while": "m.T > 0.5[s]", "unit": "s"}])";
  RunResult r = RunSpring(metrics);
  std::map<std::string, double> m;
  for (const MetricValue& v : r.metrics) m[v.id] = v.value;
  CHECK_THAT(m["TMEAN"], WithinRel(0.5, 1e-9));
  CHECK_THAT(m["TINT"], WithinRel(0.5, 1e-4));  // trapezoid over the accepted steps
  CHECK_THAT(m["FREQ"], WithinRel(std::sqrt(1000.0) / (2 * M_PI) * std::sqrt(1 - 0.158 * 0.158), 0.02));
  // The first undershoot of a step response with damping ratio 0.158: 1 + exp(-pi*z/sqrt(1 - z^2)) = 1.605.
  CHECK_THAT(m["XMIN"] / -0.38608858, WithinRel(1 + std::exp(-M_PI * 0.158 / std::sqrt(1 - 0.158 * 0.158)), 0.01));
  CHECK_THAT(m["RATIO"], WithinRel(m["XMIN"] / m["XEND"], 1e-12));
  CHECK(m["UP"] >= 4);  // about five cycles in the second, each one upward crossing of XD = 0
  CHECK(m["LATE"] > 0.5);
}

TEST_CASE("bad metrics are reported", "[metrics][bad-input]") {
  auto with = [](const std::string& metric) { return R"(, "metrics": [)" + metric + "]"; };
  CHECK_THROWS_WITH(RunSpring(with(R"({"id": "A", "signal": "m.X", "take": "median"})")), Contains("unknown take 'median'"));
  CHECK_THROWS_WITH(RunSpring(with(R"({"id": "A", "signal": "m.Q", "take": "max", "unit": "in"})")), Contains("metric A: no signal 'm.Q'"));
  CHECK_THROWS_WITH(RunSpring(with(R"({"id": "A", "signal": "m.X", "take": "max", "unit": "s"})")),
                    Contains("metric A is in but its unit s is s"));
  CHECK_THROWS_WITH(RunSpring(with(R"({"id": "A", "take": "expr", "expr": "B*2"})")), Contains("'B' is no metric defined before it"));
  CHECK_THROWS_WITH(RunSpring(with(R"({"id": "A", "signal": "m.T", "take": "dominant_frequency", "unit": "Hz"})")),
                    Contains("a dominant frequency needs 'm.T' to be recorded"));
}

namespace {
// An airplane-like stop: V' = -(AR + 0.5*AB(V)) with the available deceleration AB = 10 +
// 0.05*V in/s^2 and another AR = 2 in/s^2, from 100 in/s to the stop at 1 in/s.
RunResult RunHalfBrakedStop(const std::string& metrics, double t_end = 20) {
  std::string diagram = WriteTemp("stop.json", DiagramJson(R"J(
    {"id": "ab", "type": "function", "out": "AB", "unit": "in/s^2", "expr": "10[in/s^2] + 0.05[1/s]*V"},
    {"id": "ar", "type": "constant", "out": "AR", "unit": "in/s^2", "value": "2[in/s^2]"},
    {"id": "a", "type": "function", "out": "VD", "unit": "in/s^2", "expr": "-(AR + 0.5*AB)"},
    {"id": "v", "type": "integrator", "out": "V", "unit": "in/s", "in": "VD", "initial": 100},
    {"id": "x", "type": "integrator", "out": "X", "unit": "in", "in": "V", "initial": 0})J"));
  return RunCaseText(R"({"name": "stop", "title": "half-braked stop", "modules": [{"instance": "m", "diagram": ")" + diagram + R"("}],
    "run": {"solver": "dopri5", "rtol": 1e-10, "atol": 1e-12, "max_step": 0.01, "t_end": )" + std::to_string(t_end) + R"(, "stop": "m.V <= 1[in/s]"},
    "record": {"signals": ["m.V", "m.X"], "interval": 0.01}, "metrics": [
      {"id": "DIST", "signal": "m.X", "take": "final", "unit": "in", "stop_only": true, "not_stopped_say": "travelled"},
      {"id": "EFFD", "take": "equivalent_fraction", "signal": "m.AB", "other": "m.AR", "speed": "m.V", "target": "DIST", "unit": "1",
       "report_if": "EFFD < 0.6", "report": "braked at less than 0.6"})" + metrics + "]}");
}
}  // namespace

TEST_CASE("the distance-equivalent fraction of a stop braked at half the available deceleration is 0.5", "[metrics]") {
  // The run is the shadow stop itself at eta = 0.5, so the fraction solved for its distance is
  // 0.5 (analytic); the trapezoids over the accepted steps and the bisection add ~1e-9.
  RunResult r = RunHalfBrakedStop("");
  std::map<std::string, MetricValue> m;
  for (const MetricValue& v : r.metrics) m.emplace(v.id, v);
  CHECK_THAT(m.at("EFFD").value, WithinRel(0.5, 1e-6));
  CHECK(m.at("EFFD").note == "braked at less than 0.6");  // its report_if holds
  CHECK(m.at("DIST").note.empty());
}
