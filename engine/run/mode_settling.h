// Switching at one instant: the modes after a step (or at the start) settle before the run
// goes on, so that a switch which carries a jump to another switching block's input switches
// that block at the same instant, not at the end of the next step.
#pragma once

#include <vector>

#include "engine/model/model.h"

namespace skidflow {

// Whether block `b`'s modes differ between the two mode arrays of a model.
bool ModesDiffer(const Block& b, const std::vector<double>& before, const std::vector<double>& after);

class ModeSettler {
 public:
  explicit ModeSettler(const Model& model);
  // With state.y and f evaluated at (t, x): lets every block with modes switch (the model's
  // UpdateModes), then, while a switch changed the signals, lets the blocks that have not yet
  // switched at t switch on the new ones; leaves state.y and f evaluated in the final modes.
  // Returns whether anything switched. One pass reads the signals of the modes before it: a
  // latch that sets a valve current pulls the solenoid in only on the second. Left to the
  // next step's end, the solenoid came a step length late, 1.6e-11 s or 2.4e-6 s as the step
  // fell (issue 18: the F-111's left and right solenoids, 5e-11 s apart at their latches, were
  // 2.4e-6 s apart at the valves). A block switches at most once at an instant: one that would
  // switch back (a comparator whose input sits on its threshold) does so at a later step, as
  // before, and the passes end, each switching at least one more block.
  bool Settle(RunState& state, double t, double* x, double* f);
  // The modes as the last Settle found them, before anything switched.
  const std::vector<double>& before() const { return before_; }

 private:
  const Model& model_;
  std::vector<const Block*> moded_;  // the blocks with modes, in the model's order
  std::vector<double> before_;
  std::vector<char> switched_;
};

}  // namespace skidflow
