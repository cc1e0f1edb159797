#include "engine/trim.h"

#include <Eigen/Dense>
#include <cmath>

#include "engine/error.h"

namespace skidflow {

namespace {
int StateOf(const Model& model, const std::string& name) {
  int slot = model.FindSignal(name);
  if (slot < 0) return -1;
  int producer = model.signals()[slot].producer;
  if (producer < 0) return -1;
  const Block& b = *model.blocks()[producer];
  return b.num_states() == 1 ? b.state_index() : -1;
}
}  // namespace

TrimProblem ResolveTrim(const Model& model, const std::vector<std::string>& vary,
                        const std::vector<std::string>& zero, const Location& where) {
  Diagnostics d;
  TrimProblem p;
  auto resolve = [&](const std::vector<std::string>& names, const std::string& key, std::vector<int>& out) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      int state = StateOf(model, names[i]);
      Location at = where;
      at.pointer += "/" + key + "/" + std::to_string(i);
      if (state < 0) d.Add(at, "'" + names[i] + "' is not the output of an integrator or lag, so it is no state to trim");
      else out.push_back(state);
    }
  };
  resolve(vary, "vary", p.vary);
  resolve(zero, "zero", p.zero);
  d.ThrowIfAny();
  return p;
}

int Trim(Model& model, const TrimProblem& problem, double t, std::vector<double>& x) {
  const int n = static_cast<int>(problem.vary.size());
  const int size = model.num_states();
  std::vector<double> xdot(static_cast<std::size_t>(size));
  auto residual = [&](const std::vector<double>& state, Eigen::VectorXd& r) {
    model.Evaluate(t, state.data(), xdot.data());
    for (int i = 0; i < n; ++i) r(i) = xdot[static_cast<std::size_t>(problem.zero[i])];
  };
  Eigen::VectorXd r(n), r2(n);
  Eigen::MatrixXd jacobian(n, n);
  residual(x, r);
  for (int iteration = 1; iteration <= 50; ++iteration) {
    // Forward differences, a relative step on each varied state.
    for (int j = 0; j < n; ++j) {
      std::vector<double> probe = x;
      double& u = probe[static_cast<std::size_t>(problem.vary[j])];
      double h = 1e-7 * std::max(1.0, std::abs(u));
      u += h;
      residual(probe, r2);
      jacobian.col(j) = (r2 - r) / h;
    }
    Eigen::VectorXd step = jacobian.colPivHouseholderQr().solve(-r);
    if (!step.allFinite())
      throw SimulationError(t, "trim: the equilibrium equations are singular at the starting point");
    // Damped Newton: halve the step until the residual falls (lookup tables have kinks).
    double norm = r.norm();
    double scale = 1.0;
    std::vector<double> trial = x;
    for (int k = 0; k < 30; ++k, scale *= 0.5) {
      trial = x;
      for (int j = 0; j < n; ++j) trial[static_cast<std::size_t>(problem.vary[j])] += scale * step(j);
      residual(trial, r2);
      if (r2.allFinite() && r2.norm() < norm) break;
    }
    bool small_step = true;
    for (int j = 0; j < n; ++j) {
      double u = trial[static_cast<std::size_t>(problem.vary[j])];
      small_step = small_step && std::abs(scale * step(j)) <= 1e-12 * std::max(1.0, std::abs(u));
    }
    x = trial;
    r = r2;
    if (small_step || r.norm() == 0.0) return iteration;
  }
  std::string values;
  for (int i = 0; i < n; ++i) values += (i ? ", " : "") + FormatNumber(r(i));
  throw SimulationError(t, "trim: no equilibrium found in 50 Newton iterations; residual derivatives " + values);
}

}  // namespace skidflow
