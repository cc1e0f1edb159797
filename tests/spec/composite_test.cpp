// Composite modules: a file of module instances with its own interface and parameters,
// instanced from a case like a diagram and flattened when the case is loaded.
#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

std::string DiagramFile(const std::string& relative) { return SourcePath("diagrams/" + relative); }

// Control line option c feeding the brake, as in cases/examples/brake_line_c.json; the piston
// motion XP, XPD stays inside. NR, the brake's rotor count, is passed down.
const std::string kChannel = R"({"name": "brake_channel", "title": "line option c and the brake", "source": "test",
  "interface": {
    "inputs": [{"name": "PMV", "unit": "psi"}, {"name": "ACV1", "unit": "in^2"}, {"name": "ACV2", "unit": "in^2"},
               {"name": "WB", "unit": "rad/s"}],
    "outputs": [{"name": "PB", "unit": "psi"}, {"name": "TBT", "unit": "lbf*in"}, {"name": "QCV1", "unit": "in^3/s"}]},
  "parameters": {"NR": {"value": 7, "unit": "1", "source": "brake.json"}},
  "modules": [
    {"instance": "line", "diagram": ")" + DiagramFile("hydraulics/line_option_c.json") + R"("},
    {"instance": "brake", "diagram": ")" + DiagramFile("brake.json") + R"(", "parameters": {"NR": "NR"}}]})";

// The supply, the valve stand-in, a channel per side and a wheel drive per side; `left` and
// `right` are the channels' module entries.
std::string TwoChannelCase(const std::string& left, const std::string& right) {
  return R"({"name": "two_channels", "title": "t",
    "modules": [
      {"instance": "supply", "diagram": ")" + DiagramFile("examples/supply_pressure.json") + R"(", "parameters": {"PSUP": 1500}},
      {"instance": "valve", "diagram": ")" + DiagramFile("hydraulics/control_valve_standin.json") + R"("},
      )" + left + ",\n" + right + R"(,
      {"instance": "drive_l", "diagram": ")" + DiagramFile("examples/brake_drive.json") + R"(", "bind": {"PB": "PB_BENCH_L", "WB": "WB_L"}, "parameters": {"W0": 100}},
      {"instance": "drive_r", "diagram": ")" + DiagramFile("examples/brake_drive.json") + R"(", "bind": {"PB": "PB_BENCH_R", "WB": "WB_R"}, "parameters": {"W0": 50}}],
    "run": {"solver": "rk4", "dt": 2e-6, "t_end": 0.05},
    "record": {"interval": 0.0005, "signals": [)";
}

RunResult Run(const std::string& path, const std::vector<std::string>& signals) {
  Case c = LoadCase(path);
  for (const std::string& s : signals) c.record.signals.push_back(s);
  Model model = Link(c);
  return Simulation(model, c.run, c.record).Run();
}

}  // namespace

