// The brake diagram (report §III.1, eqs 1.1-1.18): each equation at a hand-computed point,
// then the brake's static, free and forced behaviour against hand calculations and the
// linear single-mass solution.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <map>

#include "engine/core/file_access.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The report's values (diagrams/brake.json cites each).
constexpr double kABP = 13.3, kCBR = 5850, kCB1 = 6.2e5, kWBB = 138 / 386.08858;
constexpr double kSB1 = 1.55 / 13.3, kFBR0 = 1330, kRBT = 6.25, kNR = 7;
constexpr double kHB1 = 0.05, kHB2 = 0.95, kRBI = 4.40, kRBO = 8.25, kMUK = 0.15, kMUKP = 0.10;
constexpr double kHOFC = 28.8, kHOFP = 0.20, kGFM = 1.5, kVFS = 17, kVFR = kVFS / 10;
const double kOmegaN = std::sqrt(kCB1 / kWBB);
const double kDB1 = 0.01 * kCB1 / kOmegaN;

std::string BrakeCase(const std::string& run, const std::string& extra = "",
                      const std::string& brake = SourcePath("diagrams/brake.json")) {
  return R"({"name": "brake_test", "title": "brake driven by pressure and wheel speed",
    "modules": [
      {"instance": "drive", "diagram": ")" + SourcePath("diagrams/examples/brake_drive.json") + R"("},
      {"instance": "brake", "diagram": ")" + brake + R"("}],
    "run": )" + run + extra + "}";
}

// Friction off: the report derives CBR and CB1 (eqs 1.13-1.14) "assuming that no frictional
// effects are present".
const std::vector<std::string> kNoFriction = {"MUK=0", "MUKP=0", "HOFC=0", "HOFP=0"};

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Static equilibrium with the discs touching and no friction: PB*ABP - FBR0 - CBR*XP = CB1*(XP - SB1).
double StaticXp(double pb) { return (pb * kABP - kFBR0 + kCB1 * kSB1) / (kCB1 + kCBR); }

Model LinkBrake() { return LinkDiagramFile("diagrams/brake.json"); }

// The torque's response on the §II.4.A bench (cases/brake_bench.json's setting): P1 psi of
// sinusoid at `cps` about 1000 psi, the wheel at 100 rad/s, from the frictionless static
// point; the first 0.9 s (the start transient, tau = 0.15 s) dropped, 20 periods fitted.
struct Response {
  double gain;          // torque over pressure amplitude, lbf*in/psi
  double phase;         // of torque against pressure, rad in (-pi, pi]
  double lag_deg;       // of torque behind pressure, -phase in degrees
  double xpd_amplitude; // of the piston velocity, in/s
};
Response BenchResponse(double cps, const std::vector<std::string>& sets, const std::string& solver,
                       const std::string& brake = SourcePath("diagrams/brake.json")) {
  double w = 2 * M_PI * cps;
  double t_end = 0.9 + 20.0 / cps;
  std::string run = "{" + solver + R"(, "max_step": )" + std::to_string(0.02 / cps) +
                    R"(, "t_end": )" + std::to_string(t_end) + R"(},
      "record": {"signals": ["PB", "TBT", "XPD"], "interval": )" + std::to_string(0.01 / cps) + "}";
  std::string initial = R"(, "initial": {"XP": )" + std::to_string(StaticXp(1000)) + "}";
  std::vector<std::string> all = {"drive.P0=1000", "drive.P1=100", "drive.FP=" + std::to_string(cps), "drive.W0=100"};
  RunResult r = RunCaseText(BrakeCase(run, initial, brake), Join(all, sets));
  std::vector<double> t, pb, tbt, xpd;
  std::vector<double> ta = Column(r, "t"), pa = Column(r, "PB"), qa = Column(r, "TBT"), va = Column(r, "XPD");
  for (std::size_t i = 0; i < ta.size(); ++i)
    if (ta[i] >= 0.9) { t.push_back(ta[i]); pb.push_back(pa[i]); tbt.push_back(qa[i]); xpd.push_back(va[i]); }
  Sinusoid p = FitSinusoid(t, pb, w), q = FitSinusoid(t, tbt, w), v = FitSinusoid(t, xpd, w);
  double phase = std::remainder(q.phase - p.phase, 2 * M_PI);
  return Response{q.amplitude / p.amplitude, phase, -phase * 180 / M_PI, v.amplitude};
}
const std::string kFrictionTolerances = R"("solver": "dopri5", "rtol": 1e-8, "atol": 1e-11)";
// The stiff variants below (a damper of 3e5 lbf*s/in on 0.36 lbf*s^2/in, a friction of infinite
// slope at rest) take an implicit solver.
const std::string kStiffTolerances = R"("solver": "cvode", "rtol": 1e-8, "atol": 1e-11)";

