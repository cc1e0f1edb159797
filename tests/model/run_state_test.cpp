// The run state apart from the model (engine/model/run_state.h): a linked model holds no
// mode, signal or initial value of any run, so run states on one model go their own ways.
// The expected values are the blocks' definitions (a relay's on and off values, a step's
// before and after) and the values the tests set.
#include <catch2/catch.hpp>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {

// A relay on the open input U (on at U >= 2, off at U <= 1, 5 on, -3 off), a step from 10 to
// 20 at t = 1, and an integrator of U starting at 4.
Model RelayStepIntegrator() {
  return LinkDiagramText(DiagramJson(R"(
    {"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "U", "on_above": 2, "off_below": 1, "on_value": 5, "off_value": -3},
    {"id": "s", "type": "step", "out": "S", "unit": "1", "time": 1, "before": 10, "after": 20},
    {"id": "x", "type": "integrator", "out": "X", "unit": "s", "in": "U", "initial": 4})",
                                     "", R"({"name": "U", "unit": "1"})"));
}

double Signal(const Model& model, const RunState& state, const std::string& name) {
  return state.y[static_cast<std::size_t>(model.FindSignal(name))];
}

}  // namespace

TEST_CASE("two run states on one model switch their modes independently", "[run-state]") {
  const Model model = RelayStepIntegrator();
  REQUIRE(model.num_modes() == 4);  // the relay's and the step's: whether switched, and the value
  RunState a = model.NewRunState(0.0), b = model.NewRunState(0.0);
  std::vector<double> xdot(static_cast<std::size_t>(model.num_states()));
  const int u = model.FindSignal("U");
  a.y[static_cast<std::size_t>(u)] = 3.0;  // above on_above: a's relay switches on
  b.y[static_cast<std::size_t>(u)] = 0.5;  // below off_below: b's stays off
  CHECK(model.UpdateModes(a, 1.5, a.x.data()));  // and a's step has stepped at t = 1.5
  CHECK_FALSE(model.UpdateModes(b, 0.5, b.x.data()));
  model.Evaluate(a, 1.5, a.x.data(), xdot.data());
  model.Evaluate(b, 0.5, b.x.data(), xdot.data());
  CHECK(Signal(model, a, "R") == 5.0);
  CHECK(Signal(model, a, "S") == 20.0);
  CHECK(Signal(model, b, "R") == -3.0);
  CHECK(Signal(model, b, "S") == 10.0);
  CHECK(a.evaluations == 1);
  CHECK(b.evaluations == 1);
  // The model kept nothing of either: a new run state starts off and before the step.
  RunState c = model.NewRunState(0.0);
  model.Evaluate(c, 0.0, c.x.data(), xdot.data());
  CHECK(Signal(model, c, "R") == -3.0);
  CHECK(Signal(model, c, "S") == 10.0);
}

TEST_CASE("a run's initial values are its own, not the model's", "[run-state]") {
  const Model model = RelayStepIntegrator();
  RunState a = model.NewRunState(0.0);
  model.SetInitialValues(a, {ValueOverride{"X", Json(7.5), Location{}}});
  model.Start(a, 0.0);
  RunState b = model.NewRunState(0.0);
  CHECK(a.x[0] == 7.5);  // the run's value
  CHECK(b.x[0] == 4.0);  // the block's "initial"
  std::vector<double> x(1);
  model.InitialState(x.data());
  CHECK(x[0] == 4.0);
}

TEST_CASE("a run's initial values are checked, every problem reported together", "[run-state][bad-input]") {
  const Model model = RelayStepIntegrator();
  RunState a = model.NewRunState(0.0);
  try {
    model.SetInitialValues(a, {ValueOverride{"NOPE", Json(1.0), Location{"run.json", "/initial/NOPE", "", ""}},
                               ValueOverride{"R", Json(1.0), Location{"run.json", "/initial/R", "", ""}}});
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Contains("run.json") && Contains("/initial/NOPE") && Contains("no signal 'NOPE' to set an initial value for"));
    CHECK_THAT(what, Contains("/initial/R") && Contains("signal 'R' is not the output of an integrator or lag"));
  }
  CHECK(a.initial[0] == 4.0);  // nothing written
}
