// The F-111 3-degree total system (report Figure 65, cases/f111_3dof/): static equilibrium on
// three gears against the moment balance about the CG, the load braking transfers to the nose
// gear against m*a*h/wheelbase, and the stop with the gear rigid fore-aft and the pitch locked
// against the flywheel system's. Expected values are hand calculations from the diagrams'
// stations and weights, or the flywheel system's run; never this system's own numbers.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kG = 386.08858;
// diagrams/airplane_3dof.json and the nose gear of cases/f111_3dof/base.json: weight, the
// gears' unsprung weights (lbm, so lbf at g0), stations from the CG and wheelbase (in).
constexpr double kWac = 60000, kWum = 644, kWun = 250, kXm = -27, kWb = 288;

RunResult RunCase(const std::string& variant, const std::vector<std::string>& sets, double t_end,
                  const std::vector<std::string>& signals) {
  Case c = LoadCase(SourcePath("cases/" + variant + ".json"));
  c.run.t_end = t_end;
  c.record.signals = signals;
  c.record.interval = 0.01;
  c.metrics.clear();  // the case's metrics need signals these tests do not record
  LinkOptions options;
  for (const std::string& s : sets) options.overrides.push_back(ParseSetArgument(s));
  Model model = Link(c, options);
  return Simulation(model, c.run, c.record, c.metrics).Run();
}

double MaxDeviation(const std::vector<double>& v, double from) {
  double d = 0;
  for (double x : v) d = std::max(d, std::abs(x - from));
  return d;
}

// Without lift, drag, thrust or rolling resistance, and the brake off, the gears carry the
// weight alone.
const std::vector<std::string> kStatic = {"airplane.LFRAC=0", "airplane.DFRAC=0", "airplane.FTH=0", "wheel.FRR=0",
                                          "nose_wheel.FRR=0", "pilot.PCP=50"};

}  // namespace

TEST_CASE("3-degree F-111 starts in static equilibrium on three gears", "[f111_3dof][slow]") {
  RunResult r = RunCase("f111_3dof/no_antiskid", kStatic, 1.0, {"FNN", "FNM", "FSN", "FSM", "Q", "TH"});
  // Moment balance about the CG of the sprung weight on the struts at XN = XM + WB and XM:
  // FSN*XN + 2*FSM*XM = 0, FSN + 2*FSM = WS, so FSN = WS*(-XM)/WB; each tire adds its
  // gear's unsprung weight. WS = 60000 - 2*644 - 250 = 58462 lbf: FSN = 5480.8 lbf,
  // FSM = 26490.6 lbf, FNN = 5730.8 lbf, FNM = 27134.6 lbf.
  const double ws = kWac - 2 * kWum - kWun;
  const double fsn = ws * (-kXm) / kWb, fsm = (ws - fsn) / 2;
  const std::vector<double> fnn = Column(r, "FNN"), fnm = Column(r, "FNM"), q = Column(r, "Q");
  CHECK_THAT(Column(r, "FSN").front(), WithinRel(fsn, 1e-4));
  CHECK_THAT(Column(r, "FSM").front(), WithinRel(fsm, 1e-4));
  CHECK_THAT(fnn.front(), WithinRel(fsn + kWun, 1e-4));
  CHECK_THAT(fnm.front(), WithinRel(fsm + kWum, 1e-4));
  // No initial bounce: over the first second the tire loads stay within 0.1 % of the
  // equilibrium and the pitch rate within 1e-4 rad/s.
  CHECK(MaxDeviation(fnn, fnn.front()) < 1e-3 * fnn.front());
  CHECK(MaxDeviation(fnm, fnm.front()) < 1e-3 * fnm.front());
  CHECK(MaxDeviation(q, 0.0) < 1e-4);
}

