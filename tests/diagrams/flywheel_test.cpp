// The flywheel airplane (§III.3a), the wheel and tire in the report's tread-belt form
// (§III.4a, §II.4.B) and the runway (§III.9a): equations at hand-computed points, then the
// static equilibrium, the report's two claims of §II.4.B, rest without NaN, free rolling and
// spin-up from a full skid.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kG = 386.08858;
constexpr double kWgear = 26500, kLfrac = 0.3, kVref = 140 * 1852 / 0.0254 / 3600;  // in/s
constexpr double kWac = 60000, kWwv = 1.667, kFrt = 35000, kSrt = 4.64;
// Eq 3a.16 at the rated pressure (PT = PTR): C = FRT/SRT.
const double kCt = kFrt / kSrt;
// Air spring table of diagrams/airplane_flywheel.json (block 3a.3a).
const std::vector<double> kStroke = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 14.5, 15};
const std::vector<double> kAirForce = {7825.4, 8417.2, 9097.1, 9886.1, 10812.2, 11913.5, 13243.9, 14881.6, 16944.2,
                                       19617.4, 23211.5, 28286.9, 35964.1, 48846.0, 74610.8, 100063.1, 149369.0};

// The stroke at which the (piecewise-linear) air spring carries `force`.
double StrokeFor(double force) {
  for (std::size_t i = 1; i < kStroke.size(); ++i)
    if (force <= kAirForce[i])
      return kStroke[i - 1] + (force - kAirForce[i - 1]) / (kAirForce[i] - kAirForce[i - 1]) * (kStroke[i] - kStroke[i - 1]);
  return kStroke.back();
}

// The flywheel tire case (cases/flywheel_tire.json) with its diagram paths made absolute.
std::string TireCase(const std::string& trim_wheel, const std::string& extra_run = "", double t_end = 3.0,
                     double interval = 0.001) {
  std::string trim = R"([{"vary": ["airplane.Z", "airplane.ZWM", "airplane.ZAR"], "zero": ["airplane.ZD", "airplane.ZWMD", "airplane.ZARD"]})";
  if (trim_wheel == "free rolling")
    trim += R"(, {"vary": ["WW", "wheel.WBLT", "wheel.PHI", "wheel.XB"], "zero": ["WW", "wheel.WBLT", "wheel.PHI", "wheel.XBD"],
                 "guess": {"WW": "VF/RUR", "wheel.WBLT": "VF/RUR"}})";
  trim += "]";
  return R"({"name": "tire", "title": "tire on the flywheel", "modules": [
      {"instance": "airplane", "diagram": ")" + SourcePath("diagrams/airplane_flywheel.json") + R"("},
      {"instance": "wheel", "diagram": ")" + SourcePath("diagrams/wheel_flywheel.json") + R"("},
      {"instance": "runway", "diagram": ")" + SourcePath("diagrams/runway_flywheel.json") + R"("},
      {"instance": "torque", "diagram": ")" + SourcePath("diagrams/examples/torque_bench.json") + R"("}],
    "trim": )" + trim + R"(,
    "run": {"solver": "cvode", "rtol": 1e-7, "atol": 1e-9, "t_end": )" + std::to_string(t_end) + extra_run + R"(},
    "record": {"signals": ["VF", "WW", "TBT", "MU", "SR", "VS", "FNM", "FDRAG", "FVM", "ZSM", "SM", "RAPP", "XF", "wheel.XB", "MUSK"],
               "interval": )" + std::to_string(interval) + "}}";
}

std::size_t ArgMax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

}  // namespace

