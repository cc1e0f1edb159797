#include "engine/solvers/rk4.h"

#include <algorithm>

namespace skidflow {

Rk4Stepper::Rk4Stepper(double dt, int size)
    : dt_(dt), k2_(size), k3_(size), k4_(size), stage_(size), events_(size) {}

void Rk4Stepper::Step(OdeSystem& system, double& t, std::vector<double>& x,
                      std::vector<double>& f, double t_limit) {
  if (t != t_last_ || k_ == 0) {
    t_base_ = t;
    k_ = 0;
  }
  const double t_next = t_base_ + static_cast<double>(k_ + 1) * dt_;
  // Within a millionth of a step of the limit, go to it: no sliver steps.
  const bool to_limit = t_next + 1e-6 * dt_ >= t_limit;
  const double h = to_limit ? t_limit - t : t_next - t;
  const std::size_t n = x.size();
  const bool events = system.num_roots() > 0;
  const double t0 = t;
  if (events) {
    events_.Start(system, t, x, stats_);
    x0_ = x;
    f0_ = f;
  }
  const std::vector<double>& k1 = f;  // f is overwritten only at the step's end
  for (std::size_t i = 0; i < n; ++i) stage_[i] = x[i] + 0.5 * h * k1[i];
  system.Derivative(t + 0.5 * h, stage_.data(), k2_.data());
  for (std::size_t i = 0; i < n; ++i) stage_[i] = x[i] + 0.5 * h * k2_[i];
  system.Derivative(t + 0.5 * h, stage_.data(), k3_.data());
  for (std::size_t i = 0; i < n; ++i) stage_[i] = x[i] + h * k3_[i];
  system.Derivative(t + h, stage_.data(), k4_.data());
  for (std::size_t i = 0; i < n; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  t = to_limit ? t_limit : t_next;
  t_last_ = t;
  k_ = to_limit ? 0 : k_ + 1;
  // The next step's first stage, and the system's values at the new point.
  events_.EvaluateEnd(system, t, x.data(), f.data());
  if (events && events_.Locate(system, t0, x0_, f0_, t, x, f, stats_)) {
    t_last_ = t;
    k_ = 0;  // the next steps count from the root
  }
  stats_.steps += 1;
  stats_.evaluations += 4;
}

}  // namespace skidflow