TEST_CASE("3-degree F-111: steady braking transfers m*a*h/wheelbase to the nose gear", "[f111_3dof][slow]") {
  // No antiskid at a pressure that cannot skid the dry tire (about half the brake-limited
  // stop's), no aerodynamic drag or thrust, so every pound of deceleration comes from the
  // ground, below the CG: the ground forces' moment h*m*a is taken by the gears' loads, a
  // nose load WB apart from the mains' (rigid-body moment balance about the CG).
  RunResult r = RunCase("f111_3dof/no_antiskid", {"airplane.DFRAC=0", "airplane.FTH=0", "pilot.PCP=1200"}, 8.0,
                        {"FNN", "FNNQ", "VFD", "HCG", "Q"});
  const std::vector<double> t = Column(r, "t"), fnn = Column(r, "FNN"), fnnq = Column(r, "FNNQ"), vfd = Column(r, "VFD"),
                            h = Column(r, "HCG");
  const double m = kWac / kG;
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > 5.0) {  // the pitch settled after the 0.5 s ramp (its period about 1 s)
      const double expected = m * (-vfd[i]) * h[i] / kWb;
      INFO("t = " << t[i] << " s: transfer " << fnn[i] - fnnq[i] << " lbf, m*a*h/WB " << expected << " lbf");
      REQUIRE(expected > 3000);  // the stop brakes hard enough to mean something
      CHECK_THAT(fnn[i] - fnnq[i], WithinRel(expected, 0.05));
      ++checked;
    }
  CHECK(checked > 100);
}

TEST_CASE("3-degree F-111 with the gear rigid fore-aft and the pitch locked stops as the flywheel system", "[f111_3dof][slow]") {
  // The same airplane, brake, hydraulics and controller; the 3-degree system differs from
  // the flywheel's by the pitch (load transfer) and the gear walk. Locked and rigid, what is
  // left is the nose gear's rolling resistance (2 % of its 5.7 klb) and how lift unloads the
  // struts: within 2 % (the bound), on the dry runway, where the stop has one answer.
  auto distance = [](const std::string& variant, const std::vector<std::string>& sets, double th0 = NAN) {
    Case c = LoadCase(SourcePath("cases/" + variant + ".json"));
    if (!std::isnan(th0)) {
      // Locked, the pitch cannot be trimmed (its acceleration is held at zero): it starts at
      // the free airplane's equilibrium attitude, its moments balanced there.
      c.initial.push_back(ValueOverride{"TH", th0, {}});
      for (RunSettings::TrimStage& stage : c.run.trim) {
        std::erase(stage.vary, "TH");
        std::erase(stage.zero, "Q");
      }
    }
    c.record.signals = {"XF"};
    c.record.interval = 0.1;
    c.metrics.clear();
    LinkOptions options;
    for (const std::string& s : sets) options.overrides.push_back(ParseSetArgument(s));
    Model model = Link(c, options);
    return FinalValue(Simulation(model, c.run, c.record, c.metrics).Run(), "XF");
  };
  const double flywheel = distance("f111/modulated", {});
  const std::vector<double> th = Column(RunCase("f111_3dof/modulated", {}, 0.01, {"TH"}), "TH");
  REQUIRE(!th.empty());
  const double th0 = th.front();
  const double locked = distance("f111_3dof/modulated", {"walk.RIGIDX=rigid", "airplane.LOCKTH=locked"}, th0);
  const double free = distance("f111_3dof/modulated", {});
  INFO("flywheel " << flywheel / 12 << " ft, 3-degree locked and rigid " << locked / 12 << " ft, free " << free / 12 << " ft");
  CHECK_THAT(locked, WithinRel(flywheel, 0.02));
  // Free, braking unloads the braked mains onto the unbraked nose: a longer stop.
  CHECK(free > locked);
}