TEST_CASE("flywheel airplane equations at hand-computed points", "[flywheel][equations]") {
  Model m = LinkDiagramFile("diagrams/airplane_flywheel.json");
  auto eval = [&](const std::string& id, std::vector<std::pair<std::string, double>> in) {
    return m.EvaluateBlock(BlockById(m, id), in);
  };
  CHECK(eval("3a.1", {{"ZWM", -3.0}, {"Z", -13.0}}) == 10.0);
  // 3a.3a: the air spring table between 10 and 11 in: 23211.5 + 0.5*(28286.9 - 23211.5).
  CHECK_THAT(eval("3a.3a", {{"ZSM", 10.5}}), WithinRel(25749.2, 1e-6));
  // 3a.3: 25000 + 0*5 + 2.19*5*5 = 25054.75 lbf.
  CHECK_THAT(eval("3a.3", {{"FVMS", 25000.0}, {"ZSMD", 5.0}, {"AVM", 2.19}}), WithinRel(25054.75, 1e-12));
  // 3a.4: deflection 3 in; off the ground 0.
  CHECK(eval("3a.4", {{"ZGO", 0.0}, {"ZWM", -3.0}}) == 3.0);
  CHECK(eval("3a.4", {{"ZGO", 0.0}, {"ZWM", 1.0}}) == 0.0);
  // 3a.15: at rest the rated deflection carries the rated load, S*C = 4.64*35000/4.64 (3a.16);
  // moving, the damping DT*S*SD with DT = 2*0.1*1.667*sqrt(7543/1.667)/4.64 = 4.8335 lbf*s/in^2
  // (3a.17-3a.19): at S = 3 in, SD = 10 in/s, 3*(7543.1 + 48.335) = 22774 lbf.
  CHECK_THAT(eval("3a.15", {{"SM", kSrt}, {"SMD", 0.0}}), WithinRel(kFrt, 1e-12));
  const double dt = 2 * 0.1 * kWwv * std::sqrt(kCt / kWwv) / kSrt;
  CHECK_THAT(dt, WithinRel(4.8335, 1e-4));
  CHECK_THAT(eval("3a.15", {{"SM", 3.0}, {"SMD", 10.0}}), WithinRel(3 * (kCt + dt * 10), 1e-12));
  // Eq 3a.16's pressure ratio: at half the rated pressure, half the spring rate.
  {
    LinkOptions options;
    options.open_inputs = true;
    options.overrides.push_back(ParseSetArgument("PT=75"));
    Model half = Link(SingleDiagramCase(SourcePath("diagrams/airplane_flywheel.json")), options);
    CHECK_THAT(half.EvaluateBlock(BlockById(half, "3a.15"), {{"SM", 3.0}, {"SMD", 0.0}}), WithinRel(3 * kCt / 2, 1e-12));
  }
  // 3a.6: a tire pulls never: max(0, ...).
  CHECK(eval("3a.6", {{"FNT", -100.0}}) == 0.0);
  // 3a.7: (20000 - 19000)/1.667 - g.
  CHECK_THAT(eval("3a.7", {{"FNM", 20000.0}, {"FVM", 19000.0}}), WithinRel(1000.0 / kWwv - kG, 1e-12));
  // 3a.10: the airplane's lift at VREF is LFRAC of its weight, 0.3*60000 = 18000 lbf; the
  // gear's share for 3a.12 is WGEAR/WAC of it, 7950 lbf.
  CHECK_THAT(eval("3a.10", {{"VF", kVref}}), WithinRel(kLfrac * kWac, 1e-9));
  CHECK_THAT(eval("3a.10g", {{"FAL", kLfrac * kWac}}), WithinRel(kLfrac * kWgear, 1e-12));
  // 3a.13 with HOLDV = 0, the seed's "W_AT is the airplane mass" against both braked mains:
  // (1200 - 2120 - 2*5000)/(60000/g).
  CHECK_THAT(eval("3a.13", {{"FAD", 2120.0}, {"FDRAG", 5000.0}}), WithinRel((0.02 * kWac - 2120 - 2 * 5000) / (kWac / kG), 1e-12));
}

TEST_CASE("wheel and runway equations at hand-computed points", "[flywheel][equations]") {
  Model w = LinkDiagramFile("diagrams/wheel_flywheel.json");
  auto wheel = [&](const std::string& id, std::vector<std::pair<std::string, double>> in) {
    return w.EvaluateBlock(BlockById(w, id), in);
  };
  CHECK_THAT(wheel("4a.1", {{"SM", 3.0}}), WithinRel(22.5, 1e-12));            // 23.5 - 3/3
  CHECK_THAT(wheel("4a.2", {{"RUR", 22.5}, {"XB", -1.0}}), WithinRel(22.0, 1e-12));  // + 0.5*(-1)
  CHECK_THAT(wheel("4a.3", {{"VF", 1000.0}, {"XBD", 2.0}, {"RUR", 22.5}, {"WBLT", 44.0}}), WithinRel(12.0, 1e-12));
  CHECK_THAT(wheel("4a.4", {{"MU", 0.5}, {"FNM", 20000.0}}), WithinRel(10000.0, 1e-12));
  // 4a.11: the attachment pulls the axle back by KX*|XB| = 5600*1 when XB = -1 in.
  CHECK_THAT(wheel("4a.11", {{"XB", -1.0}, {"XBD", 0.0}}), WithinRel(5600.0, 1e-12));
  // 4a.12: (1000 - 40*22)/1000 = 0.12; at rest the denominator is held at 1 in/s.
  CHECK_THAT(wheel("4a.12", {{"VF", 1000.0}, {"WW", 40.0}, {"RAPP", 22.0}}), WithinRel(0.12, 1e-12));
  CHECK(std::isfinite(wheel("4a.12", {{"VF", 0.0}, {"WW", 0.0}, {"RAPP", 22.0}})));
  Model r = LinkDiagramFile("diagrams/runway_flywheel.json");
  auto runway = [&](const std::string& id, std::vector<std::pair<std::string, double>> in) {
    return r.EvaluateBlock(BlockById(r, id), in);
  };
  // Dry (SURFACE 1): MU0 = 0.8, MUI = 0.4, VC = 61 ft/s = 732 in/s; at VS = 732 in/s,
  // 0.4 + 0.4/e = 0.54715; the creep factor tanh(732/12) = 1.
  CHECK_THAT(runway("9.6", {{"GW", 1.0}, {"MU0", 0.8}, {"MUI", 0.4}, {"VC", 732.0}, {"VS", 732.0}}),
             WithinRel(0.4 + 0.4 / std::exp(1.0), 1e-12));
  CHECK_THAT(runway("9.7", {{"MUS", 0.7}, {"VS", 6.0}}), WithinRel(0.7 * std::tanh(0.5), 1e-12));
  CHECK(runway("9.7", {{"MUS", 0.7}, {"VS", 0.0}}) == 0.0);
  // Wet water factor: 1 - 0.7*min(V/VP, 1), VP = 9*sqrt(150) kt = 110.2 kt; at 55.1 kt, 0.65.
  const double vp = 9 * std::sqrt(150.0) * 1852 / 0.0254 / 3600;
  CHECK_THAT(runway("9.5", {{"GWP", 0.3}, {"VF", vp / 2}}), WithinRel(0.65, 1e-12));
  CHECK_THAT(runway("9.5", {{"GWP", 0.3}, {"VF", 2 * vp}}), WithinRel(0.3, 1e-12));
  // Surface table: ice (5) MU0 = 0.18 (NASA TR R-20).
  CHECK_THAT(runway("9.1", {{"SURF", 5.0}}), WithinRel(0.18, 1e-12));
}

