// The solvers against analytic solutions.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// y' = -y, y(0) = 1: y(t) = exp(-t).
const std::string kDecay = DiagramJson(R"(
  {"id": "d", "type": "function", "out": "YD", "unit": "1/s", "expr": "-Y/1[s]"},
  {"id": "i", "type": "integrator", "out": "Y", "unit": "1", "in": "YD", "initial": 1})");

// Damped oscillator x'' + 2*zeta*w*x' + w^2*x = 0, x(0) = 1, x'(0) = 0, w = 10 rad/s, zeta = 0.1.
// x(t) = exp(-zeta*w*t) * (cos(wd*t) + zeta*w/wd * sin(wd*t)), wd = w*sqrt(1 - zeta^2).
const std::string kOscillator = DiagramJson(R"(
  {"id": "a", "type": "function", "out": "XDD", "unit": "in/s^2", "expr": "-2*ZETA*W*XD - W^2*X"},
  {"id": "v", "type": "integrator", "out": "XD", "unit": "in/s", "in": "XDD", "initial": 0},
  {"id": "x", "type": "integrator", "out": "X", "unit": "in", "in": "XD", "initial": 1})",
  R"("W": {"value": 10, "unit": "1/s", "source": "test"}, "ZETA": {"value": 0.1, "unit": "1", "source": "test"})");

double OscillatorExact(double t) {
  const double w = 10, zeta = 0.1, wd = w * std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
}

// The oscillator under `run`, X recorded every 10 ms.
RunResult RunOscillator(const RunSettings& run) {
  RecordSettings record;
  record.signals = {"X"};
  record.interval = 0.01;
  return RunDiagramText(kOscillator, run, record);
}

// The largest |X - exact| over the recorded instants.
double WorstOscillatorError(const RunResult& r) {
  std::vector<double> x = Column(r, "X"), t = Column(r, "t");
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - OscillatorExact(t[i])));
  return worst;
}

double Rk4Error(double dt) {
  RunSettings run;
  run.solver = "rk4";
  run.dt = dt;
  run.t_end = 1.0;
  RunResult r = RunDiagramText(kDecay, run);
  return std::abs(FinalValue(r, "Y") - std::exp(-1.0));
}
}  // namespace

TEST_CASE("RK4 converges at fourth order on y' = -y", "[solver]") {
  // Global error ~ C*h^4, so halving h divides it by 2^4 = 16.
  double e1 = Rk4Error(0.1), e2 = Rk4Error(0.05), e3 = Rk4Error(0.025);
  CHECK_THAT(e1 / e2, WithinRel(16.0, 0.05));
  CHECK_THAT(e2 / e3, WithinRel(16.0, 0.05));
}

TEST_CASE("the adaptive solver meets its tolerance on the damped oscillator", "[solver]") {
  std::vector<double> worst_errors;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    RunSettings run;
    run.solver = "dopri5";
    run.rtol = rtol;
    run.atol = rtol;
    run.t_end = 2.0;
    RunResult r = RunOscillator(run);
    const double worst = WorstOscillatorError(r);
    INFO("rtol " << rtol << ": worst error " << worst << " over " << r.stats.steps << " steps");
    // Each accepted step's local error is held below the tolerance (the solution's amplitude
    // is at most 1, so rtol and atol act alike); the damped oscillator's flow does not
    // amplify earlier errors, so the global error is at most their sum, steps * tolerance.
    CHECK(worst < static_cast<double>(r.stats.steps) * rtol);
    worst_errors.push_back(worst);
  }
  // Tolerance proportionality (Hairer, Solving ODEs I, II.4): the global error follows the
  // tolerance; 100 times tighter must give at least 10 times smaller errors.
  CHECK(worst_errors[1] < worst_errors[0] / 10);
  CHECK(worst_errors[2] < worst_errors[1] / 10);
}

TEST_CASE("recording is at the interval, whatever the step", "[solver]") {
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.003;  // does not divide the interval
  run.t_end = 0.1;
  RunResult r = RunOscillator(run);
  std::vector<double> t = Column(r, "t");
  REQUIRE(t.size() == 11);
  for (std::size_t i = 0; i < t.size(); ++i) CHECK_THAT(t[i], WithinAbs(0.01 * static_cast<double>(i), 1e-12));
  // The interpolated values are close to the solution (cubic Hermite, h = 3 ms: error ~ h^4).
  std::vector<double> x = Column(r, "X");
  for (std::size_t i = 0; i < x.size(); ++i) CHECK_THAT(x[i], WithinAbs(OscillatorExact(t[i]), 1e-6));
}

TEST_CASE("the run stops where the stop condition first holds", "[solver]") {
  // exp(-t) falls to 0.5 at t = ln 2.
  RunSettings run;
  run.solver = "dopri5";
  run.rtol = 1e-10;
  run.atol = 1e-12;
  run.t_end = 5.0;
  run.stop = "Y <= 0.5";
  RunResult r = RunDiagramText(kDecay, run);
  CHECK_THAT(r.t_final, WithinAbs(std::log(2.0), 1e-8));
  CHECK_THAT(FinalValue(r, "Y"), WithinAbs(0.5, 1e-8));
  CHECK(r.stop_reason == "stop condition 'Y <= 0.5'");
}