namespace {

// The decay of the pitch swings after a braking step at t = 0: the extremes of the pitch
// attitude after 0.3 s (a zigzag with a 1e-4 rad band, so the wheel-hop ripple makes none),
// and the swing a period later over the first swing.
double PitchDecay(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"airplane.DFRAC=0", "airplane.FTH=0", "pilot.PCP=1200", "pilot.TCP=0.02"};
  all.insert(all.end(), sets.begin(), sets.end());
  RunResult r = RunCase("f111_3dof/no_antiskid", all, 4.0, {"TH"});
  const std::vector<double> t = Column(r, "t"), th = Column(r, "TH");
  constexpr double kBand = 1e-4;
  std::vector<double> extremes;
  double e = 0;
  int dir = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.3) continue;
    const double x = th[i];
    if (dir == 0) {
      e = x;
      dir = -1;  // the step pitches the nose down first
    } else if (dir * (x - e) > 0) {
      e = x;
    } else if (std::abs(x - e) > kBand) {
      extremes.push_back(e);
      dir = -dir;
      e = x;
    }
  }
  INFO("pitch extremes after the step: " << extremes.size());
  REQUIRE(extremes.size() >= 4);
  return std::abs(extremes[3] - extremes[2]) / std::abs(extremes[1] - extremes[0]);
}

}  // namespace

TEST_CASE("3-degree F-111: the tail and its pitch damper damp the pitch response to a braking step", "[f111_3dof][slow]") {
  // A braking step pitches the airplane nose-down on its struts; the tail's lift against the
  // pitch rate and the damper's deflection against it (tail_sas.json) take energy out of the
  // pitch swing, so successive swings shrink faster with them than without.
  const double with_damper = PitchDecay({});
  const double no_damper = PitchDecay({"tail.KQ=0"});
  const double no_tail = PitchDecay({"tail.TAIL=removed"});
  INFO("pitch swing a period later over the first: with tail and damper " << with_damper << ", tail without damper " << no_damper
                                                                     << ", no tail " << no_tail);
  CHECK(with_damper < no_damper);
  CHECK(no_damper < no_tail);
}

TEST_CASE("3-degree F-111: the nose gear meets a bump first, WB/VF ahead of the mains", "[f111_3dof][slow]") {
  // A 1 in (1 - cos) bump 100 ft down the runway from the CG's start (runway_profile.json);
  // rolling without brakes at about 139 kt the nose tire (WB = 288 in ahead of the mains)
  // meets it WB/VF = 0.1 s before them; a gear has met it when its tire load has risen
  // 200 lbf over what it was.
  RunResult r = RunCase("f111_3dof/no_antiskid", {"pilot.PCP=50", "runway.BUMPH=1", "runway.BUMPX=1200"}, 1.0,
                        {"FNN", "FNM", "VF"});
  const std::vector<double> t = Column(r, "t"), fnn = Column(r, "FNN"), fnm = Column(r, "FNM"), vf = Column(r, "VF");
  auto first_rise = [&](const std::vector<double>& f) {
    for (std::size_t i = 0; i < t.size(); ++i)
      if (f[i] > f.front() + 200) return t[i];
    return -1.0;
  };
  const double tn = first_rise(fnn), tm = first_rise(fnm);
  INFO("nose meets the bump at " << tn << " s, mains at " << tm << " s");
  REQUIRE(tn > 0);
  REQUIRE(tm > 0);
  CHECK(tn < tm);
  // Both cross their 200 lbf level at the same place on the bump: the interval between is
  // the wheelbase over the speed, within two recording intervals (0.01 s each).
  CHECK(std::abs((tm - tn) - kWb / vf.front()) < 0.02);
}

TEST_CASE("3-degree F-111 modulated stop: energy closes, and the dry distance is converged in the tolerance", "[f111_3dof][slow]") {
  auto run = [](const std::string& surface, double tolerance_factor) {
    Case c = LoadCase(SourcePath("cases/f111_3dof/modulated.json"));
    c.run.rtol *= tolerance_factor;
    c.run.atol *= tolerance_factor;
    LinkOptions options;
    options.overrides.push_back(ParseSetArgument("runway.SURFACE=" + surface));
    Model model = Link(c, options);
    std::map<std::string, double> m;
    for (const MetricValue& v : Simulation(model, c.run, c.record, c.metrics).Run().metrics) m[v.id] = v.value;
    return m;
  };
  const auto dry = run("dry", 1.0), dry_tight = run("dry", 0.1), wet = run("wet", 1.0);
  INFO("dry " << dry.at("DIST") << " ft, at a tenth of the tolerance " << dry_tight.at("DIST") << " ft; energy residual dry "
              << dry.at("CLOSE") << " %, wet " << wet.at("CLOSE") << " %");
  // Conservation of energy over the stop: kinetic and elastic energy lost equals the work of
  // brakes, tires, gear damping and drag less thrust (cases/metrics/f111_3dof.json CLOSE).
  CHECK(std::abs(dry.at("CLOSE")) < 1.0);
  CHECK(std::abs(wet.at("CLOSE")) < 1.0);
  // Convergence study: a tenth of rtol and atol moves the dry stop by less than 0.1 %.
  CHECK_THAT(dry_tight.at("DIST"), WithinRel(dry.at("DIST"), 1e-3));
}