// MUBS at the bench's 100 rad/s (VB = 625 in/s, eq 1.10), and the torque per unit stack force (eq 1.9).
const double kBenchMubs = 0.10 + 0.05 * std::exp(-0.03 * 625.0);
const double kTorquePerForce = 2 * kRBT * kNR * kBenchMubs;

}  // namespace

TEST_CASE("brake equations at hand-computed points", "[brake][equations]") {
  Model m = LinkBrake();
  auto eval = [&](const std::string& id, std::vector<std::pair<std::string, double>> in) {
    return m.EvaluateBlock(BlockById(m, id), in);
  };
  // 1.2: XP = 0.2 in > SB1 = 0.11654 in: 6.2e5*(0.2 - 0.11654) + 4.7075*1 = 51749.1 lbf.
  CHECK_THAT(eval("1.2", {{"XP", 0.2}, {"XPD", 1.0}}), WithinRel(kCB1 * (0.2 - kSB1) + kDB1, 1e-12));
  CHECK(eval("1.2", {{"XP", 0.1}, {"XPD", 1.0}}) == 0.0);
  // A contact only pushes: 1e-5 in into the stack (6.2 lbf of spring) while separating at
  // 10 in/s (-47.1 lbf of damper) is no clamp force, where the sum would pull with -40.9 lbf.
  CHECK(kCB1 * 1e-5 + kDB1 * -10.0 < 0.0);
  CHECK(eval("1.2", {{"XP", kSB1 + 1e-5}, {"XPD", -10.0}}) == 0.0);
  CHECK_THAT(kDB1, WithinRel(4.71, 0.002));  // eq 1.15's value
  // 1.3: CB2 = 0 for a new brake.
  CHECK(eval("1.3", {{"XP", 0.2}, {"XPD", 1.0}}) == 0.0);
  // 1.1: FB = FB1 + FB2.
  CHECK(eval("1.1", {{"FB1", 3.0}, {"FB2", 4.0}}) == 7.0);
  // 1.11: VB = 6.25 in * 100 rad/s = 625 in/s.
  CHECK_THAT(eval("1.11", {{"WB", 100.0}}), WithinRel(625.0, 1e-14));
  // 1.10: at VB = 100 in/s, 0.10 + 0.05*exp(-0.03*100) = 0.1024894; odd; zero at rest;
  // in the linear region VB = 0.5 in/s: (0.10 + 0.05*exp(-0.015))*0.5 = 0.0746281.
  CHECK_THAT(eval("1.10", {{"VB", 100.0}}), WithinRel(0.10 + 0.05 * std::exp(-3.0), 1e-12));
  CHECK_THAT(eval("1.10", {{"VB", -100.0}}), WithinRel(-(0.10 + 0.05 * std::exp(-3.0)), 1e-12));
  CHECK(eval("1.10", {{"VB", 0.0}}) == 0.0);
  CHECK_THAT(eval("1.10", {{"VB", 0.5}}), WithinRel((0.10 + 0.05 * std::exp(-0.015)) * 0.5, 1e-12));
  // 1.9: TBT = 2*6.25*7*1000*0.1 = 8750 lbf*in.
  CHECK_THAT(eval("1.9", {{"FB", 1000.0}, {"MUBS", 0.1}}), WithinRel(8750.0, 1e-14));
  // 1.4 (Figure 4): 0 at rest; rising to GFM at VFR, 1.5*0.5 = 0.75 at half VFR; on the
  // seed's line 1.5 - 0.5*0.5 = 1.25 at half VFS; 1 beyond VFS; odd.
  CHECK(eval("1.4", {{"XPD", 0.0}}) == 0.0);
  CHECK_THAT(eval("1.4", {{"XPD", 0.5 * kVFR}}), WithinRel(0.75, 1e-14));
  CHECK_THAT(eval("1.4", {{"XPD", kVFR}}), WithinRel(1.5 - 0.5 * 0.1, 1e-14));  // the line, below the rise's 1.5
  CHECK_THAT(eval("1.4", {{"XPD", 0.5 * kVFS}}), WithinRel(1.25, 1e-14));
  CHECK_THAT(eval("1.4", {{"XPD", -0.5 * kVFS}}), WithinRel(-1.25, 1e-14));
  CHECK(eval("1.4", {{"XPD", 20.0}}) == 1.0);
  CHECK(eval("1.4", {{"XPD", -20.0}}) == -1.0);
  // 1.5: 1e5*1*0.15*(0.05/4.40 + 1/8.25) = 1988.64 lbf.
  CHECK_THAT(eval("1.5", {{"TBT", 1e5}, {"GF", 1.0}}), WithinRel(1e5 * kMUK * (kHB1 / kRBI + 1 / kRBO), 1e-12));
  // 1.6: 28.8 + 0.2*1000 + 1e5*0.10*0.95/6.25 = 1748.8 lbf.
  CHECK_THAT(eval("1.6", {{"TBT", 1e5}, {"GF", 1.0}, {"PB", 1000.0}}), WithinRel(1748.8, 1e-12));
  // 1.7: 1330 + 5850*0.1 = 1915 lbf.
  CHECK_THAT(eval("1.7", {{"XP", 0.1}}), WithinRel(1915.0, 1e-12));
  // 1.8: bottomed 0.001 in below SBB = 0: 6.2e5*0.001 = 620 lbf pushing back; 0 off the bottom.
  CHECK_THAT(eval("1.8", {{"XP", -0.001}, {"XPD", 0.0}}), WithinRel(620.0, 1e-12));
  CHECK(eval("1.8", {{"XP", 0.01}, {"XPD", 0.0}}) == 0.0);
  // The housing only pushes: pistons leaving it at 1 in/s from 1e-6 in deep (0.62 lbf of
  // spring, -4.71 lbf of damper) feel nothing.
  CHECK(eval("1.8", {{"XP", -1e-6}, {"XPD", 1.0}}) == 0.0);
  // 1.12a: 500*13.3 - 1000 - 1500 + 10 = 4160 lbf.
  CHECK_THAT(eval("1.12a", {{"PB", 500.0}, {"FB", 1000.0}, {"FBR", 1500.0}, {"FBB", 10.0}}),
             WithinRel(4160.0, 1e-12));
  // 1.12c: the friction terms, FKP + FOR.
  CHECK(eval("1.12c", {{"FKP", 10.0}, {"FOR", 20.0}}) == 30.0);
  // 1.12: XPDD = (100 - 30)/WBB.
  CHECK_THAT(eval("1.12", {{"FNET", 100.0}, {"FFR", 30.0}}), WithinRel(70.0 / kWBB, 1e-12));
}

