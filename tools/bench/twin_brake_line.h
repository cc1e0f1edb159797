// A hand-written C++ twin of the brake (diagrams/brake.json) on control line option c
// (diagrams/hydraulics/line_option_c.json), fed by a constant supply through a fully open
// control valve, the wheel spinning at a constant speed: the same equations and parameter
// values as the diagrams, written out by hand, so that the engine's overhead is a ratio
// measured on the same work (tools/bench/engine_vs_twin_bench.cpp), and so that a test can
// show the two compute the same thing (tests/tools/twin_test.cpp).
#pragma once

#include "engine/solvers/stepper.h"

namespace skidflow::bench {

class BrakeLineTwin : public OdeSystem {
 public:
  // States: XPD, XP, QBL, PCV, PBL, PB, VIN.
  static constexpr int kStates = 7;
  BrakeLineTwin(double supply_psi, double port_area_in2, double wheel_rad_s);
  int size() const override { return kStates; }
  void Derivative(double t, const double* x, double* xdot) override;
  // The diagrams' initial values: bottomed piston at PB = 0 (XP = -FBR0/CBB), the line at
  // return pressure, nothing flowing.
  void InitialState(double* x) const;

 private:
  double pmv_, acv1_, wb_;
};

}  // namespace skidflow::bench