// Issue 17: the on-off stops locked onto the gear walk (9.2-11.1 Hz by diagram_linearize) and
// did not end in 60 s (mechanical dry 8061 ft at 36 kt). With the walk notched out of what the
// detectors see (sensor_notch.json on the electrical controller's measured speed,
// drive_notch.json in the mechanical detector's drive, both at 10.1 Hz) each stop ends, and no
// wheel stays locked (slip above 0.9) for longer than 0.5 s above 25 kt (issue 16's criterion).
TEST_CASE("3-degree F-111 on-off stops on dry end, the gear walk notched out of what the detectors see", "[f111_3dof][slow]") {
  const std::string variant = GENERATE(as<std::string>{}, "on_off_electrical", "on_off_mechanical");
  RunResult r = RunCase("f111_3dof/" + variant, {}, 60.0, {"VF", "SR"});
  INFO(variant << ": " << r.stop_reason);
  CHECK(r.stop_reason == "stop condition 'VF <= 1[ft/s]'");
  const std::vector<double> t = Column(r, "t"), vf = Column(r, "VF"), sr = Column(r, "SR");
  const double v25 = 25 * 1852 / 0.0254 / 3600;  // in/s
  double longest = 0, since = -1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool locked = sr[i] > 0.9 && vf[i] > v25;
    if (locked && since < 0) since = t[i];
    if (!locked && since >= 0) longest = std::max(longest, t[i] - since), since = -1;
  }
  INFO("longest lock above 25 kt " << longest << " s");
  CHECK(longest <= 0.5);
}

// Issues 18 and 16: the on-off electrical controller cycles on dry in the 3-degree system, though
// not in the flywheel system. Its first release is a true skid, not a trip on a structural mode.
// Braking pitches load onto the nose and lowers the main tire's peak friction torque
// MUPK*FNM*RUR under the brake's full-pressure torque TBT; once the torque exceeds it, the wheel
// must decelerate (IW*dWW/dt = TTW - TBT, wheel_flywheel.json). The friction therefore passes its
// peak (MU/MUPK = 1 on the curve runway_flywheel.json 9.6) and falls on the far side before the
// release is commanded.
TEST_CASE("3-degree F-111 on-off electrical dry: the first release follows a true skid, the brake's torque over the tire's peak",
          "[f111_3dof][slow]") {
  RunResult r = RunCase("f111_3dof/on_off_electrical", {}, 1.5, {"VF", "REL", "MU", "MUPK", "FNM", "RUR", "TBT"});
  const std::vector<double> t = Column(r, "t"), rel = Column(r, "REL"), mu = Column(r, "MU"), mupk = Column(r, "MUPK"),
                            fnm = Column(r, "FNM"), rur = Column(r, "RUR"), tbt = Column(r, "TBT");
  std::size_t first = 0;
  while (first < t.size() && rel[first] < 0.5) ++first;
  REQUIRE(first < t.size());
  double peak_seen = 0, least_margin = INFINITY;
  for (std::size_t i = 0; i < first; ++i) {
    peak_seen = std::max(peak_seen, mu[i] / mupk[i]);
    least_margin = std::min(least_margin, mupk[i] * fnm[i] * rur[i] - tbt[i]);
  }
  const double at_release = mu[first] / mupk[first];
  INFO("first release at " << t[first] << " s; friction " << at_release << " of the peak, at most " << peak_seen
                           << " before; least peak friction torque less brake torque " << least_margin << " lbf*in");
  CHECK(least_margin < 0);      // the brake can skid the tire
  CHECK(peak_seen > 0.98);      // the friction reached its peak
  CHECK(at_release < 0.95);     // and has fallen on the far side of it
}

