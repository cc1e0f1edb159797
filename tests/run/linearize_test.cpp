// The linear model about an operating point (engine/run/linearize.h) and its modes and
// frequency responses (engine/run/modal_analysis.h), against systems whose answers are known
// in closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "engine/core/error.h"
#include "engine/run/linearize.h"
#include "engine/run/modal_analysis.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The repository's example: M*XDD = F - C*X - D*XD with M = 0.358 lbf*s^2/in, C = 6.2e5
// lbf/in, D = 2*ZETA*sqrt(C*M), ZETA = 0.05 (diagrams/examples/spring_mass_damper.json).
constexpr double kM = 0.358, kC = 6.2e5, kZeta = 0.05;
const double kD = 2 * kZeta * std::sqrt(kC * kM);

std::vector<double> InitialStateOf(const Model& model) {
  std::vector<double> x(static_cast<std::size_t>(model.num_states()), 0.0);
  model.InitialState(x.data());
  return x;
}

LinearModel SpringMassDamper(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  static Model model = LinkDiagramFile("diagrams/examples/spring_mass_damper.json");
  RunState state = model.NewRunState(0.0);
  return Linearize(model, state, 0.0, InitialStateOf(model), inputs, outputs);
}

// Two equal masses in a chain: ground -k- m1 -k- m2, undamped. Its natural frequencies are
// omega^2 = (k/m)(3 -+ sqrt 5)/2 (the eigenvalues of M^-1 K with K = k[[2, -1], [-1, 1]]).
constexpr double kChainM = 0.5, kChainK = 2.0e4;
const std::string kChain = DiagramJson(
    R"({"id": "a1", "type": "function", "out": "A1", "unit": "in/s^2", "expr": "(-K*X1 + K*(X2 - X1))/M"},
       {"id": "v1", "type": "integrator", "out": "V1", "unit": "in/s", "in": "A1", "initial": 0},
       {"id": "x1", "type": "integrator", "out": "X1", "unit": "in", "in": "V1", "initial": 0.01},
       {"id": "a2", "type": "function", "out": "A2", "unit": "in/s^2", "expr": "-K*(X2 - X1)/M"},
       {"id": "v2", "type": "integrator", "out": "V2", "unit": "in/s", "in": "A2", "initial": 0},
       {"id": "x2", "type": "integrator", "out": "X2", "unit": "in", "in": "V2", "initial": 0})",
    R"("M": {"value": 0.5, "unit": "lbf*s^2/in", "source": "test"},
       "K": {"value": 2.0e4, "unit": "lbf/in", "source": "test"})");

}  // namespace

TEST_CASE("the spring-mass-damper's eigenvalues are -zeta*wn +- j*wn*sqrt(1 - zeta^2)", "[linearize]") {
  LinearModel lin = SpringMassDamper({"F"}, {"X"});
  std::vector<Mode> modes = Modes(lin);
  REQUIRE(modes.size() == 1);
  const double wn = std::sqrt(kC / kM);
  const std::complex<double> expected(-kZeta * wn, wn * std::sqrt(1 - kZeta * kZeta));
  CHECK(std::abs(modes[0].eigenvalue - expected) <= 1e-8 * std::abs(expected));
  CHECK_THAT(modes[0].frequency_hz, WithinRel(wn / (2 * std::numbers::pi), 1e-8));
  CHECK_THAT(modes[0].damping_ratio, WithinRel(kZeta, 1e-7));
  CHECK(modes[0].oscillatory);
  CHECK(modes[0].module == "");  // a diagram alone: the instance has no name
  // A = [[0, 1], [-C/M, -D/M]] in the state order the model chose; B = [0, 1/M]; C = [1, 0].
  CHECK_THAT(lin.A.trace(), WithinRel(-kD / kM, 1e-8));
  CHECK_THAT(lin.A.determinant(), WithinRel(kC / kM, 1e-8));
}

