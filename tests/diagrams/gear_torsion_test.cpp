// The brake housing's torsional elasticity on the axle (diagrams/gear_torsion.json): the
// free response's frequency against sqrt(KT/IH), the static wind-up under a held torque
// against TBT/KT, and the rigid option.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <sstream>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinRel;

namespace {

std::string Exact(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

// The housing alone on a wheel turning at a constant 100 rad/s under a constant brake torque
// TBT0, let go from the wind-up PSI0.
std::string Housing(double tbt, double psi0, const std::string& extra_parameters) {
  const std::string wheel = DiagramJson(R"(
    {"id": "1", "type": "constant", "out": "TBT", "unit": "lbf*in", "value": )" + Exact(tbt) + R"(},
    {"id": "2", "type": "constant", "out": "WW", "unit": "rad/s", "value": 100})", "", "",
    R"({"name": "TBT", "unit": "lbf*in"}, {"name": "WW", "unit": "rad/s"})");
  const std::string folder = NewTempFolder();
  WriteFile(folder, "wheel.json", wheel);
  return R"({"name": "torsion", "title": "brake housing on its take-out", "modules": [
      {"instance": "wheel", "diagram": ")" + folder + R"(/wheel.json"},
      {"instance": "torsion", "diagram": ")" + SourcePath("diagrams/gear_torsion.json") + R"(")" + extra_parameters + R"(}],
    "initial": {"PSI": )" + Exact(psi0) + R"(},
    "run": {"solver": "cvode", "rtol": 1e-9, "atol": 1e-12, "max_step": 0.00005, "t_end": 0.1},
    "record": {"signals": ["PSI", "WBR"], "interval": 0.00001}})";
}

// The diagram's defaults: IH = 1.2 slug*ft^2 = 14.4 lbf*s^2*in, FHT = 150 Hz, so
// KT = IH*(2*pi*150)^2.
constexpr double kIh = 1.2 * 12, kFht = 150;
const double kKt = kIh * std::pow(2 * std::numbers::pi * kFht, 2);

}  // namespace

TEST_CASE("gear torsion: the free response rings at sqrt(KT/IH)", "[gear_torsion]") {
  RunResult r = RunCaseText(Housing(0, 0.01, ""));
  const std::vector<double> t = Column(r, "t"), psi = Column(r, "PSI");
  std::vector<double> up;  // upward zero crossings, linearly interpolated: the damped period
  for (std::size_t i = 1; i < t.size(); ++i)
    if (psi[i - 1] < 0 && psi[i] >= 0) up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-psi[i - 1]) / (psi[i] - psi[i - 1]));
  REQUIRE(up.size() >= 5);
  const double omega_d = 2 * std::numbers::pi * (up.size() - 1) / (up.back() - up.front());
  // Damped at ZETAT = 0.05: sqrt(1 - 0.05^2) = 0.99875 of sqrt(KT/IH), within 2 %.
  CHECK_THAT(omega_d, WithinRel(std::sqrt(kKt / kIh), 0.02));
}

TEST_CASE("gear torsion: a held brake torque winds the housing up by TBT/KT", "[gear_torsion]") {
  // 360,000 lbf*in, about a full F-111 brake; started at the static wind-up, it stays there
  // (the spring's torque balances the brake's reaction) and the brake rubs at the wheel's
  // speed, the housing at rest.
  const double tbt = 360000;
  RunResult r = RunCaseText(Housing(tbt, tbt / kKt, ""));
  for (double v : Column(r, "PSI")) CHECK_THAT(v, WithinRel(tbt / kKt, 1e-9));
  CHECK_THAT(Column(r, "WBR").back(), WithinRel(100.0, 1e-9));
}

TEST_CASE("gear torsion: rigid, the brake rubs at the wheel's speed", "[gear_torsion]") {
  RunResult r = RunCaseText(Housing(360000, 0, R"(, "parameters": {"RIGIDT": 1})"));
  for (double v : Column(r, "WBR")) CHECK(v == 100.0);  // WW - PSID with PSID held at 0
}
