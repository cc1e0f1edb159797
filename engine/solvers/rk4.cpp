#include "engine/solvers/rk4.h"

#include <algorithm>

namespace skidflow {

Rk4Stepper::Rk4Stepper(double dt, int size)
    : dt_(dt), k2_(size), k3_(size), k4_(size), stage_(size), events_(size) {}

void Rk4Stepper::Advance(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
                         double t_limit) {
  const double t_next = t_base_ + static_cast<double>(k_ + 1) * dt_;
  // Within a millionth of a step of the limit, go to it: no sliver steps.
  const bool to_limit = t_next + 1e-6 * dt_ >= t_limit;
  const double h = to_limit ? t_limit - t : t_next - t;
  const std::size_t n = x.size();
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
  if (to_limit) rebase_ = true;
  else ++k_;
  // The next step's first stage, and the system's values at the new point.
  events_.EvaluateEnd(system, t, x.data(), f.data());
  stats_.steps += 1;
  stats_.evaluations += 4;
}

void Rk4Stepper::Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f,
                      double t_limit) {
  if (t != t_last_ || rebase_) {
    t_base_ = t;
    k_ = 0;
    rebase_ = false;
  }
  if (system.num_roots() == 0) {
    Advance(system, t, x, f, t_limit);
    return;
  }
  const long k0 = k_;
  events_.Step(system, t, x, f, t_limit, stats_,
               [&](double& t1, std::vector<double>& x1, std::vector<double>& f1, double t_end) {
                 Advance(system, t1, x1, f1, t_end);
               },
               [&] {
                 // The grid stays: the next step goes on to the grid point this one was bound for.
                 k_ = k0;
                 rebase_ = false;
               });
}

}  // namespace skidflow