TEST_CASE("brake static pressure-displacement has Figure 6's two slopes", "[brake]") {
  // Pressure ramped 0 -> 1500 psi over 50 s with the wheel at rest: quasi-static (the ramp's
  // ringing before the discs touch is v/w = 0.068 in/s / 128 rad/s = 5e-4 in).
  std::string run = R"({"solver": "dopri5", "rtol": 1e-7, "atol": 1e-9, "t_end": 50},
    "record": {"signals": ["PB", "XP"], "interval": 0.01})";
  RunResult r = RunCaseText(BrakeCase(run), Join({"drive.PRAMP=1500", "drive.TP=50"}, kNoFriction));
  std::vector<double> pb = Column(r, "PB"), xp = Column(r, "XP");
  auto slope = [&](double p_lo, double p_hi) {
    double n = 0, sp = 0, sx = 0, spp = 0, spx = 0;
    for (std::size_t i = 0; i < pb.size(); ++i)
      if (pb[i] >= p_lo && pb[i] <= p_hi) {
        n += 1; sp += pb[i]; sx += xp[i]; spp += pb[i] * pb[i]; spx += pb[i] * xp[i];
      }
    return (n * spx - sp * sx) / (n * spp - sp * sp);
  };
  // Bottomed below 100 psi (eq 1.16): XP = -(1330 - 13.3*PB)/CBB, within 0.003 in of 0.
  for (std::size_t i = 0; i < pb.size(); ++i)
    if (pb[i] < 100.0) REQUIRE(std::abs(xp[i]) < 0.003);
  // Before the discs touch (100 psi + SB1*CBR/ABP = 151 psi): ABP/CBR = 0.002274 in/psi (eq 1.13).
  CHECK_THAT(slope(105, 145), WithinRel(kABP / kCBR, 0.01));
  // After: ABP/(CBR + CB1) = 2.125e-5 in/psi (eq 1.14).
  CHECK_THAT(slope(300, 1500), WithinRel(kABP / (kCBR + kCB1), 0.01));
}

TEST_CASE("brake friction is zero at rest (Figure 4): the piston leaves the bottom at the preload's pressure", "[brake]") {
  // No static friction: the piston leaves the bottom once 13.3*PB exceeds FBR0 = 1330 lbf, at
  // 100 psi (eq 1.16). Ramped at 30 psi/s with the wheel at rest (TBT = 0), it moves at
  // 30*13.3/5850 = 0.068 in/s, inside GF's rise (VFR = 1.7 in/s), where the seal friction is a
  // damper GFM*(28.8 + 0.2*100)/VFR = 43 lbf*s/in: 2.9 lbf = 0.22 psi of lag. XP = 0.001 in
  // lies 0.001*CBR/ABP = 0.44 psi of spring travel further: 100.66 psi.
  std::string run = R"({"solver": "dopri5", "rtol": 1e-7, "atol": 1e-9, "t_end": 10},
    "record": {"signals": ["PB", "XP"], "interval": 0.005})";
  RunResult r = RunCaseText(BrakeCase(run), {"drive.PRAMP=300", "drive.TP=10"});
  std::vector<double> pb = Column(r, "PB"), xp = Column(r, "XP");
  double breakaway = 0.0;
  for (std::size_t i = 0; i < pb.size(); ++i)
    if (xp[i] > 0.001) {
      breakaway = pb[i];
      break;
    }
  // Sampled every 0.15 psi of ramp: half a sample and the damper's estimate each way.
  CHECK_THAT(breakaway, WithinAbs(100.66, 0.3));
}

