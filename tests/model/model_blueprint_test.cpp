// Model(ModelBlueprint): the model checks the linker's plain data and lays out the states and
// modes itself. The expected layouts follow from the blueprint's block order and the blocks'
// definitions (an integrator has one state, a relay two modes); the broken blueprints are
// built by hand from a linked one.
#include <catch2/catch.hpp>

#include "engine/model/model_blueprint.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {

// A = U + 1 (feedthrough of the open input U), B = 2*A, and two integrators of B starting at 3
// and 5, a relay on A (two modes).
ModelBlueprint Blueprint() {
  const std::string json = DiagramJson(R"(
    {"id": "a", "type": "function", "out": "A", "unit": "1", "expr": "U + 1"},
    {"id": "b", "type": "function", "out": "B", "unit": "1", "expr": "2*A"},
    {"id": "x", "type": "integrator", "out": "X", "unit": "s", "in": "B", "initial": 3},
    {"id": "z", "type": "integrator", "out": "Z", "unit": "s", "in": "B", "initial": 5},
    {"id": "r", "type": "relay", "out": "R", "unit": "1", "in": "A", "on_above": 2, "off_below": 1, "on_value": 1, "off_value": 0})",
                                       "", R"({"name": "U", "unit": "1"})");
  LinkOptions options;
  options.open_inputs = true;
  return LinkBlueprint(SingleDiagramCase(WriteTemp("blueprint.json", json)), options);
}

std::size_t IndexOf(const ModelBlueprint& blueprint, const std::string& id) {
  for (std::size_t i = 0; i < blueprint.blocks.size(); ++i)
    if (blueprint.blocks[i]->info().id == id) return i;
  FAIL("no block " << id);
  return 0;
}

std::string LogicErrorOf(ModelBlueprint blueprint) {
  try {
    Model model(std::move(blueprint));
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a model lays out its states, modes and producers in the blueprint's order", "[model][blueprint]") {
  ModelBlueprint blueprint = Blueprint();
  // Put z before x, if the linker did not (both read only B, produced before them): a valid
  // order either way, and the states follow it.
  const std::size_t x = IndexOf(blueprint, "x"), z = IndexOf(blueprint, "z");
  if (z > x) std::swap(blueprint.blocks[x], blueprint.blocks[z]);
  const Model model(std::move(blueprint));
  CHECK(model.num_states() == 2);
  CHECK(model.num_modes() == 2);
  CHECK(BlockById(model, "z").state_index() == 0);
  CHECK(BlockById(model, "x").state_index() == 1);
  CHECK(BlockById(model, "r").mode_index() == 0);
  std::vector<double> initial(2);
  model.InitialState(initial.data());
  CHECK(initial == std::vector<double>{5.0, 3.0});  // the blocks' "initial", in z, x order
  for (std::size_t i = 0; i < model.blocks().size(); ++i)
    CHECK(model.signals()[static_cast<std::size_t>(model.blocks()[i]->output_slot())].producer == static_cast<int>(i));
  CHECK(model.signals()[static_cast<std::size_t>(model.FindSignal("U"))].producer == -1);  // open input
}

TEST_CASE("a model applies the blueprint's initial values and names every one it cannot", "[model][blueprint][bad-input]") {
  ModelBlueprint good = Blueprint();
  good.initial = {ValueOverride{"Z", Json(7.0), Location{}}};
  const Model model(std::move(good));
  std::vector<double> initial(2);
  model.InitialState(initial.data());
  CHECK(initial[static_cast<std::size_t>(BlockById(model, "z").state_index())] == 7.0);

  ModelBlueprint bad = Blueprint();
  bad.initial = {ValueOverride{"Q", Json(1.0), Location{"case.json", "/initial/Q", "", ""}},
                 ValueOverride{"A", Json(1.0), Location{"case.json", "/initial/A", "", ""}}};
  try {
    Model refused(std::move(bad));
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Contains("/initial/Q") && Contains("no signal 'Q' to set an initial value for"));
    CHECK_THAT(what, Contains("/initial/A") && Contains("signal 'A' is not the output of an integrator or lag"));
  }
}

TEST_CASE("a model refuses a blueprint that breaks its invariants", "[model][blueprint]") {
  SECTION("a feedthrough input evaluated after its reader") {
    ModelBlueprint blueprint = Blueprint();
    const std::size_t a = IndexOf(blueprint, "a"), b = IndexOf(blueprint, "b");
    std::swap(blueprint.blocks[a], blueprint.blocks[b]);  // B = 2*A before A
    CHECK_THAT(LogicErrorOf(std::move(blueprint)), Contains("model blueprint: block b") && Contains("reads A before it is evaluated"));
  }
  SECTION("a signal with two producers") {
    ModelBlueprint blueprint = Blueprint();
    ModelBlueprint other = Blueprint();
    blueprint.blocks.push_back(std::move(other.blocks[IndexOf(other, "a")]));  // a second A
    CHECK_THAT(LogicErrorOf(std::move(blueprint)), Contains("writes A, which block") && Contains("writes too"));
  }
  SECTION("a slot outside the signals") {
    ModelBlueprint blueprint = Blueprint();
    blueprint.signals.resize(1);
    CHECK_THAT(LogicErrorOf(std::move(blueprint)), Contains("model blueprint:") && Contains("slot"));
  }
  SECTION("a missing block") {
    ModelBlueprint blueprint = Blueprint();
    blueprint.blocks.push_back(nullptr);
    CHECK_THAT(LogicErrorOf(std::move(blueprint)), Contains("is missing"));
  }
}
