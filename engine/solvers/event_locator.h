// Locating the switching functions' roots inside a step, for the explicit steppers (rk4,
// dopri5), as CVODE's root-finder does for cvode (OdeSystem::Roots, Block::Roots): in a step
// across which a function changes sign, the first instant one does is found by the Illinois
// variant of regula falsi on the step's cubic Hermite interpolant, to within 100 units of
// rounding of the time (CVODE's own root tolerance), just past the root (where the function
// has changed sign, as CVODE reports a root). The stepper then takes the step again, from
// its start to that instant, so that the state there is integrated, not interpolated: past
// the root the step followed the model across a kink or jump (a clamped output, a switched
// branch), which the interpolant does not resolve. That step ends on the crossing, or a
// rounding short of it, when the next step finds it at once; the simulation's mode update
// then switches at it.
//
// A function exactly zero at the step's start takes part once it is not (CVODE's rule too):
// a mode that has just switched at a root does not find it again.
#pragma once

#include <vector>

#include "engine/solvers/stepper.h"

namespace skidflow {

class EventLocator {
 public:
  explicit EventLocator(int size) : x_mid_(static_cast<std::size_t>(size)) {}
  // A step's last evaluation, at its end (t, x): f there, and the switching functions with it
  // (one model evaluation serves both).
  void EvaluateEnd(OdeSystem& system, double t, const double* x, double* f);
  // Before a step from (t, x): the functions there, kept from the last step's end unless the
  // point has moved or Forget came between.
  void Start(OdeSystem& system, double t, const std::vector<double>& x, StepperStats& stats);
  // After a step from (t0, x0, f0) to (t1, x1, f1), the last evaluation EvaluateEnd's: whether
  // a function changed sign inside it, before t1, and the first root, t_root. If not, the
  // model's values are left those of the end (evaluated again, and f1, if roots were sought).
  bool Locate(OdeSystem& system, double t0, const std::vector<double>& x0, const std::vector<double>& f0,
              double t1, const std::vector<double>& x1, std::vector<double>& f1, StepperStats& stats,
              double& t_root);
  // How many times a step is taken again to end on a root before it is kept as it is.
  static constexpr int kPasses = 3;
  // One step of an explicit stepper with its roots located: `advance(t, x, f, t_end)` steps
  // from (t, x, f) toward t_end; a step across a root is taken again from its start to the
  // root (up to kPasses times), and `retaken()` runs after each such step.
  template <class Advance, class Retaken>
  void Step(OdeSystem& system, double& t, std::vector<double>& x, std::vector<double>& f, double t_limit,
            StepperStats& stats, Advance advance, Retaken retaken) {
    Start(system, t, x, stats);
    const double t0 = t;
    x0_ = x;
    f0_ = f;
    advance(t, x, f, t_limit);
    double t_root = t;
    for (int pass = 0; pass < kPasses && Locate(system, t0, x0_, f0_, t, x, f, stats, t_root); ++pass) {
      t = t0;
      x = x0_;
      f = f0_;
      advance(t, x, f, t_root);
      retaken();
      if (pass == 0) ++stats.root_returns;
    }
  }
  // After a mode change (the functions are others) or a moved state.
  void Forget() { end_valid_ = false; }

 private:
  void Interpolate(double t, double t0, double t1, const std::vector<double>& x0, const std::vector<double>& f0,
                   const std::vector<double>& x1, const std::vector<double>& f1, std::vector<double>& out) const;
  std::vector<double> g_start_, g_end_, g_mid_, g_root_;
  std::vector<double> x_mid_;
  std::vector<double> x0_, f0_;  // the step's start, to take it again from
  double t_end_ = 0.0;
  std::vector<double> x_end_;
  bool end_valid_ = false;  // g_end_ holds the functions at (t_end_, x_end_)
};

}  // namespace skidflow