TEST_CASE("brake axial natural frequency is sqrt(CB1/WBB)", "[brake]") {
  // Free response about the static point at 1000 psi, friction off, displaced by 1e-4 in.
  // Both springs act with the discs touching: w = sqrt((CB1 + CBR)/WBB) = 1323 rad/s; the
  // report quotes sqrt(CB1/WBB) = 1315 (eq 1.15). Damping ratio DB1/(2*sqrt(K*WBB)) = 0.005
  // shifts the damped frequency by a factor sqrt(1 - 0.005^2): 1e-5.
  std::string run = R"({"solver": "dopri5", "rtol": 1e-10, "atol": 1e-13, "t_end": 0.1},
    "record": {"signals": ["XPD"], "interval": 1e-6})";
  std::string initial = R"(, "initial": {"XP": )" + std::to_string(StaticXp(1000) + 1e-4) + "}";
  RunResult r = RunCaseText(BrakeCase(run, initial), Join({"drive.P0=1000"}, kNoFriction));
  std::vector<double> t = Column(r, "t"), v = Column(r, "XPD");
  std::vector<double> crossings;  // upward zero crossings of XPD, interpolated
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i - 1] < 0 && v[i] >= 0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]));
  REQUIRE(crossings.size() > 10);
  double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double omega = 2 * M_PI / period;
  CHECK_THAT(omega, WithinRel(std::sqrt((kCB1 + kCBR) / kWBB), 1e-4));
  CHECK_THAT(omega, WithinRel(1315.0, 0.01));
}

TEST_CASE("brake steady torque equals eq 1.9 with the steady forces", "[brake]") {
  // Wheel spinning at 100 rad/s (VB = 625 in/s, MUBS = 0.10 + 0.05*exp(-18.75)), 1000 psi.
  const double mubs = 0.10 + 0.05 * std::exp(-0.03 * 625.0);
  std::string run = R"({"solver": "dopri5", "rtol": 1e-9, "atol": 1e-12, "t_end": 2},
    "record": {"signals": ["TBT", "FB", "XP"], "interval": 0.01})";
  SECTION("without friction: FB = CB1*(XP - SB1) at the static XP") {
    std::string initial = R"(, "initial": {"XP": )" + std::to_string(StaticXp(1000)) + "}";
    RunResult r = RunCaseText(BrakeCase(run, initial), Join({"drive.P0=1000", "drive.W0=100"}, kNoFriction));
    double fb = kCB1 * (StaticXp(1000) - kSB1);  // 11,845 lbf
    CHECK_THAT(FinalValue(r, "FB"), WithinRel(fb, 1e-6));
    CHECK_THAT(FinalValue(r, "TBT"), WithinRel(2 * kRBT * kNR * fb * mubs, 1e-6));
  }
  SECTION("with friction, applied from rest: friction vanishes at rest, so FB creeps to the frictionless value") {
    // Applied over 1 s from 0 psi and held 1 s: at 1000 psi the friction's normal force is
    // 28.8 + 200 + TBT*(0.15*0.13258 + 0.10*0.95/6.25) = 3,860 lbf at TBT = 1.04e5 lbf*in, a
    // damper GFM*N/VFR = 3,400 lbf*s/in inside GF's rise; on the stack's K = CB1 + CBR the
    // creep's time constant is 5.5 ms, so after the 1 s hold FB is the frictionless one.
    RunResult r = RunCaseText(BrakeCase(run), {"drive.PRAMP=1000", "drive.TP=1", "drive.W0=100"});
    double fb = FinalValue(r, "FB"), tbt = FinalValue(r, "TBT");
    CHECK_THAT(fb, WithinRel(kCB1 * (StaticXp(1000) - kSB1), 1e-6));
    CHECK_THAT(tbt, WithinRel(2 * kRBT * kNR * fb * mubs, 1e-9));  // eq 1.9 holds at every instant
  }
}

