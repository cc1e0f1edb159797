// Loading a case: the files it names, read once each and named with the pointer that named
// them when they cannot be read, and case inheritance ("extends") with its merge rule.
#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

// A folder holding wheel.json, torque.json and base.json: a torque source and two wheels, the
// right one with K = 8 (the left keeps the diagram's K = 4), run long enough that W = T/K.
std::string BaseFolder() {
  std::string folder = NewTempFolder();
  WriteFile(folder, "wheel.json", kWheelDiagram);
  WriteFile(folder, "torque.json", kTorqueDiagram);
  WriteFile(folder, "base.json", R"({"name": "base", "title": "two wheels",
    "modules": [
      {"instance": "torque", "diagram": "torque.json"},
      {"instance": "left", "diagram": "wheel.json", "bind": {"T": "TL", "W": "WL"}},
      {"instance": "right", "diagram": "wheel.json", "bind": {"T": "TR", "W": "WR"}, "parameters": {"K": 8}}
    ],
    "run": {"solver": "dopri5", "rtol": 1e-10, "atol": 1e-12, "t_end": 10}})");
  return folder;
}

RunResult RunFile(const std::string& path) {
  Case c = LoadCase(path);
  Model model = Link(c);
  return Simulation(model, c.run, c.record).Run();
}

}  // namespace

TEST_CASE("a derived case merges into its base: objects key by key, modules by instance", "[case][extends]") {
  std::string folder = BaseFolder();
  // The right wheel's K from 8 to 16 and the torque's TQ from 8 to 32: steady state
  // W = TQ/K, 32/4 on the left and 32/16 on the right; the right's bind is kept from the base.
  std::string derived = WriteFile(folder, "derived.json", R"({"extends": "base.json", "name": "derived",
    "modules": [{"instance": "right", "parameters": {"K": 16}},
                {"instance": "torque", "parameters": {"TQ": 32}}]})");
  Case c = LoadCase(derived);
  CHECK(c.name == "derived");
  CHECK(c.title == "two wheels");
  REQUIRE(c.modules.size() == 3);
  CHECK(c.modules[0].name == "torque");  // the base's order, not the derived file's
  CHECK(c.modules[1].diagram == c.modules[2].diagram);  // wheel.json read once, for both wheels
  RunResult r = RunFile(derived);
  CHECK_THAT(FinalValue(r, "WL"), WithinRel(32.0 / 4, 1e-8));
  CHECK_THAT(FinalValue(r, "WR"), WithinRel(32.0 / 16, 1e-8));
}

TEST_CASE("a derived case removes a module, deletes a key with null and extends a derived case", "[case][extends]") {
  std::string folder = BaseFolder();
  // The middle file deletes the right wheel's parameters (so K = 4, the diagram's: W = 8/4);
  // the top file removes that wheel and appends another, also with K = 4.
  WriteFile(folder, "middle.json", R"({"extends": "base.json", "name": "middle",
    "modules": [{"instance": "right", "parameters": null}]})");
  std::string top = WriteFile(folder, "top.json", R"({"extends": "middle.json", "name": "top",
    "modules": [{"instance": "right", "remove": true},
                {"instance": "right2", "diagram": "wheel.json", "bind": {"T": "TR", "W": "WR"}}]})");
  Case c = LoadCase(top);
  REQUIRE(c.modules.size() == 3);
  CHECK(c.modules[2].name == "right2");  // a new instance is appended
  RunResult r = RunFile(top);
  CHECK_THAT(FinalValue(r, "WR"), WithinRel(8.0 / 4, 1e-8));
  std::string middle_only = WriteFile(folder, "m2.json", R"({"extends": "middle.json", "name": "m2"})");
  CHECK_THAT(FinalValue(RunFile(middle_only), "WR"), WithinRel(8.0 / 4, 1e-8));
}

TEST_CASE("the F-111 variants are the base with the controller, valve and controller trim swapped", "[case][extends]") {
  // What the four files said before they were made to extend one base (git history of
  // cases/f111_flywheel_*.json): these differences and no others; since issue 16 the
  // electrical variant also puts a notch between the sensor and the controller.
  Case modulated = LoadCase(SourcePath("cases/f111/modulated.json"));
  Case electrical = LoadCase(SourcePath("cases/f111/on_off_electrical.json"));
  Case none = LoadCase(SourcePath("cases/f111/no_antiskid.json"));
  CHECK(modulated.name == "f111_flywheel_modulated");
  REQUIRE(electrical.modules.size() == 10);
  CHECK(electrical.modules[9].diagram_path == SourcePath("diagrams/sensor_notch.json"));
  CHECK(electrical.modules[1].diagram_path == SourcePath("diagrams/valves/valve_solenoid.json"));
  CHECK(electrical.modules[8].diagram_path == SourcePath("diagrams/control/on_off_electrical.json"));
  REQUIRE(electrical.run.trim.size() == 5);
  CHECK(electrical.run.trim[4].vary == std::vector<std::string>{"notch.P", "notch.Q"});
  CHECK(electrical.run.trim[3].vary == std::vector<std::string>{"ctl.VREF", "ctl.VWL"});
  CHECK(electrical.run.trim[3].guess ==
        std::vector<std::pair<std::string, std::string>>{{"ctl.VREF", "VWM"}, {"ctl.VWL", "VWM"}});
  CHECK(none.run.trim.size() == 3);
  CHECK(none.modules[1].diagram_path == SourcePath("diagrams/valves/valve_two_stage.json"));
  CHECK(modulated.metrics.size() == none.metrics.size());
  CHECK(modulated.metrics.front().where.file == SourcePath("cases/metrics/f111_flywheel.json"));
}