TEST_CASE("a two-mass chain's eigenvalues are the analytic ones", "[linearize]") {
  Model model = LinkDiagramText(kChain);
  RunState state = model.NewRunState(0.0);
  LinearModel lin = Linearize(model, state, 0.0, InitialStateOf(model), {}, {});
  std::vector<Mode> modes = Modes(lin);
  REQUIRE(modes.size() == 2);
  const double low = std::sqrt(kChainK / kChainM * (3 - std::sqrt(5.0)) / 2);
  const double high = std::sqrt(kChainK / kChainM * (3 + std::sqrt(5.0)) / 2);
  CHECK_THAT(modes[0].eigenvalue.imag(), WithinRel(low, 1e-8));
  CHECK_THAT(modes[1].eigenvalue.imag(), WithinRel(high, 1e-8));
  CHECK_THAT(modes[0].eigenvalue.real(), WithinAbs(0.0, 1e-8 * high));
  // Both masses move in both modes; in the low mode the outer mass moves more
  // (mode shape X2/X1 = (1 + sqrt 5)/2 = 1.618), so its states take the larger share.
  double outer = 0, inner = 0;
  for (const Participation& p : modes[0].participation)
    (lin.states[static_cast<std::size_t>(p.state)].name[1] == '2' ? outer : inner) += p.factor;
  CHECK_THAT(outer + inner, WithinRel(1.0, 1e-12));
  CHECK(outer > inner);
}

TEST_CASE("the Bode magnitude and phase of F to X are those of 1/(C - M w^2 + j D w)", "[linearize]") {
  LinearModel lin = SpringMassDamper({"F"}, {"X", "XDD"});
  for (double f : {1.0, 10.0, 50.0, 100.0, 150.0, 200.0, 209.4, 250.0, 500.0, 1000.0}) {
    INFO(f << " Hz");
    const double w = 2 * std::numbers::pi * f;
    const std::complex<double> expected = 1.0 / std::complex<double>(kC - kM * w * w, kD * w);
    const std::complex<double> g = FrequencyResponse(lin, 0, 0, f);
    CHECK_THAT(std::abs(g), WithinRel(std::abs(expected), 1e-7));
    CHECK_THAT(std::arg(g), WithinAbs(std::arg(expected), 1e-7));
    // The acceleration XDD = -w^2 X in the frequency domain: a direct feedthrough D = 1/M.
    CHECK_THAT(std::abs(FrequencyResponse(lin, 0, 1, f)), WithinRel(w * w * std::abs(expected), 1e-7));
  }
  CHECK_THAT(lin.D(1, 0), WithinRel(1 / kM, 1e-8));
  CHECK(lin.D(0, 0) == 0.0);
}

TEST_CASE("a frequency response is in the signals' declared units", "[linearize]") {
  // F in lbf to X in in: near zero frequency the static compliance 1/C in/lbf. Declared in
  // N and mm, the same compliance reads 25.4 mm/in / 4.4482216152605 N/lbf times as much.
  LinearModel lin = SpringMassDamper({"F"}, {"X"});
  CHECK_THAT(std::abs(FrequencyResponse(lin, 0, 0, 1e-6)), WithinRel(1 / kC, 1e-6));
  lin.inputs[0].unit = ParseUnit("N");
  lin.outputs[0].unit = ParseUnit("mm");
  // 1/C in/lbf = 25.4/(C * 4.4482216152605) mm/N.
  CHECK_THAT(std::abs(FrequencyResponse(lin, 0, 0, 1e-6)), WithinRel(25.4 / (kC * 4.4482216152605), 1e-6));
}