TEST_CASE("brake friction neither chatters nor divides by zero as the wheel stops", "[brake]") {
  // 1000 psi held, wheel slowing linearly from 10 rad/s to rest over 1 s, then at rest: VB
  // and XPD both go to zero. The piston, at its static point, must stay there (no net force
  // acts on it, and Figure 4's friction is zero at rest: |XPD| < 0.001 in/s, FB constant), the torque follow eq 1.9 with eq 1.10's MUBS of the instantaneous VB (rising
  // as the lining slows, to 0 through the linear region |VB| < 1 in/s) without oscillation,
  // and no value turn NaN.
  std::string run = R"({"solver": "dopri5", "rtol": 1e-7, "atol": 1e-10, "t_end": 2},
    "record": {"signals": ["TBT", "XPD", "FB", "MUBS"], "interval": 0.001})";
  std::string initial = R"(, "initial": {"XP": )" + std::to_string(StaticXp(1000)) + "}";
  RunResult r = RunCaseText(BrakeCase(run, initial), {"drive.P0=1000", "drive.W0=10", "drive.WRAMP=-10", "drive.TW=1"});
  std::vector<double> t = Column(r, "t"), tbt = Column(r, "TBT"), xpd = Column(r, "XPD"), fb = Column(r, "FB");
  double fb_stuck = 0.0;
  int turns = 0;  // changes of sign of the torque's slope
  double last_slope = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    REQUIRE(std::isfinite(tbt[i]));
    if (t[i] < 0.05) continue;
    if (fb_stuck == 0.0) fb_stuck = fb[i];
    CHECK(std::abs(xpd[i]) < 0.001);
    CHECK_THAT(fb[i], WithinRel(fb_stuck, 1e-6));
    double vb = kRBT * std::max(0.0, 10.0 - 10.0 * t[i]);
    double mubs = (0.10 + 0.05 * std::exp(-0.03 * vb)) * std::min(1.0, vb / 1.0);
    CHECK_THAT(tbt[i], WithinAbs(2 * kRBT * kNR * fb_stuck * mubs, 1e-3 * tbt[0]));
    double slope = tbt[i] - tbt[i - 1];
    if (slope != 0.0 && last_slope != 0.0 && (slope > 0) != (last_slope > 0)) ++turns;
    if (slope != 0.0) last_slope = slope;
  }
  CHECK(turns == 1);  // rises as MUBS rises toward MUB1, then falls to zero: one turn
  CHECK(FinalValue(r, "TBT") == 0.0);
  CHECK(FinalValue(r, "MUBS") == 0.0);
}

TEST_CASE("brake torque response to sinusoidal pressure matches the linear single-mass solution", "[brake]") {
  // Friction off, the model is linear about 1000 psi: FB/PB = ABP*(CB1 + i*w*DB1)/(K - WBB*w^2
  // + i*w*DB1) with K = CB1 + CBR, and TBT = 2*RBT*NR*MUBS*FB at constant wheel speed.
  for (double cps : {10.0, 100.0, 1000.0}) {
    double w = 2 * M_PI * cps;
    Response r = BenchResponse(cps, kNoFriction, R"("solver": "dopri5", "rtol": 1e-9, "atol": 1e-12)");
    std::complex<double> h = kABP * std::complex<double>(kCB1, w * kDB1) /
                             std::complex<double>(kCB1 + kCBR - kWBB * w * w, w * kDB1) * kTorquePerForce;
    INFO(cps << " cps: torque/pressure " << r.gain << " vs " << std::abs(h) << ", phase " << r.phase * 180 / M_PI
              << " deg vs " << std::arg(h) * 180 / M_PI);
    CHECK_THAT(r.gain, WithinRel(std::abs(h), 2e-3));
    CHECK_THAT(r.phase, WithinAbs(std::arg(h), 2e-3));
  }
}

// The report's §II.4.A: its brake model driven by sinusoidal pressure, "the brake torque
// oscillated in response to oscillating pressure at all frequencies up to 1000 cps", with the
// phase lag of torque behind pressure 15-20 degrees at 10 cps, 40-50 at 100 cps, 110-150 at
// 1000 cps, and the 1000 cps amplitude about 20 % of the 10 cps one. Here ±100 psi about
// 1000 psi, the wheel at 100 rad/s (cases/brake_bench.json), friction on. VFS was identified
// from the 10 cps lag alone (diagrams/brake.json); the rest is predicted and compared. Why
// 100 cps (76 degrees) and the 1000 cps amplitude (2.7 %) miss, and the readings of Figure 4
// tried instead, are the two tests after this one.
TEST_CASE("brake torque responds to ±100 psi at 10, 100 and 1000 cps, against the report's §II.4.A", "[brake]") {
  const Response r10 = BenchResponse(10, {}, kFrictionTolerances), r100 = BenchResponse(100, {}, kFrictionTolerances),
                 r1000 = BenchResponse(1000, {}, kFrictionTolerances);
  const double k = kCB1 + kCBR;
  const double static_gain = kABP * kCB1 / k * kTorquePerForce;  // lbf*in/psi, the frictionless 0 Hz gain
  INFO("lags " << r10.lag_deg << ", " << r100.lag_deg << ", " << r1000.lag_deg << " deg; 1000/10 cps amplitude "
               << r1000.gain / r10.gain);
  // It responds at every frequency: at 10 cps nearly the static gain (cos of the lag), at
  // 1000 cps more than 1 % of the 10 cps amplitude.
  CHECK(r10.gain > 0.9 * static_gain);
  CHECK(r100.gain > 0.1 * r10.gain);
  CHECK(r1000.gain > 0.01 * r10.gain);
  // 10 cps: the number VFS was identified from (17.5 degrees).
  CHECK(r10.lag_deg > 15.0);
  CHECK(r10.lag_deg < 20.0);
  // 1000 cps: predicted, in the report's band.
  CHECK(r1000.lag_deg > 110.0);
  CHECK(r1000.lag_deg < 150.0);
  // 100 cps: predicted outside the report's 40-50 degrees. The piston moves within GF's rise,
  // where the friction is a damper c; the 10 cps lag gives c*w10 = tan(lag10)*(K - WBB*w10^2),
  // and the same damper at 100 cps lags atan(10*c*w10/(K - WBB*w100^2)) (analytic, 76 degrees).
  const double w10 = 2 * M_PI * 10, w100 = 2 * M_PI * 100;
  const double cw10 = std::tan(r10.lag_deg * M_PI / 180) * (k - kWBB * w10 * w10);
  CHECK_THAT(r100.lag_deg, WithinAbs(std::atan(10 * cw10 / (k - kWBB * w100 * w100)) * 180 / M_PI, 2.0));
  // 1000 cps amplitude: a single mass on the stack's spring responds at most K/(WBB*w^2 - K)
  // of its static gain whatever its friction (4.6 %), short of the report's 20 %.
  const double w1000 = 2 * M_PI * 1000;
  CHECK(r1000.gain / static_gain < k / (kWBB * w1000 * w1000 - k));
}