TEST_CASE("a composite instanced twice gives the very signals of its modules written out flat", "[composite]") {
  std::string folder = NewTempFolder();
  std::string channel = WriteFile(folder, "channel.json", kChannel);
  std::string composed = WriteFile(folder, "composed.json", TwoChannelCase(
      R"({"instance": "left", "diagram": ")" + channel + R"(", "bind": {"PB": "PB_L", "TBT": "TBT_L", "WB": "WB_L"}})",
      R"({"instance": "right", "diagram": ")" + channel + R"(", "bind": {"PB": "PB_R", "TBT": "TBT_R", "WB": "WB_R", "QCV1": "QCV1_R"}, "parameters": {"NR": 5}})") + "]}}");
  // The same four instances with the binds the composite implies: its inside names (XP, XPD
  // and the rest) become the instance's, here written XP_L, XPD_L, ...
  std::string line = DiagramFile("hydraulics/line_option_c.json"), brake = DiagramFile("brake.json");
  std::string flat = WriteFile(folder, "flat.json", TwoChannelCase(
      R"({"instance": "left_line", "diagram": ")" + line + R"(", "bind": {"PB": "PB_L", "XP": "XP_L", "XPD": "XPD_L", "PCV": "PCV_L", "QB": "QB_L", "VIN": "VIN_L"}},
      {"instance": "left_brake", "diagram": ")" + brake + R"(", "bind": {"PB": "PB_L", "WB": "WB_L", "TBT": "TBT_L", "XP": "XP_L", "XPD": "XPD_L", "FB": "FB_L", "MUBS": "MUBS_L"}, "parameters": {"NR": 7}})",
      R"({"instance": "right_line", "diagram": ")" + line + R"(", "bind": {"PB": "PB_R", "QCV1": "QCV1_R", "XP": "XP_R", "XPD": "XPD_R", "PCV": "PCV_R", "QB": "QB_R", "VIN": "VIN_R"}},
      {"instance": "right_brake", "diagram": ")" + brake + R"(", "bind": {"PB": "PB_R", "WB": "WB_R", "TBT": "TBT_R", "XP": "XP_R", "XPD": "XPD_R", "FB": "FB_R", "MUBS": "MUBS_R"}, "parameters": {"NR": 5}})") + "]}}");
  std::vector<std::pair<std::string, std::string>> same = {
      {"PB_L", "PB_L"}, {"TBT_L", "TBT_L"}, {"PB_R", "PB_R"}, {"TBT_R", "TBT_R"}, {"QCV1", "QCV1"},
      {"left.XP", "XP_L"}, {"right.XP", "XP_R"}, {"left.FB", "FB_L"}, {"right.FB", "FB_R"},
      {"left.line.QBL", "left_line.QBL"}, {"right.brake.FNET", "right_brake.FNET"}};
  std::vector<std::string> composed_names, flat_names;
  for (const auto& [c, f] : same) {
    composed_names.push_back(c);
    flat_names.push_back(f);
  }
  RunResult a = Run(composed, composed_names);
  RunResult b = Run(flat, flat_names);
  for (const auto& [c, f] : same) {
    INFO(c << " against " << f);
    std::vector<double> x = Column(a, c), y = Column(b, f);
    REQUIRE(x.size() == y.size());
    CHECK(x == y);  // bit for bit: the same blocks in the same order
  }
  // The brakes take hold after about 0.035 s (as in cases/examples/brake_line_c.json); the
  // right one has 5 rotors against the left's 7: the two channels differ.
  CHECK(Column(a, "TBT_L") != Column(a, "TBT_R"));
}

TEST_CASE("a composite's parameter is passed down and set from the case or the command line", "[composite]") {
  // A wheel and its torque source; the composite's KW is the wheel's K. Steady state W = TQ/K.
  std::string folder = NewTempFolder();
  WriteFile(folder, "wheel.json", kWheelDiagram);
  WriteFile(folder, "torque.json", kTorqueDiagram);
  WriteFile(folder, "axle.json", R"({"name": "axle", "title": "t", "source": "test",
    "interface": {"outputs": [{"name": "W", "unit": "1/s"}]},
    "parameters": {"KW": {"value": 2, "unit": "lbf*in*s", "source": "test"}},
    "modules": [{"instance": "torque", "diagram": "torque.json"},
                {"instance": "wheel", "diagram": "wheel.json", "bind": {"T": "TL"}, "parameters": {"K": "KW"}}]})");
  std::string path = WriteFile(folder, "case.json", R"({"name": "c", "title": "t",
    "modules": [{"instance": "a", "diagram": "axle.json", "bind": {"W": "WA"}},
                {"instance": "b", "diagram": "axle.json", "bind": {"W": "WB"}, "parameters": {"KW": 4}},
                {"instance": "c", "diagram": "axle.json", "bind": {"W": "WC"}}],
    "parameters": {"c.KW": {"value": 16, "unit": "lbf*in*s"}},
    "run": {"solver": "dopri5", "rtol": 1e-10, "atol": 1e-12, "t_end": 20}})");
  Case c = LoadCase(path);
  Model model = Link(c);
  CHECK(model.FindSignal("a.wheel.WD") >= 0);  // internal names carry the instance path
  CHECK(model.FindSignal("a.TR") >= 0);        // a name inside the composite is the instance's
  RunResult r = Simulation(model, c.run, c.record).Run();
  CHECK_THAT(FinalValue(r, "WA"), WithinRel(8.0 / 2, 1e-8));   // the composite's default
  CHECK_THAT(FinalValue(r, "WB"), WithinRel(8.0 / 4, 1e-8));   // the instance's parameters
  CHECK_THAT(FinalValue(r, "WC"), WithinRel(8.0 / 16, 1e-8));  // the case's parameters
  LinkOptions options;
  options.overrides = {ParseSetArgument("a.KW=1 lbf*ft*s")};  // 12 lbf*in*s
  Model set = Link(c, options);
  CHECK_THAT(FinalValue(Simulation(set, c.run, c.record).Run(), "WA"), WithinRel(8.0 / 12, 1e-8));
  options.overrides = {ParseSetArgument("a.KQ=1")};
  CHECK_THROWS_WITH(Link(c, options), Contains("--set a.KQ=1: composite instance 'a' has no parameter 'KQ'"));
}