namespace {

// Half the peak-to-peak of the gear walk XGM over [from, to) s.
double WalkAmplitude(const RunResult& r, double from, double to) {
  const std::vector<double> t = Column(r, "t"), xg = Column(r, "XGM");
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] < to) lo = std::min(lo, xg[i]), hi = std::max(hi, xg[i]);
  return (hi - lo) / 2;
}

}  // namespace

TEST_CASE("3-degree F-111: a locked wheel on wet drives the gear walk below the speed where the friction's fall outweighs the gear's damping",
          "[f111_3dof][slow]") {
  // The wheel held by the brake slides at VS = VF, and the friction N*mu(VS) falls with VS
  // (runway_flywheel.json 9.6, wet: MU0 0.75, MUI 0.15, VC 30 ft/s, GW from the hydroplaning
  // speed): on the axle's fore-aft rate it acts as a damper N*dmu/dVS, negative, by hand
  // -14.1 lbf*s/in at 15 kt and -2.9 at 40 kt (N = 21.8 klbf), against the gear's CG of
  // 12.6 lbf*s/in (gear_walk.json ZETAG 0.05). The hand linear model of the axle (MGX, KG, CG),
  // the tread belt (MB, KX, CX; IB, KPHI, CPHI, wheel_flywheel.json) and that friction, the
  // wheel held and the airframe at constant speed, gives the walk mode 11.0-11.3 Hz at zeta
  // +0.028 at 40 kt, 0 at 24 kt and -0.028 at 15 kt: a locked wheel below about 24 kt feeds the
  // walk, the "self-excited, bounded longitudinal oscillation" of locked braked gears below
  // 40 kt ("Longitudinal Instability in Braked Landing Gear", J. Dyn. Sys., Meas., Control
  // 103(3):259, 1981). Above the speed the walk the brake's application rang dies away (by hand
  // to 0.07-0.09 of itself in 1.25 s at zeta 0.028-0.031, 43 to 40 kt; measured 0.19); below it,
  // it grows (by hand 4.0 to 5.8 times in 0.5 s at zeta -0.039 to -0.048, 12 to 9 kt; measured
  // 4.0) until the slip reverses on each rearward swing. The bounds below ask only for decay
  // and growth: the hand model leaves out the airframe, the brake's slip and the saturation.
  const std::vector<std::string> wet = {"runway.SURFACE=wet"};
  auto run = [&](const char* vf0) {
    std::vector<std::string> sets = wet;
    sets.push_back(std::string("airplane.VF0=") + vf0);
    return RunCase("f111_3dof/no_antiskid", sets, 2.25, {"XGM", "WW"});
  };
  const RunResult above = run("45 kt"), below = run("15 kt");
  // The wheel is locked in both from 0.75 s (the pilot's ramp of 0.5 s to 2800 psi).
  for (const RunResult* r : {&above, &below}) {
    const std::vector<double> t = Column(*r, "t"), ww = Column(*r, "WW");
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 0.75 && t[i] < 1.0) CHECK(ww[i] < 1.0);  // rad/s, against 24-41 rad/s rolling
  }
  const double a0 = WalkAmplitude(above, 0.75, 1.0), a1 = WalkAmplitude(above, 2.0, 2.25);
  const double b0 = WalkAmplitude(below, 0.75, 1.0), b1 = WalkAmplitude(below, 1.25, 1.5);
  INFO("45 kt: walk " << a0 << " in at 0.75-1 s, " << a1 << " in at 2-2.25 s; 15 kt: " << b0 << " in, then " << b1 << " in at 1.25-1.5 s");
  CHECK(a1 < 0.5 * a0);
  CHECK(b1 > 1.5 * b0);
}