TEST_CASE("states nothing reads are left out of the modes", "[linearize]") {
  // The chain plus an energy-like integral of the outer mass's speed squared: an accumulator.
  std::string json = kChain;
  json.insert(json.rfind(']'), R"(, {"id": "e", "type": "integrator", "out": "E", "unit": "lbf*in", "in": "P", "initial": 0},
     {"id": "p", "type": "function", "out": "P", "unit": "lbf*in/s", "expr": "M*V2*V2*1[1/s]"})");
  Model model = LinkDiagramText(json);
  RunState state = model.NewRunState(0.0);
  LinearModel lin = Linearize(model, state, 0.0, InitialStateOf(model), {}, {});
  std::vector<int> accumulators = AccumulatorStates(lin);
  REQUIRE(accumulators.size() == 1);
  CHECK(lin.states[static_cast<std::size_t>(accumulators[0])].name == "E");
  CHECK(Modes(lin).size() == 2);
}

TEST_CASE("lightly damped modes of different modules close in frequency are flagged", "[linearize]") {
  auto mode = [](double hz, double zeta, const char* module) {
    Mode m;
    m.frequency_hz = hz;
    m.damping_ratio = zeta;
    m.oscillatory = true;
    m.module = module;
    return m;
  };
  std::vector<Mode> modes = {mode(100, 0.05, "line"), mode(140, 0.08, "brake"), mode(145, 0.05, "brake"),
                             mode(300, 0.02, "wheel"), mode(420, 0.3, "valve")};
  std::vector<std::pair<int, int>> close = CloseModes(modes);
  // 100/140 and 100/145 are within 1.5 and of different modules; 140/145 share a module;
  // 300/420 is within 1.5 but the valve's mode is well damped.
  REQUIRE(close.size() == 2);
  CHECK(close[0] == std::pair<int, int>{0, 1});
  CHECK(close[1] == std::pair<int, int>{0, 2});
}

TEST_CASE("an unknown input or output signal is refused by name", "[linearize][bad-input]") {
  Model model = LinkDiagramFile("diagrams/examples/spring_mass_damper.json");
  std::vector<double> x(static_cast<std::size_t>(model.num_states()), 0.0);
  RunState state = model.NewRunState(0.0);
  REQUIRE_THROWS_WITH(Linearize(model, state, 0.0, x, {"FF"}, {"Y"}),
                      Contains("--input FF: no signal 'FF' in the case") && Contains("--output Y: no signal 'Y' in the case"));
}

TEST_CASE("participation factors do not depend on the states' units", "[linearize]") {
  // Participation factors are invariant under a change of each state's scale (x -> S x,
  // A -> S A S^-1), which a model's mix of psi, in and rad/s amounts to. Two oscillators
  // coupled weakly, one of them expressed in units 1e8 times smaller.
  LinearModel lin;
  for (const char* name : {"a.X", "a.XD", "b.Y", "b.YD"}) {
    LinearSignal s;
    s.name = name;
    s.instance = std::string(name).substr(0, 1);
    lin.states.push_back(s);
  }
  lin.A.resize(4, 4);
  lin.A << 0, 1, 0, 0,  //
      -400, -2, 50, 0,  //
      0, 0, 0, 1,       //
      30, 0, -2500, -5;
  Eigen::Vector4d scale(1.0, 1.0, 1e8, 1e8);
  LinearModel scaled = lin;
  scaled.A = scale.asDiagonal() * lin.A * scale.cwiseInverse().asDiagonal();
  std::vector<Mode> plain = Modes(lin), rescaled = Modes(scaled);
  REQUIRE(plain.size() == 2);
  REQUIRE(rescaled.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK_THAT(rescaled[i].frequency_hz, WithinRel(plain[i].frequency_hz, 1e-9));
    CHECK(rescaled[i].module == plain[i].module);
    for (std::size_t k = 0; k < 4; ++k) {
      CHECK(rescaled[i].participation[k].state == plain[i].participation[k].state);
      CHECK_THAT(rescaled[i].participation[k].factor, WithinAbs(plain[i].participation[k].factor, 1e-6));
    }
  }
  // The low mode (about sqrt(400)/(2 pi) = 3.2 Hz) is oscillator a's, the high one b's.
  CHECK(plain[0].module == "a");
  CHECK(plain[1].module == "b");
}
