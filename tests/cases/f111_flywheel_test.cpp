// The F-111 flywheel total system (report Figure 64): each variant against physical bounds
// and the energy balance, the ordering of variants, and convergence. The expected values are
// bounds from hand calculations, never the program's own numbers.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kG = 386.08858;
const double kVref = 140 * 1852 / 0.0254 / 3600;  // in/s

struct Stop {
  RunResult result;
  std::map<std::string, double> m;  // metrics by id, in their units
};

Stop RunF111(const std::string& variant, int surface, const std::function<void(Case&)>& modify = {}) {
  Case c = LoadCase(SourcePath("cases/f111/" + variant + ".json"));
  if (modify) modify(c);
  LinkOptions options;
  options.overrides.push_back(ParseSetArgument("runway.SURFACE=" + std::to_string(surface)));
  Model model = Link(c, options);
  Stop s{Simulation(model, c.run, c.record, c.metrics).Run(), {}};
  for (const MetricValue& v : s.result.metrics) s.m[v.id] = v.value;
  return s;
}

// The shortest stop physics allows from 140 kt to 1 ft/s, in ft: both braked main tires at the
// top of their friction curve all the way (MU0, an upper bound of the runway's friction), each
// with its gear's load less its share of the lift, the airplane's aerodynamic drag helping,
// its thrust opposing, on the airplane's mass (eq 3a.13). With a(v) = (A + k*v^2)/WAT,
// A = 2*MU0*(WGEAR + WWV*g) - FTH, k = CAD - 2*MU0*CAL*WGEAR/WAC:
// x = WAT/(2k) * ln((A + k*V0^2)/(A + k*V1^2)) (the airplane diagram's values).
double DistanceBound(double mu0) {
  const double wac = 60000, wgear = 26500, wwv = 1.667, wat = wac / kG;
  const double cal = 0.3 * wac / (kVref * kVref), cad = 0.08 * wac / (kVref * kVref), fth = 0.02 * wac;
  const double a = 2 * mu0 * (wgear + wwv * kG) - fth, k = cad - 2 * mu0 * cal * wgear / wac, v0 = kVref, v1 = 12.0;
  return wat / (2 * k) * std::log((a + k * v0 * v0) / (a + k * v1 * v1)) / 12.0;
}

void CheckPhysics(const Stop& s, double mu0, bool antiskid) {
  INFO("distance " << s.m.at("DIST") << " ft (bound " << DistanceBound(mu0) << "), efficiency " << s.m.at("EFF")
                   << ", cycles " << s.m.at("CYCLES") << ", energy residual " << s.m.at("CLOSE") << " %");
  CHECK(s.m.at("DIST") > DistanceBound(mu0));
  CHECK(s.m.at("EFF") > 0.0);
  CHECK(s.m.at("EFF") < 1.0);
  CHECK(s.m.at("EFFD") > 0.0);  // the distance-equivalent fraction of the peak friction
  CHECK(s.m.at("EFFD") < 1.0);
  CHECK(std::abs(s.m.at("CLOSE")) < 1.0);  // percent
  if (!antiskid) CHECK(s.m.at("CYCLES") == 0.0);
}

}  // namespace

TEST_CASE("F-111 flywheel stops: the physical bound on the shortest stop", "[f111]") {
  // Hand check of the bound itself at MU0 = 0.8: at the deceleration without lift, A/WAT, held
  // constant, V0^2/(2*A/WAT) = 1233 ft; the lift's relief outweighs the drag's help (k < 0),
  // so the deceleration at speed is lower and the exact bound longer: 1365 ft.
  CHECK_THAT(DistanceBound(0.8), WithinAbs(1365.0, 5.0));
}