TEST_CASE("the solver lands on a step source's switching time", "[solver]") {
  // X' = U with U stepping 0 -> 1 at t = 0.3: X(1) = 0.7 exactly, and one RK4 step of 0.25
  // would straddle 0.3 if the solver did not land there.
  std::string json = DiagramJson(R"(
    {"id": "u", "type": "step", "out": "U", "unit": "1/s", "time": 0.3, "before": 0, "after": 1},
    {"id": "x", "type": "integrator", "out": "X", "unit": "1", "in": "U"})");
  for (std::string solver : {"rk4", "dopri5", "cvode"}) {
    INFO(solver);
    RunSettings run;
    run.solver = solver;
    run.dt = 0.25;
    run.t_end = 1.0;
    RunResult r = RunDiagramText(json, run);
    CHECK_THAT(FinalValue(r, "X"), WithinAbs(0.7, 1e-12));
  }
}

TEST_CASE("the BDF solver meets its tolerance on the damped oscillator", "[solver]") {
  RunSettings run;
  run.solver = "cvode";
  run.rtol = 1e-8;
  run.atol = 1e-8;
  run.t_end = 2.0;
  RunResult r = RunOscillator(run);
  const double worst = WorstOscillatorError(r);
  INFO("worst error " << worst << " over " << r.stats.steps << " steps");
  CHECK(worst < static_cast<double>(r.stats.steps) * 1e-8);  // as for dopri5: sum of local errors
}

TEST_CASE("on a stiff system the BDF solver is not held to the explicit stability limit", "[solver]") {
  // Y' = -1e5*(Y - cos(T)) follows cos(T) within 1e-5 after a fast transient. An explicit
  // Runge-Kutta method is stable only for h*|lambda| below about 3.3 (DOPRI5's stability
  // region on the negative real axis), so it needs at least 1e5*T/3.3 steps whatever the
  // tolerance; BDF is A(alpha)-stable and steps by accuracy.
  std::string json = DiagramJson(R"(
    {"id": "c", "type": "clock", "out": "T", "unit": "s"},
    {"id": "d", "type": "function", "out": "YD", "unit": "1/s", "expr": "-1e5*(Y - cos(T/1[s]))/1[s]"},
    {"id": "i", "type": "integrator", "out": "Y", "unit": "1", "in": "YD", "initial": 0})");
  RunSettings run;
  run.rtol = 1e-6;
  run.atol = 1e-8;
  run.t_end = 2.0;
  run.solver = "dopri5";
  RunResult explicit_run = RunDiagramText(json, run);
  run.solver = "cvode";
  RunResult bdf_run = RunDiagramText(json, run);
  INFO("dopri5 " << explicit_run.stats.steps << " steps, cvode " << bdf_run.stats.steps);
  CHECK(explicit_run.stats.steps >= 1e5 * 2.0 / 3.4);
  CHECK(bdf_run.stats.steps < explicit_run.stats.steps / 20);
  // Y = (cos T + 1e-5 sin T)/(1 + 1e-10) after the transient: 1e-5 of cos(2) + ...
  CHECK_THAT(FinalValue(bdf_run, "Y"), WithinAbs(std::cos(2.0) + 1e-5 * std::sin(2.0), 1e-5));
}

TEST_CASE("BDF error weights relative to each state's largest magnitude: a decayed oscillation is not followed into the noise", "[solver]") {
  // The oscillator decays as exp(-zeta*w*t) = exp(-t): from 1 in to 1e-13 in by 30 s. Weights
  // relative to |x| now (SUNDIALS') keep the step resolving its cycles (1.6 Hz) until the
  // amplitude falls to atol = 1e-12, at about 28 s; weights relative to the largest |x| so far
  // (1 in) stop once it falls below rtol*1 in = 1e-6 in, at about 14 s, and the step then
  // grows. Both keep the error within the sum of local errors of rtol times the largest
  // magnitude.
  auto run_with = [](const std::string& reference) {
    RunSettings run;
    run.solver = "cvode";
    run.rtol = 1e-6;
    run.atol = 1e-12;
    run.t_end = 30.0;
    run.rtol_relative_to = reference;
    return RunOscillator(run);
  };
  RunResult largest = run_with("largest"), current = run_with("current");
  for (const RunResult* r : {&largest, &current}) {
    const double worst = WorstOscillatorError(*r);
    INFO("worst error " << worst << " over " << r->stats.steps << " steps");
    CHECK(worst < static_cast<double>(r->stats.steps) * 1e-6);
  }
  // Cycles resolved for about half the time (14 s of 28 s): at most about half the steps.
  INFO("steps: largest " << largest.stats.steps << ", current " << current.stats.steps);
  CHECK(largest.stats.steps < 0.6 * static_cast<double>(current.stats.steps));
}