TEST_CASE("bad composites are reported with file and pointer", "[composite][bad-input]") {
  std::string folder = NewTempFolder();
  WriteFile(folder, "wheel.json", kWheelDiagram);
  WriteFile(folder, "torque.json", kTorqueDiagram);
  std::string bad = WriteFile(folder, "bad.json", R"({"name": "bad", "title": "t", "source": "test",
    "interface": {"inputs": [{"name": "T", "unit": "lbf*in"}], "outputs": [{"name": "W", "unit": "1/s"}, {"name": "Q", "unit": "in"}]},
    "modules": [{"instance": "one", "diagram": "wheel.json", "bind": {"TT": "T"}, "parameters": {"K": "KX"}},
                {"instance": "one", "diagram": "wheel.json"},
                {"instance": "two", "diagram": "wheel.json", "bind": {"W": "T"}}]})");
  std::string path = WriteFile(folder, "case.json", R"({"name": "c", "title": "t",
    "modules": [{"instance": "torque", "diagram": "torque.json"},
                {"instance": "g", "diagram": "bad.json", "bind": {"X": "TL"}}],
    "run": {"t_end": 1}})");
  std::string message = CaseErrorOf(path);
  CHECK_THAT(message, Contains(bad + ": /modules/1/instance: instance name 'one' is used twice"));
  // The parts' names are checked once the shape is right: without the twice-used name.
  WriteFile(folder, "bad.json", R"({"name": "bad", "title": "t", "source": "test",
    "interface": {"inputs": [{"name": "T", "unit": "lbf*in"}], "outputs": [{"name": "W", "unit": "1/s"}, {"name": "Q", "unit": "in"}]},
    "modules": [{"instance": "one", "diagram": "wheel.json", "bind": {"TT": "T"}, "parameters": {"K": "KX"}},
                {"instance": "two", "diagram": "wheel.json", "bind": {"T": "W"}},
                {"instance": "three", "diagram": "wheel.json", "bind": {"W": "T"}}]})");
  message = CaseErrorOf(path);
  CHECK_THAT(message, Contains(path + ": /modules/1/bind/X: 'X' is not an interface signal of composite bad"));
  CHECK_THAT(message, Contains(bad + ": /modules/0/bind/TT: 'TT' is not an interface signal of t"));
  CHECK_THAT(message, Contains(bad + ": /modules/0/parameters/K: 'KX' is not a parameter of composite bad"));
  CHECK_THAT(message, Contains(bad + ": /modules/1: name clash in composite bad: 'W' is output by both one and two"));
  CHECK_THAT(message, Contains(bad + ": /modules/2/bind/W: 'T' is an input of composite bad; three may not output it"));
  CHECK_THAT(message, Contains(bad + ": /interface/outputs/1: interface output 'Q' of composite bad is output by none of its parts"));
}

TEST_CASE("composites that contain each other in a circle are an error", "[composite][bad-input]") {
  std::string folder = NewTempFolder();
  auto composite = [&](const std::string& name, const std::string& inner) {
    return WriteFile(folder, name + ".json", R"({"name": ")" + name + R"(", "title": "t", "source": "test",
      "modules": [{"instance": "inner", "diagram": ")" + inner + R"(.json"}]})");
  };
  std::string a = composite("a", "b");
  std::string b = composite("b", "a");
  std::string path = WriteFile(folder, "case.json", R"({"name": "c", "title": "t",
    "modules": [{"instance": "x", "diagram": "a.json"}], "run": {"t_end": 1}})");
  CHECK_THAT(CaseErrorOf(path), Contains(b + ": /modules/0/diagram: composites contain each other in a circle: ") &&
                                    Contains("a.json -> ") && Contains("b.json -> "));
}