namespace {

// At ±100 psi the friction's normal force (eqs 1.5-1.6) barely moves from its value at the
// static point of 1000 psi, N0 = HOFC + HOFP*1000 + TBT0*(MUK*(HB1/RBI + 1/RBO) + MUKP*HB2/RBP),
// TBT0 = 97,849 lbf*in: 3,662 lbf; the sliding friction GFM*N0 = 5,493 lbf is four times the
// drive ABP*100 psi = 1,330 lbf.
double StaticNormalForce() {
  const double tbt0 = kTorquePerForce * kCB1 * (StaticXp(1000) - kSB1);
  return kHOFC + kHOFP * 1000 + tbt0 * (kMUK * (kHB1 / kRBI + 1 / kRBO) + kMUKP * kHB2 / kRBT);
}

// The brake as a linear single mass with a viscous friction c (lbf*s/in) beside the stack's
// DB1: torque over pressure, ABP*(CB1 + i*w*DB1)/(K - WBB*w^2 + i*w*(DB1 + c)) times eq 1.9.
std::complex<double> DamperBrake(double cps, double c) {
  const double w = 2 * M_PI * cps;
  return kABP * std::complex<double>(kCB1, w * kDB1) /
         std::complex<double>(kCB1 + kCBR - kWBB * w * w, w * (kDB1 + c)) * kTorquePerForce;
}

double TanDeg(double degrees) { return std::tan(degrees * M_PI / 180); }

}  // namespace

