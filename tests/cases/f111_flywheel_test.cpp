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

Stop RunF111(const std::string& variant, int surface, const std::function<void(Case&)>& modify = {},
             const std::vector<std::string>& sets = {}) {
  Case c = LoadCase(SourcePath("cases/f111/" + variant + ".json"));
  if (modify) modify(c);
  LinkOptions options;
  options.overrides.push_back(ParseSetArgument("runway.SURFACE=" + std::to_string(surface)));
  for (const std::string& set : sets) options.overrides.push_back(ParseSetArgument(set));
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

// The detector's flywheel leaving and meeting its stop is a located switch (6b.12 switching):
// with an unlocated conditional there, CVODE's error test failed on ctl.DW at t = 0.128 s at
// rtol 1e-8 with small_lu (issue 15). Now that run goes through to the stop, within the
// physical bound and within issue 16's 1 % of the no-antiskid dry stop. Since its dump is off
// below the active speed (on_off_mechanical.json 6b.19) it also equals the stop at the case's
// tolerance within issue 15's 0.1 %: the brake cannot skid the dry tire, so no release is due;
// before, the detector released 0 to 8 times by the tolerance as the wheel stopped at walking
// pace, 1848.9-1860.1 ft over rtol 1e-4..1e-8.
TEST_CASE("F-111 flywheel, on-off mechanical, dry: the stop runs at rtol 1e-8 with small_lu", "[f111]") {
  Stop tight = RunF111("on_off_mechanical", 1, [](Case& c) {
    c.run.rtol = 1e-8;
    c.run.atol = 1e-9;
    c.run.linear_solver = "small_lu";
  });
  Stop none = RunF111("no_antiskid", 1);
  Stop base = RunF111("on_off_mechanical", 1);
  INFO("distance " << tight.m.at("DIST") << " ft at rtol 1e-8, " << base.m.at("DIST") << " ft at the case's rtol, no antiskid "
                   << none.m.at("DIST") << " ft; releases " << tight.m.at("CYCLES") << " and " << base.m.at("CYCLES"));
  CHECK(tight.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CheckPhysics(tight, 0.80, true);
  CHECK(tight.m.at("DIST") <= 1.01 * none.m.at("DIST"));
  CHECK(tight.m.at("CYCLES") == 0.0);
  CHECK(base.m.at("CYCLES") == 0.0);
  CHECK(std::abs(tight.m.at("DIST") - base.m.at("DIST")) < 1e-3 * base.m.at("DIST"));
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

// Issue 16: every controller on every surface, stops to 150 s (the cases' 60 s cannot see a
// stop on flooded or ice: on ice the mains' best friction, 0.18 (NASA TR R-20), on 88.5 % of the
// weight gives under 0.16 g, 45 s from 140 kt).
namespace {

const double kKt = 1852 / 0.0254 / 3600;  // in/s per kt

struct SurfaceStop {
  Stop stop;
  double distance_ft, longest_lock_s, eff_distance;
};

// The longest time the slip stays above 0.9 while the airplane is above 25 kt, above both
// controllers' active speeds (VACT 20.4 and 23.2 kt), s.
double LongestLock(const RunResult& r) {
  const std::vector<double> t = Column(r, "t"), sr = Column(r, "SR"), vf = Column(r, "VF");
  double best = 0, start = -1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    bool locked = sr[i] > 0.9 && vf[i] > 25 * kKt;
    if (locked && start < 0) start = t[i];
    if (!locked && start >= 0) best = std::max(best, t[i] - start), start = -1;
  }
  return start >= 0 ? std::max(best, t.back() - start) : best;
}

// Distance-equivalent efficiency (14 CFR 25.109's measure): the constant fraction eta of the
// runway's peak friction MUPK*FNM that, with the run's other forces (eq 3a.13: drag, thrust;
// per braked gear M*A - FDRAG on M = WAT/NBG), gives the run's stopping distance:
// D(eta) = sum of V dV / (A + (eta*MUPK*FNM - FDRAG)/M), solved by bisection. A run braked at
// exactly its peak friction gives eta = 1 by construction.
double DistanceEquivalentEfficiency(const RunResult& r) {
  const double mass = 60000 / kG / 2;
  const std::vector<double> t = Column(r, "t"), vf = Column(r, "VF"), fd = Column(r, "FDRAG"), mupk = Column(r, "MUPK"),
                            fnm = Column(r, "FNM"), xf = Column(r, "XF");
  struct Step {
    double vdv, other, avail;
  };
  std::vector<Step> steps;
  for (std::size_t i = 1; i < t.size(); ++i) {
    double dv = vf[i - 1] - vf[i], dt = t[i] - t[i - 1];
    // dv keeps its sign (as tools/antiskid_table.py): the steps where the cycling airplane's
    // speed rises cancel part of those where it falls; dropping them overstated the efficiency.
    if (dt <= 0) continue;
    double drag = (fd[i] + fd[i - 1]) / 2, avail = (mupk[i] * fnm[i] + mupk[i - 1] * fnm[i - 1]) / 2;
    steps.push_back({(vf[i] + vf[i - 1]) / 2 * dv, dv / dt - drag / mass, avail / mass});
  }
  auto distance = [&](double eta) {
    double d = 0;
    for (const Step& s : steps) {
      double a = s.other + eta * s.avail;
      if (a <= 0) return 1e300;
      d += s.vdv / a;
    }
    return d;
  };
  const double target = xf.back() - xf.front();
  double lo = 0, hi = 2;
  for (int k = 0; k < 60; ++k) (distance((lo + hi) / 2) > target ? lo : hi) = (lo + hi) / 2;
  return (lo + hi) / 2;
}

SurfaceStop RunSurface(const std::string& controller, int surface) {
  SurfaceStop s{RunF111(controller, surface, [](Case& c) { c.run.t_end = 150; }), 0, 0, 0};
  s.distance_ft = s.stop.m.at("DIST");
  s.longest_lock_s = LongestLock(s.stop.result);
  s.eff_distance = DistanceEquivalentEfficiency(s.stop.result);
  return s;
}

std::map<std::string, SurfaceStop> RunAllControllers(int surface) {
  std::map<std::string, SurfaceStop> out;
  for (const char* k : {"no_antiskid", "on_off_mechanical", "on_off_electrical", "modulated"}) out.emplace(k, RunSurface(k, surface));
  for (const auto& [k, s] : out)
    UNSCOPED_INFO(k << ": " << s.distance_ft << " ft, longest lock " << s.longest_lock_s << " s, distance-equivalent efficiency "
                    << s.eff_distance << ", releases " << s.stop.m.at("CYCLES"));
  return out;
}

// What every stop shows: it ends; the distance-equivalent efficiency is a fraction (above 0:
// the brake does work; at most 1: no stop beats the peak friction all the way).
void CheckEveryStop(const std::map<std::string, SurfaceStop>& all) {
  for (const auto& [k, s] : all) {
    INFO(k);
    CHECK(s.stop.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
    CHECK(s.eff_distance > 0.0);
    CHECK(s.eff_distance <= 1.0);
    // The case's EFFD metric (cases/metrics/f111_flywheel.json), integrated at every step, is the
    // same definition as this file's, summed over the recorded rows: they agree to 0.01 (the
    // recording's resolution).
    CHECK_THAT(s.stop.m.at("EFFD"), WithinAbs(s.eff_distance, 0.01));
  }
}

}  // namespace

// The facts the controllers meet on each surface today (the table in tools/antiskid_table.py).
TEST_CASE("F-111 flywheel antiskid, dry: every stop ends, no controller locks the wheel", "[f111][surfaces]") {
  auto all = RunAllControllers(1);
  CheckEveryStop(all);
  for (const auto& [k, s] : all) CHECK(s.longest_lock_s <= 0.5);
  // The brake cannot skid the dry tire (brake capacity below 1), so no controller has a skid to
  // answer: each stop is the no-antiskid stop within 1 % (issue 16). The on-off detectors once
  // released on the brake's own onset (the tire's wind-up): the mechanical overrun threshold now
  // lies above that wind-up's overrun, the electrical deceleration criterion is armed only below
  // 95 % of the reference. The mechanical device's dump is off below its active speed VACT
  // (on_off_mechanical.json 6b.19), as the electrical one's: before, it released 0-8 times, by
  // tolerance, as the wheel stopped at walking pace.
  for (const char* k : {"on_off_mechanical", "on_off_electrical", "modulated"}) {
    INFO(k);
    CHECK(all.at(k).distance_ft <= 1.01 * all.at("no_antiskid").distance_ft);
  }
}

TEST_CASE("F-111 flywheel antiskid, wet: every stop ends, the electrical and modulated controllers keep the wheel turning", "[f111][surfaces]") {
  auto all = RunAllControllers(2);
  CheckEveryStop(all);
  // The reference floored by the ground speed: no lock longer than 0.5 s above 25 kt.
  CHECK(all.at("on_off_electrical").longest_lock_s <= 0.5);
  CHECK(all.at("modulated").longest_lock_s <= 0.5);
  // The mechanical detector with its locked-wheel protection against the ground speed.
  CHECK(all.at("on_off_mechanical").longest_lock_s <= 0.5);
  CHECK(all.at("no_antiskid").longest_lock_s > 0.5);  // without antiskid the wet wheel locks
  // The ordering, and 14 CFR 25.109's default for on-off systems, 0.30, met by the electrical
  // controller since its wheel speed is notched against the tire's ringing and its minimum
  // release outlasts a period of it; and its default for fully modulating systems, 0.80, met
  // since the bias's charge is current-limited (modulated.json UCDMAX: a deep skid no longer
  // charges it to UMAX and dumps the brake to return pressure).
  CHECK(all.at("no_antiskid").eff_distance <= all.at("on_off_electrical").eff_distance);
  CHECK(all.at("on_off_electrical").eff_distance <= all.at("modulated").eff_distance);
  CHECK(all.at("on_off_electrical").eff_distance >= 0.30);
  CHECK(all.at("modulated").eff_distance >= 0.80);
  // Antiskid off below the active speed (domain notes §2.5): the mechanical channel's dump is
  // off below VACT = VCUT/KLWAPP, 150 rpm at 22.3 in over 0.85 = 412 in/s of ground speed, so no
  // release is commanded once the cycling airplane is slower (on_off_mechanical.json 6b.19).
  const double vact = 150 * 2 * std::numbers::pi / 60 * 22.3 / 0.85;
  const RunResult& mechanical = all.at("on_off_mechanical").stop.result;
  const std::vector<double> vf = Column(mechanical, "VF"), iv = Column(mechanical, "IV");
  int slow = 0, released = 0;
  for (std::size_t i = 0; i < vf.size(); ++i)
    if (vf[i] < vact) ++slow, released += iv[i] > 0.0;
  INFO(released << " of " << slow << " samples of the mechanical stop below its active speed have a release current");
  CHECK(slow > 100);
  CHECK(released == 0);
}

// Issue 16: the inertia detector sees only the wheel's own deceleration; on wet from 160 kt the
// wheel slid into a lock more slowly than its threshold and stayed locked 78.7 s. The
// locked-wheel protection against the nose wheels' ground speed (on_off_mechanical.json
// 6b.16-6b.17, domain notes §2.6) releases it: no lock (slip above 0.9) lasts 0.5 s above 25 kt.
TEST_CASE("F-111 flywheel, on-off mechanical, wet from 160 kt: the locked-wheel protection lets no lock last 0.5 s", "[f111][surfaces]") {
  Stop s = RunF111("on_off_mechanical", 2, [](Case& c) { c.run.t_end = 150; }, {"airplane.VF0=160[kt]"});
  INFO("longest lock " << LongestLock(s.result) << " s, " << s.m.at("DIST") << " ft");
  CHECK(s.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CHECK(LongestLock(s.result) <= 0.5);
}

TEST_CASE("F-111 flywheel antiskid, flooded: every stop ends", "[f111][surfaces]") {
  auto all = RunAllControllers(3);
  CheckEveryStop(all);
  CHECK(all.at("no_antiskid").eff_distance <= all.at("on_off_electrical").eff_distance);
  CHECK(all.at("no_antiskid").eff_distance <= all.at("modulated").eff_distance);
}

TEST_CASE("F-111 flywheel antiskid, snow: every stop ends, the electrical and modulated controllers keep the wheel turning", "[f111][surfaces]") {
  auto all = RunAllControllers(4);
  CheckEveryStop(all);
  CHECK(all.at("on_off_electrical").longest_lock_s <= 0.5);
  CHECK(all.at("modulated").longest_lock_s <= 0.5);
  CHECK(all.at("on_off_electrical").eff_distance <= all.at("modulated").eff_distance);
}

TEST_CASE("F-111 flywheel antiskid, ice: every stop ends, the ordering holds", "[f111][surfaces]") {
  auto all = RunAllControllers(5);
  CheckEveryStop(all);
  for (const char* k : {"on_off_mechanical", "on_off_electrical", "modulated"}) CHECK(all.at(k).longest_lock_s <= 0.5);
  CHECK(all.at("no_antiskid").eff_distance <= all.at("on_off_mechanical").eff_distance);
  CHECK(all.at("no_antiskid").eff_distance <= all.at("on_off_electrical").eff_distance);
  CHECK(all.at("on_off_electrical").eff_distance <= all.at("modulated").eff_distance);
  CHECK(all.at("on_off_electrical").eff_distance >= 0.30);
}

// Issue 16: the on-off electrical stop on dry at the ends of the touchdown speeds, 100 and
// 160 kt (the touchdown study's range). Before the notch in its wheel-speed path
// (diagrams/sensor_notch.json) neither stopped in 60 s: the wheel rang at the tread belt's
// fore-aft mode after every brake step, the reference followed the ringing's peaks up and the
// deceleration detector took its troughs for skids (528 releases at 100 kt).
TEST_CASE("F-111 flywheel, on-off electrical, dry, touchdown at 100 and 160 kt: the stop ends, no worse than without antiskid", "[f111][surfaces]") {
  for (double kt : {100.0, 160.0}) {
    INFO(kt << " kt");
    auto run = [&](const std::string& variant) {
      return RunF111(variant, 1, [](Case& c) { c.run.t_end = 150; }, {"airplane.VF0=" + std::to_string(kt) + "[kt]"});
    };
    const Stop electrical = run("on_off_electrical"), none = run("no_antiskid");
    INFO("on-off electrical " << electrical.m.at("DIST") << " ft, " << electrical.m.at("CYCLES") << " releases; no antiskid "
                              << none.m.at("DIST") << " ft");
    CHECK(electrical.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
    CHECK(electrical.m.at("DIST") <= 1.01 * none.m.at("DIST"));
    if (kt == 100.0) {
      // At 100 kt the brake cannot skid the dry tire: its torque stays below the tire's peak
      // ground torque MUPK*FNM*RUR all along the unreleased stop (by hand at touchdown, 305,000
      // lbf*in at 2800 psi against 0.777*23,100 lbf*22.3 in = 400,000 lbf*in), so every release
      // would be a false one.
      const std::vector<double> tbt = Column(none.result, "TBT"), mupk = Column(none.result, "MUPK"), fnm = Column(none.result, "FNM"),
                                rur = Column(none.result, "RUR");
      double worst = 0;
      for (std::size_t i = 0; i < tbt.size(); ++i) worst = std::max(worst, tbt[i] / (mupk[i] * fnm[i] * rur[i]));
      INFO("largest brake torque over the tire's peak ground torque, no antiskid: " << worst);
      CHECK(worst < 1.0);
      CHECK(electrical.m.at("CYCLES") == 0.0);
    }
  }
}

// Tolerance study of the modulated wet stop (issue 16): the cycling no longer bifurcates with
// the step, so ten times tighter tolerances move its distance by less than 0.1 %, as on dry.
TEST_CASE("F-111 flywheel, modulated, wet: the cycling stop converges with the tolerance", "[f111][surfaces]") {
  Stop base = RunF111("modulated", 2);
  Stop tight = RunF111("modulated", 2, [](Case& c) {
    c.run.rtol /= 10;
    c.run.atol /= 10;
  });
  INFO("distance " << base.m.at("DIST") << " ft at the case's rtol, " << tight.m.at("DIST") << " ft at a tenth of it; releases "
                   << base.m.at("CYCLES") << " and " << tight.m.at("CYCLES"));
  CHECK(base.m.at("CYCLES") > 0.0);  // the antiskid acts
  CHECK(std::abs(tight.m.at("DIST") - base.m.at("DIST")) < 1e-3 * base.m.at("DIST"));
}

namespace {

// The ground speed below which a locked tire on the flooded runway spins up again, in/s: where
// its friction at full skid (runway_flywheel 9.5-9.6 at VS = VF: GW*(MUI + (MU0 - MUI)*exp(-VF/VC)),
// flooded MU0 0.7, MUI 0.1, VC 30 ft/s, GWP 0.07, VP = 9*sqrt(150) kt) first exceeds the rolling
// resistance FRR = 0.02 (wheel_flywheel 4a.6) that opposes any turning; bisection. It comes
// to 95 kt, beside the spin-up hydroplaning speed 7.7*sqrt(p) = 94 kt that NASA's tests give
// for a non-rotating tire (against 9*sqrt(p) for spin-down).
const double kFloodedVp = 9 * std::sqrt(150.0) * kKt;  // in/s

double FloodedLockedMu(double vf) { return (1 - 0.93 * std::min(vf / kFloodedVp, 1.0)) * (0.1 + 0.6 * std::exp(-vf / (30 * 12.0))); }

double FloodedSpinUpSpeed() {
  double lo = 25 * kKt, hi = kFloodedVp;  // FloodedLockedMu(lo) > FRR > FloodedLockedMu(hi)
  for (int k = 0; k < 60; ++k) (FloodedLockedMu((lo + hi) / 2) > 0.02 ? lo : hi) = (lo + hi) / 2;
  return (lo + hi) / 2;
}

// A lock of issue 16 (slip above 0.9 for longer than 0.5 s, above 25 kt), as sample indices.
struct LockSpan {
  std::size_t begin, end;  // end: the first sample no longer locked
};

std::vector<LockSpan> Locks(const RunResult& r) {
  const std::vector<double> t = Column(r, "t"), sr = Column(r, "SR"), vf = Column(r, "VF");
  std::vector<LockSpan> out;
  std::size_t start = 0;
  bool in_lock = false;
  for (std::size_t i = 0; i <= sr.size(); ++i) {
    bool locked = i < sr.size() && sr[i] > 0.9 && vf[i] > 25 * kKt;
    if (locked && !in_lock) start = i;
    if (!locked && in_lock && t[i - 1] - t[start] > 0.5) out.push_back({start, i});
    in_lock = locked;
  }
  return out;
}

// The lowest ground speed above 25 kt at which the wheel is locked, in/s; 0 if never. A lock is
// issue 16's: slip above 0.9 for longer than 0.5 s. (A skid that dips past 0.9 and is released
// within a cycle is no lock: at 32 kt on flooded the modulated wheel passes 0.9 for 78 ms in one
// skid, 495 in/s of slip velocity, as deep as its skids at 58 kt, where it is slip 0.46.)
double LowestLockedSpeed(const RunResult& r) {
  const std::vector<double> vf = Column(r, "VF");
  double lowest = 0;
  for (const LockSpan& lock : Locks(r))
    for (std::size_t j = lock.begin; j < lock.end; ++j)
      if (lowest == 0 || vf[j] < lowest) lowest = vf[j];
  return lowest;
}

}  // namespace

TEST_CASE("F-111 flywheel antiskid, flooded: the wheel spins back up once the airplane is below the spin-up speed", "[f111][surfaces]") {
  const double v_spin = FloodedSpinUpSpeed();
  CHECK(v_spin / kKt > 90.0);  // the hand value, 95 kt
  CHECK(v_spin / kKt < 100.0);
  // Released by the antiskid, the tire's friction turns the wheel again soon after the
  // airplane passes below the spin-up speed (allowing 10 % for the spin-up itself); with the
  // brake held on (no antiskid) nothing does, and the wheel stays locked far below it.
  const Stop modulated = RunF111("modulated", 3, [](Case& c) { c.run.t_end = 150; });
  const Stop locked = RunF111("no_antiskid", 3, [](Case& c) { c.run.t_end = 150; });
  INFO("spin-up speed " << v_spin / kKt << " kt; lowest locked speed: modulated " << LowestLockedSpeed(modulated.result) / kKt
                        << " kt, no antiskid " << LowestLockedSpeed(locked.result) / kKt << " kt");
  CHECK(modulated.result.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  CHECK(LowestLockedSpeed(modulated.result) > 0.9 * v_spin);
  CHECK(LowestLockedSpeed(locked.result) < 0.5 * v_spin);
}

// Issue 16, flooded: the locks of 52-57 s are total dynamic hydroplaning with the brake released,
// which no controller can overcome: above the spin-up speed (95 kt, FloodedSpinUpSpeed) the
// locked tire's friction is below the rolling resistance FRR = 0.02 that spins the free wheel
// down. So the criterion the issue means is measured: (1) the antiskid holds no brake on a locked
// wheel: from 0.5 s after each lock begins the brake torque is zero; (2) the wheel spins back up
// below the spin-up speed, in the time the friction's growth takes by hand. Below it the net
// friction torque grows as the airplane slows, (dmu/dV)*a*t*FNM*RUR, so the wheel (IW + IB =
// 18 slug*ft^2, wheel_flywheel.json) gains the 10 % of its rolling speed that ends the lock in
// t = sqrt(2*I*0.1*V/RUR/(FNM*RUR*(dmu/dV)*a)): 3.55 s at 0.62 kt/s, 23,400 lbf. The run's
// deceleration a enters the hand value (the wheel, not the airplane, is under test). The hand
// value ignores the friction's rise as the slip velocity falls, so it is an upper estimate.
TEST_CASE("F-111 flywheel antiskid, flooded: no brake is held on the hydroplaning wheel, which spins up in the hand time", "[f111][surfaces]") {
  const double v_spin = FloodedSpinUpSpeed();
  const double dmu_dv = (FloodedLockedMu(v_spin - 1) - FloodedLockedMu(v_spin + 1)) / 2;  // per in/s of speed lost
  const double inertia = 18 * 12.0;                                               // lbf*in*s^2
  for (const char* k : {"on_off_mechanical", "on_off_electrical", "modulated"}) {
    INFO(k);
    const Stop s = RunF111(k, 3, [](Case& c) { c.run.t_end = 150; });
    const RunResult& r = s.result;
    const std::vector<double> t = Column(r, "t"), vf = Column(r, "VF"), tbt = Column(r, "TBT"), fnm = Column(r, "FNM"),
                              rur = Column(r, "RUR");
    const std::vector<LockSpan> locks = Locks(r);
    REQUIRE(!locks.empty());  // the hydroplaning lock
    for (const LockSpan& lock : locks) {
      double held = 0;
      for (std::size_t i = lock.begin; i < lock.end; ++i)
        if (t[i] > t[lock.begin] + 0.5) held = std::max(held, tbt[i]);
      INFO("lock " << t[lock.begin] << "-" << t[lock.end - 1] << " s, largest brake torque after its first 0.5 s " << held << " lbf*in");
      CHECK(held == 0.0);
    }
    // The last lock ends below the spin-up speed, as long after the airplane passes it as the hand value.
    const LockSpan& last = locks.back();
    std::size_t i0 = 0;
    while (i0 < vf.size() && vf[i0] > v_spin) ++i0;
    REQUIRE(i0 < vf.size());
    auto speed_at = [&](double when) {
      std::size_t i = 0;
      while (i + 1 < t.size() && t[i] < when) ++i;
      return vf[i];
    };
    const double decel = (speed_at(t[i0] - 2) - speed_at(t[i0] + 2)) / 4;
    const double hand = std::sqrt(2 * inertia * 0.1 * v_spin / rur[i0] / (fnm[i0] * rur[i0] * dmu_dv * decel));
    const double measured = t[last.end] - t[i0];
    INFO("spin-up speed " << v_spin / kKt << " kt passed at " << t[i0] << " s; lock ends at " << vf[last.end] / kKt << " kt, "
                          << measured << " s later; hand " << hand << " s");
    CHECK(vf[last.end] < v_spin);
    CHECK(hand > 3.0);  // the hand value at this deceleration and load, 3.55 s
    CHECK(hand < 4.0);
    // The hand value is an upper bound (above); the lower bound is a margin for the friction's
    // rise with falling slip velocity that it leaves out, not a calculation.
    CHECK(measured > 0.7 * hand);
    CHECK(measured <= hand);
  }
}

// Issue 16, snow (runway_flywheel 9.1-9.2, 9.13: MU0 0.30, MUI 0.20, VC 30 ft/s, peak 0.289): a
// locked tire slides at 0.2 + 0.1*exp(-VF/VC), 0.69 of the peak at 140 kt and 0.78 at 25 kt, so
// the locked stop's distance-equivalent efficiency lies between (the last 25 kt, 3 % of the
// distance, above). The on-off controllers fail the ordering here, and why is asserted:
// the full metered brake torque is far above the tire's peak torque (275,000 against 166,000
// lbf*in at 56 kt), so the braked part of each cycle is a skid, whose friction is at most 0.78
// of the peak; and after each release the tire rolls free (friction under 0.1 of the peak)
// while the valve strokes and the brake refills its running clearance. An on-off cycle then
// averages at most 0.78*(1 - f) + 0.1*f of the peak, f the free-rolling fraction, which beats
// the lock's 0.69 only for f below 1 - 0.69/0.78 = 11.5 %. The same is reported of automotive
// antilock braking on fresh snow, somewhat better with the system off (SAE 940724). What the
// on-off controllers do meet is 14 CFR 25.109's default efficiency for on-off systems, 0.30.
TEST_CASE("F-111 flywheel antiskid, snow: the lock's hand efficiency, and why an on-off cycle cannot beat it", "[f111][surfaces]") {
  const Stop none = RunF111("no_antiskid", 4, [](Case& c) { c.run.t_end = 150; });
  INFO("no antiskid: distance-equivalent efficiency " << none.m.at("EFFD"));
  CHECK(none.m.at("EFFD") > 0.69);
  CHECK(none.m.at("EFFD") < 0.80);
  const Stop modulated = RunF111("modulated", 4, [](Case& c) { c.run.t_end = 150; });
  CHECK(modulated.m.at("EFFD") > none.m.at("EFFD"));
  for (const char* k : {"on_off_mechanical", "on_off_electrical"}) {
    INFO(k);
    const Stop s = RunF111(k, 4, [](Case& c) { c.run.t_end = 150; });
    const std::vector<double> vf = Column(s.result, "VF"), xf = Column(s.result, "XF"), mu = Column(s.result, "MU"),
                              mupk = Column(s.result, "MUPK");
    double all = 0, free = 0, braked = 0, braked_mu = 0;
    for (std::size_t i = 1; i < vf.size(); ++i) {
      if (vf[i] < 25 * kKt) continue;
      const double dx = xf[i] - xf[i - 1], ratio = mu[i] / mupk[i];
      all += dx;
      if (ratio < 0.1) free += dx;
      else braked += dx, braked_mu += ratio * dx;
    }
    INFO("free-rolling fraction " << free / all << ", braked part's mean friction " << braked_mu / braked
                                  << " of the peak; distance-equivalent efficiency " << s.m.at("EFFD"));
    CHECK(braked_mu / braked <= 0.78);
    CHECK(free / all > 0.115);
    CHECK(s.m.at("EFFD") < none.m.at("EFFD"));
    CHECK(s.m.at("EFFD") >= 0.30);
  }
}