TEST_CASE("problems are reported where their text is: the derived file or the base", "[case][extends][bad-input]") {
  std::string folder = BaseFolder();
  std::string derived = WriteFile(folder, "bad.json", R"({"extends": "base.json", "name": "bad",
    "run": {"solvr": "rk4"},
    "modules": [{"instance": "ghost", "remove": true}, {"diagram": "wheel.json"}]})");
  std::string message = CaseErrorOf(derived);
  CHECK_THAT(message, Contains(folder + "/bad.json: /run/solvr: unknown key 'solvr'"));
  CHECK_THAT(message, Contains(folder + "/bad.json: /modules/0/instance: the base has no \"modules\" element 'ghost' to remove"));
  CHECK_THAT(message, Contains(folder + "/bad.json: /modules/1: in a case that extends another, each element of \"modules\" needs its \"instance\""));
  WriteFile(folder, "staged.json", R"({"extends": "base.json", "name": "staged",
    "trim": [{"stage": "w", "vary": ["WL"], "zero": ["WL"]}]})");
  std::string twice = WriteFile(folder, "twice.json", R"({"extends": "staged.json", "name": "twice",
    "trim": [{"stage": "v", "vary": ["WL"], "zero": ["WL"]}, {"stage": "v", "vary": ["WR"], "zero": ["WR"]}]})");
  CHECK_THAT(CaseErrorOf(twice), Contains(folder + "/twice.json: /trim/1/stage: \"trim\" names 'v' twice"));
  std::string plain = WriteFile(folder, "plain.json", R"({"name": "plain", "title": "t",
    "modules": [{"instance": "left", "diagram": "wheel.json"}], "run": {"t_end": 1},
    "trim": [{"stage": "w", "vary": ["W"], "zero": ["W"]}, {"stage": "w", "vary": ["W"], "zero": ["W"]}]})");
  CHECK_THAT(CaseErrorOf(plain), Contains(folder + "/plain.json: /trim/1/stage: trim stage name 'w' is used twice"));
  // A problem in the base's own text is reported in the base, at the base's pointer: here
  // the left wheel's K, given a unit of another dimension in the base.
  std::string folder2 = BaseFolder();
  WriteFile(folder2, "base.json", R"({"name": "base", "title": "t",
    "modules": [{"instance": "torque", "diagram": "torque.json"},
                {"instance": "left", "diagram": "wheel.json", "bind": {"T": "TL"}, "parameters": {"K": {"value": 1, "unit": "psi"}}}],
    "run": {"t_end": 1}})");
  std::string derived2 = WriteFile(folder2, "d.json", R"({"extends": "base.json", "name": "d",
    "modules": [{"instance": "torque", "parameters": {"TQ": {"value": 1, "unit": "ft"}}}]})");
  CHECK_THROWS_WITH(Link(LoadCase(derived2)),
                    Contains(folder2 + "/base.json: /modules/1/parameters/K: parameter K: the value's unit psi") &&
                        Contains(folder2 + "/d.json: /modules/0/parameters/TQ: parameter TQ: the value's unit ft"));
}

TEST_CASE("cases that extend each other in a circle are an error", "[case][extends][bad-input]") {
  std::string folder = NewTempFolder();
  WriteFile(folder, "a.json", R"({"extends": "b.json", "name": "a"})");
  WriteFile(folder, "b.json", R"({"extends": "a.json", "name": "b"})");
  CHECK_THAT(CaseErrorOf(folder + "/a.json"),
             Contains(folder + "/b.json: /extends: cases extend each other in a circle: ") &&
                 Contains("a.json -> ") && Contains("b.json -> "));
}

TEST_CASE("a file that cannot be read is named with the pointer that named it", "[case][bad-input]") {
  std::string folder = BaseFolder();
  std::string text = R"({"name": "x", "title": "t", "metrics": "nowhere.json",
    "modules": [{"instance": "torque", "diagram": "torque.json"},
                {"instance": "left", "diagram": "missing.json"},
                {"instance": "right", "diagram": "missing.json"}],
    "run": {"t_end": 1}})";
  std::string message = CaseErrorOf(WriteFile(folder, "case.json", text));
  // Every problem together: both instances naming the missing diagram, and the metrics file.
  CHECK_THAT(message, Contains("3 problems in the input"));
  CHECK_THAT(message, Contains(folder + "/case.json: /modules/1/diagram: " + folder + "/missing.json: cannot open the file"));
  CHECK_THAT(message, Contains(folder + "/case.json: /modules/2/diagram: " + folder + "/missing.json: cannot open the file"));
  CHECK_THAT(message, Contains(folder + "/case.json: /metrics: " + folder + "/nowhere.json: cannot open the file"));
  std::string derived = WriteFile(folder, "d.json", R"({"extends": "no_base.json", "name": "d"})");
  CHECK_THAT(CaseErrorOf(derived), Contains(folder + "/d.json: /extends: " + folder + "/no_base.json: cannot open the file"));
}