// Issue 15, the reason for each §II.4.A band. At ±100 psi the piston's velocity never leaves
// GF's linear rise below VFR (eq 1.4, Figure 4), so the friction GF*N is a viscous damper
// c = GFM*N0/VFR = 3,231 lbf*s/in and the brake a linear single mass: its lag obeys
// tan(lag) = c*w/(K - WBB*w^2), tenfold per decade of frequency (12.9-fold from 10 to 100 cps
// with the mass), where the report's 15-20 -> 40-50 degrees is 2.3- to 4.4-fold. So 17.5
// degrees at 10 cps forces 76 at 100, whatever VFR and VFS are.
TEST_CASE("brake friction at ±100 psi is a viscous damper: the lags from 10 to 1000 cps follow the linear law", "[brake]") {
  const double c = kGFM * StaticNormalForce() / kVFR, k = kCB1 + kCBR;
  std::map<double, Response> r;
  for (double cps : {10.0, 20.0, 50.0, 100.0, 1000.0}) {
    r[cps] = BenchResponse(cps, {}, kFrictionTolerances);
    const double w = 2 * M_PI * cps;
    const std::complex<double> h = DamperBrake(cps, c);
    // The piston's velocity amplitude, w*ABP*100/|K - WBB*w^2 + i*w*(DB1 + c)|: 0.13 to 0.40 in/s.
    const double v = w * kABP * 100 / std::abs(std::complex<double>(k - kWBB * w * w, w * (kDB1 + c)));
    INFO(cps << " cps: lag " << r[cps].lag_deg << " deg vs " << -std::arg(h) * 180 / M_PI << ", gain " << r[cps].gain
             << " vs " << std::abs(h) << ", XPD amplitude " << r[cps].xpd_amplitude << " vs " << v << " in/s");
    CHECK_THAT(r[cps].xpd_amplitude, WithinRel(v, 0.02));
    CHECK(r[cps].xpd_amplitude < 0.5 * kVFR);  // inside the rise: why the friction is linear
    CHECK_THAT(r[cps].lag_deg, WithinAbs(-std::arg(h) * 180 / M_PI, 0.5));
    CHECK_THAT(r[cps].gain, WithinRel(std::abs(h), 0.01));
  }
  // The damper's law, with the stack damper's lead atan(w*DB1/CB1) added back: tan of the
  // denominator's angle is (c + DB1)*w/(K - WBB*w^2).
  auto denominator_tan = [&](double cps) {
    const double w = 2 * M_PI * cps;
    return TanDeg(r[cps].lag_deg + std::atan(w * kDB1 / kCB1) * 180 / M_PI);
  };
  const double w10 = 2 * M_PI * 10;
  for (double cps : {20.0, 50.0, 100.0}) {
    const double w = 2 * M_PI * cps;
    CHECK_THAT(denominator_tan(cps) / denominator_tan(10), WithinRel((w / w10) * (k - kWBB * w10 * w10) / (k - kWBB * w * w), 0.02));
  }
  // The report's two bands allow at most tan(50)/tan(15) = 4.4 from 10 to 100 cps, about a third of the law's 12.9.
  CHECK(TanDeg(50) / TanDeg(15) < denominator_tan(100) / denominator_tan(10) / 2.5);

  // The 1000 cps amplitude. A single mass on the stack's K responds at most K/(WBB*w^2 - K) =
  // 4.6 % of its static gain, whatever its friction; a viscous friction that lags 10 cps by
  // lag10 allows at most |H(1000)|/|H(10)| <= (w10/w1000)/sin(lag10) (|H(1000)| <= ABP*CB1/(w*c),
  // |H(10)| = ABP*CB1*sin(lag10)/(w10*c)), 3.2 % here and 3.9 % for the report's lowest 15
  // degrees, whatever the mass and the stiffness: the report's 20 % is out of any viscous reach.
  const double w1000 = 2 * M_PI * 1000;
  const double ratio = r[1000].gain / r[10].gain;
  const double viscous_bound = (w10 / w1000) / std::sin(r[10].lag_deg * M_PI / 180) *
                               std::abs(std::complex<double>(kCB1, w1000 * kDB1)) / kCB1;
  INFO("1000/10 cps amplitude " << ratio << ", viscous bound " << viscous_bound);
  CHECK(ratio < viscous_bound);
  CHECK(ratio > 0.8 * viscous_bound);  // the mass takes the rest (2.7 % against 3.2 %)
  CHECK(viscous_bound < k / (kWBB * w1000 * w1000 - k));
  CHECK((w10 / w1000) / std::sin(15 * M_PI / 180) < 0.2 / 5);
  // What the report's 20 % would need of a single mass: with the torque lagging 110-150
  // degrees, |1 - r^2| = |cos(lag1000)|/(0.2*cos(lag10)) (r = w/wn, the 10 cps amplitude cos(lag10)
  // of the static one): wn = 598-425 cps, 2-3 times the seed's sqrt((CB1 + CBR)/WBB) = 210.6 cps
  // (eq 1.15's 1315 rad/s). It needs a stack 4-8 times stiffer than Figure 6's CB1, or 4-8
  // times less moving mass than the 138 lbm heat sink (17-34 lbm, a pressure plate and a disc,
  // against the report's finding that all discs move in phase); the support compliance its
  // analog had acts in series with the stack and lowers wn.
  auto implied_cps = [](double lag1000) {
    return 1000 / std::sqrt(1 + std::abs(std::cos(lag1000 * M_PI / 180)) / (0.2 * std::cos(17.5 * M_PI / 180)));
  };
  const double seed_cps = std::sqrt(k / kWBB) / (2 * M_PI);
  CHECK_THAT(seed_cps, WithinRel(210.6, 1e-3));
  CHECK_THAT(implied_cps(150), WithinRel(425, 0.01));
  CHECK_THAT(implied_cps(110), WithinRel(598, 0.01));
  CHECK(implied_cps(150) > 2 * seed_cps);
}