TEST_CASE("F-111 flywheel, modulated, dry and wet", "[f111]") {
  Stop dry = RunF111("modulated", 1), wet = RunF111("modulated", 2);
  CHECK(dry.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CHECK(wet.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CheckPhysics(dry, 0.80, true);
  CheckPhysics(wet, 0.75, true);
  CHECK(wet.m.at("DIST") > dry.m.at("DIST"));  // less friction, a longer stop
  CHECK(wet.m.at("CYCLES") > 0.0);             // the brake can skid the wet tire: antiskid acts
  // Dry, the brake's peak torque is short of the tire's peak ground torque at the static load
  // (brake capacity below 1: eq 1.9 at 2800 psi against 0.78*27,144 lbf*22.3 in), so the
  // tire never passes its friction peak and the controller commands no release.
  CHECK(dry.m.at("BCAP") < 1.0);
  CHECK(dry.m.at("CYCLES") == 0.0);
}

TEST_CASE("F-111 flywheel, on-off electrical, dry", "[f111]") {
  Stop dry = RunF111("on_off_electrical", 1);
  CHECK(dry.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CheckPhysics(dry, 0.80, true);
}

TEST_CASE("F-111 flywheel, on-off mechanical, dry", "[f111]") {
  Stop dry = RunF111("on_off_mechanical", 1);
  CHECK(dry.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CheckPhysics(dry, 0.80, true);
}

TEST_CASE("F-111 flywheel, no antiskid: on the wet runway the wheel locks and the stop is longer", "[f111]") {
  Stop dry = RunF111("no_antiskid", 1);
  CheckPhysics(dry, 0.80, false);
  // Wet: the locked tire slides at the skid friction; by the modulated stop's end it is still
  // going, and its slip reaches a full skid.
  Stop modulated = RunF111("modulated", 2);
  Stop locked = RunF111("no_antiskid", 2, [&](Case& c) { c.run.t_end = modulated.m.at("TSTOP"); });
  CHECK(locked.m.at("SRMAX") > 0.95);
  CHECK(locked.m.at("VEND") > 5.0);  // kt, still moving when the modulated airplane has stopped
  CHECK(locked.m.at("EFF") < modulated.m.at("EFF"));
}

TEST_CASE("F-111 flywheel stop converges: ten times tighter tolerance moves it less than 0.1 %", "[f111]") {
  Stop base = RunF111("modulated", 1);
  Stop tight = RunF111("modulated", 1, [](Case& c) {
    c.run.rtol /= 10;
    c.run.atol /= 10;
  });
  INFO("distance " << base.m.at("DIST") << " ft at rtol 1e-6, " << tight.m.at("DIST") << " ft at 1e-7");
  CHECK(std::abs(tight.m.at("DIST") - base.m.at("DIST")) < 1e-3 * base.m.at("DIST"));
}

// The sensor gives nothing below 150 rpm (sensor_wheel_speed FCUT); at its calibration radius
// of 22.3 in that is a ground speed of 150*2*pi/60*22.3 = 350.3 in/s. Once the airplane itself
// is slower, a wheel that reads nothing is not a skid: the antiskid must be off (domain notes
// §2.5) and command no release. With the modulated controller's former 15 kt (304 in/s)
// threshold, below the cut-off, the locked-wheel protection released fully at 28 ft/s.
TEST_CASE("F-111 flywheel, modulated: no release is commanded for the sensor's vanished signal below its cut-off", "[f111]") {
  const double cut_off = 150 * 2 * std::numbers::pi / 60 * 22.3;  // in/s
  Stop dry = RunF111("modulated", 1);
  const std::vector<double> vf = Column(dry.result, "VF"), iv = Column(dry.result, "IV");
  int slow = 0, released = 0;
  for (std::size_t i = 0; i < vf.size(); ++i) {
    if (vf[i] >= cut_off) continue;
    ++slow;
    if (iv[i] > 0.0) ++released;
  }
  INFO(released << " of " << slow << " samples below the cut-off speed have a release current");
  CHECK(slow > 100);  // the stop runs on well below the cut-off, from 17.3 kt to 0.6 kt
  CHECK(released == 0);
}