TEST_CASE("the airplane starts in static equilibrium on its strut and tire", "[flywheel]") {
  // At VREF the gear carries WGEAR - lift = 26500 - 7950 = 18550 lbf on the strut and that plus
  // the unsprung weight (1.667*g = 643.6 lbf) on the tire. Hand: the stroke where the air
  // spring table gives 18550 lbf; the deflection solving S*CT = 19193.6 lbf (3a.15 at rest).
  RunResult r = RunCaseText(TireCase("free rolling", "", 0.05), {"airplane.HOLDV=1"});
  const double strut = kWgear * (1 - kLfrac), tire = strut + kWwv * kG;
  const double deflection = tire / kCt;
  CHECK_THAT(Column(r, "FVM").front(), WithinRel(strut, 1e-6));
  CHECK_THAT(Column(r, "FNM").front(), WithinRel(tire, 1e-6));
  CHECK_THAT(Column(r, "ZSM").front(), WithinRel(StrokeFor(strut), 1e-6));
  CHECK_THAT(Column(r, "SM").front(), WithinRel(deflection, 1e-6));
  // No initial bounce: the strut load holds within 0.1 % over the first 50 ms.
  for (double f : Column(r, "FVM")) CHECK_THAT(f, WithinRel(strut, 1e-3));
}

TEST_CASE("the report's §II.4.B: peak-friction slip is larger at low speed, skid friction falls with speed", "[flywheel]") {
  // Flywheel held at 30 kt and at 150 kt, brake torque raised at 2e5 lbf*in/s until the
  // wheel skids (runs of 3 s); the friction peak and the final full-skid friction compared.
  auto run = [](double knots) {
    return RunCaseText(TireCase("free rolling"), {"airplane.HOLDV=1", "airplane.VF0=" + std::to_string(knots) + " kt",
                                                  "torque.TRATE=2e5", "torque.TSTART=0.1"});
  };
  RunResult slow = run(30), fast = run(150);
  std::vector<double> mu_slow = Column(slow, "MU"), mu_fast = Column(fast, "MU");
  double sr_peak_slow = Column(slow, "SR")[ArgMax(mu_slow)], sr_peak_fast = Column(fast, "SR")[ArgMax(mu_fast)];
  INFO("slip ratio at the friction peak: " << sr_peak_slow << " at 30 kt, " << sr_peak_fast << " at 150 kt; "
       "full-skid friction " << mu_slow.back() << " and " << mu_fast.back());
  CHECK(sr_peak_slow > sr_peak_fast);
  CHECK(FinalValue(slow, "SR") > 0.99);  // both runs end in a full skid
  CHECK(FinalValue(fast, "SR") > 0.99);
  CHECK(mu_slow.back() > mu_fast.back());
  // The full-skid friction is the runway's exponential at VS = VF (to the creep factor, 1 here).
  CHECK_THAT(mu_fast.back(), WithinRel(FinalValue(fast, "MUSK"), 2e-3));
}