// The readings the seed's words favour, tried (issue 15). (1) Figure 4's GF "just off zero"
// taken literally, a Coulomb friction: the sliding friction GFM*N0 = 5,493 lbf exceeds the
// 1,330 lbf drive, so the piston never leaves the rise however narrow and creeps on the damper
// GFM*N0/VFR, whose lag tends to 90 degrees and gain to 0 as VFR shrinks: it does not respond.
// (2) A friction sub-linear in velocity, GF = GFM*(|XPD|/VFR)^n: by the describing function
// of F = a*|v|^n (fundamental a*C(n)*V^n, C(n) = 2*Gamma(1 + n/2)/(sqrt(pi)*Gamma(1.5 + n/2))),
// tan(lag)*cos(lag)^(1 - n) = a*C(n)*F0^(n - 1)*(w/(K - WBB*w^2))^n, so the report's 17.5 and
// 45 degrees give n = 0.38 and VFR = 180 in/s; it predicts 1000 cps in band (146 degrees) and
// the ratio 4.2 % (below the mass bound). It is a fit, not a reading: GF would reach GFM only
// at 180 in/s, and sit at a tenth of it at the piston's 0.13 in/s, the opposite of Figure 4's
// "GFM just off zero"; and its infinite slope at rest costs CVODE 17 million steps in the
// F-111 modulated dry stop at rtol 1e-4 (11,283 with the present rise). Not adopted.
TEST_CASE("brake friction: Figure 4 as Coulomb holds the piston at ±100 psi, and a sub-linear rise fits 10 and 100 cps", "[brake]") {
  const double n0 = StaticNormalForce(), k = kCB1 + kCBR, f0 = kABP * 100;
  SECTION("Coulomb: the rise a hundredth as wide, the piston creeps on the damper GFM*N0/VFR") {
    const double vfr = kVFR / 100;
    const Response r = BenchResponse(10, {"brake.VFR=" + std::to_string(vfr)}, kStiffTolerances);
    const std::complex<double> h = DamperBrake(10, kGFM * n0 / vfr);
    CHECK(r.xpd_amplitude < vfr);
    CHECK_THAT(r.lag_deg, WithinAbs(-std::arg(h) * 180 / M_PI, 0.5));  // 88.2 degrees
    CHECK_THAT(r.gain, WithinRel(std::abs(h), 0.02));
    CHECK(r.gain < 0.05 * kABP * kCB1 / k * kTorquePerForce);  // 3 % of the static gain
  }
  SECTION("sub-linear: n and VFR from the report's 17.5 and 45 degrees by the describing function") {
    auto g = [&](double cps) {
      const double w = 2 * M_PI * cps;
      return w / (k - kWBB * w * w);
    };
    auto lhs = [](double lag, double n) { return TanDeg(lag) * std::pow(std::cos(lag * M_PI / 180), 1 - n); };
    double lo = 0.01, hi = 1.5;  // lhs(45)/lhs(17.5) - (g100/g10)^n falls with n
    for (int i = 0; i < 60; ++i) {
      const double n = 0.5 * (lo + hi);
      (lhs(45, n) / lhs(17.5, n) > std::pow(g(100) / g(10), n) ? lo : hi) = n;
    }
    const double n = 0.5 * (lo + hi);
    const double cn = 2 * std::tgamma(1 + n / 2) / (std::sqrt(M_PI) * std::tgamma(1.5 + n / 2));
    const double a = lhs(17.5, n) / (cn * std::pow(f0, n - 1) * std::pow(g(10), n));
    const double vfr = std::pow(kGFM * n0 / a, 1 / n);
    INFO("n " << n << ", VFR " << vfr << " in/s");
    CHECK_THAT(n, WithinAbs(0.38, 0.01));
    CHECK(vfr > 10 * kVFS);  // GFM reached at ten times the present VFS: not "just off zero"
    std::string brake = ReadInputFile(SourcePath("diagrams/brake.json"));
    const std::string rise = "min(GFM*abs(XPD)/VFR, ";
    REQUIRE(brake.find(rise) != std::string::npos);
    brake.replace(brake.find(rise), rise.size(), "min(GFM*pow(abs(XPD)/VFR, " + std::to_string(n) + "), ");
    const std::string path = WriteTemp("brake_sublinear.json", brake);
    const std::vector<std::string> sets = {"brake.VFS=" + std::to_string(10 * vfr)};  // VFR = VFS/10
    const Response r10 = BenchResponse(10, sets, kStiffTolerances, path),
                   r100 = BenchResponse(100, sets, kStiffTolerances, path),
                   r1000 = BenchResponse(1000, sets, kStiffTolerances, path);
    INFO("lags " << r10.lag_deg << ", " << r100.lag_deg << ", " << r1000.lag_deg << " deg; 1000/10 cps amplitude "
                 << r1000.gain / r10.gain);
    // The describing function's identification holds in the simulation (within its neglect of
    // N's oscillation and the harmonics).
    CHECK_THAT(r10.lag_deg, WithinAbs(17.5, 1.5));
    CHECK_THAT(r100.lag_deg, WithinAbs(45, 1.5));
    // Its prediction at 1000 cps: in the report's lag band, the amplitude still under the
    // single-mass bound K/(WBB*w^2 - K) = 4.6 %.
    CHECK(r1000.lag_deg > 110.0);
    CHECK(r1000.lag_deg < 150.0);
    const double w1000 = 2 * M_PI * 1000;
    CHECK(r1000.gain / (kABP * kCB1 / k * kTorquePerForce) < k / (kWBB * w1000 * w1000 - k));
  }
}