TEST_CASE("a locked wheel and a free-rolling wheel each come to rest without a NaN", "[flywheel]") {
  SECTION("locked: the brake holds the wheel while the airplane slides to rest") {
    // Start at 20 kt with the wheel locked; 2e6 lbf*in of brake torque is four times what
    // friction can turn (0.8*26,800 lbf*22.5 in = 4.8e5 lbf*in).
    std::string text = TireCase("none", R"(, "stop": "VF <= 0.1[in/s]")", 10.0, 0.01);
    text.replace(text.find(R"("trim")"), 0, R"("initial": {"WW": 0, "wheel.WBLT": 0}, )");
    RunResult r = RunCaseText(text, {"airplane.VF0=20 kt", "torque.TRATE=1e9", "torque.TMAX=2e6", "airplane.FTH=0"});
    for (const auto& row : r.recording.rows)
      for (double v : row) REQUIRE(std::isfinite(v));
    CHECK(r.stop_reason == "stop condition 'VF <= 0.1[in/s]'");
    // Locked all the way: the slip ratio stays near 1 while the airplane still moves, and at
    // rest the wheel lies within the brake's regularization band (WREG = 0.16 rad/s).
    std::vector<double> vf = Column(r, "VF"), sr = Column(r, "SR");
    for (std::size_t i = 0; i < vf.size(); ++i)
      if (vf[i] > 20.0) CHECK(sr[i] > 0.9);
    CHECK(std::abs(FinalValue(r, "WW")) < 0.16);
  }
  SECTION("free rolling: no brake, no thrust, rolling resistance and drag bring it to rest") {
    RunResult r = RunCaseText(TireCase("free rolling", R"(, "stop": "VF <= 0.1[in/s]")", 200.0, 0.1),
                              {"airplane.VF0=10 kt", "airplane.FTH=0"});
    for (const auto& row : r.recording.rows)
      for (double v : row) REQUIRE(std::isfinite(v));
    CHECK(r.stop_reason == "stop condition 'VF <= 0.1[in/s]'");
    // From 10 kt = 202.5 in/s at 0.02 g of rolling resistance (plus a little drag): about
    // 202.5/(0.02*g*FNM/WGEAR) = 26 s; the drag and the share of load make it somewhat less.
    CHECK(r.t_final > 15.0);
    CHECK(r.t_final < 30.0);
  }
}

TEST_CASE("a free-rolling wheel keeps WW*RAPP = VF, up to the rolling resistance", "[flywheel]") {
  // Free rolling at 140 kt (speed held): the footprint creeps just enough for friction to
  // balance the rolling-resistance moment, MU = FRR = 0.02, i.e. VS = VREG*atanh(0.02/MUS) =
  // 0.30 in/s; and the belt leans back by FF/KX, shortening RAPP by KAPPA*FF/KX. Hand bound:
  // |VF - WW*RAPP|/VF <= VS/VF + KAPPA*FRR*FNM/(KX*RUR), doubled for margin.
  RunResult r = RunCaseText(TireCase("free rolling", "", 0.5), {"airplane.HOLDV=1"});
  const double vf = FinalValue(r, "VF"), fnm = FinalValue(r, "FNM");
  const double rur = 23.5 - FinalValue(r, "SM") / 3;
  const double bound = 0.30 / vf + 0.5 * 0.02 * fnm / (5600 * rur);
  double error = std::abs(vf - FinalValue(r, "WW") * FinalValue(r, "RAPP")) / vf;
  INFO("free-rolling error " << error << ", bound " << bound);
  CHECK(error <= 2 * bound);
  CHECK_THAT(FinalValue(r, "MU"), WithinRel(0.02, 0.01));
}

TEST_CASE("spin-up from a full skid traces the mu-slip curve back (report Figure 2B)", "[flywheel]") {
  // The wheel locked at 100 kt with no brake: friction spins it up; the recorded MU against SR
  // runs from the full-skid friction at SR = 1 through a peak back to free rolling.
  std::string text = TireCase("none", "", 1.5, 0.0005);
  text.replace(text.find(R"("trim")"), 0, R"("initial": {"WW": 0, "wheel.WBLT": 0}, )");
  RunResult r = RunCaseText(text, {"airplane.HOLDV=1", "airplane.VF0=100 kt"});
  std::vector<double> mu = Column(r, "MU"), sr = Column(r, "SR");
  CHECK(sr.front() > 0.99);
  CHECK(sr.back() < 0.01);
  std::size_t peak = ArgMax(mu);
  CHECK(mu[peak] > mu.front());         // friction rises from its skid value as the slip falls
  CHECK(sr[peak] < 0.5);                // the peak lies on the low-slip side
  CHECK(mu.back() < 0.1);               // back to rolling
  INFO("spin-up: skid mu " << mu.front() << ", peak " << mu[peak] << " at SR " << sr[peak]);
}
