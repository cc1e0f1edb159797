#include "engine/run/mode_settling.h"

namespace skidflow {

bool ModesDiffer(const Block& b, const std::vector<double>& before, const std::vector<double>& after) {
  for (int i = b.mode_index(); i < b.mode_index() + b.num_modes(); ++i)
    if (!(before[static_cast<std::size_t>(i)] == after[static_cast<std::size_t>(i)])) return true;
  return false;
}

ModeSettler::ModeSettler(const Model& model) : model_(model) {
  for (const auto& b : model.blocks())
    if (b->num_modes() > 0) moded_.push_back(b.get());
  switched_.resize(moded_.size());
}

bool ModeSettler::Settle(RunState& state, double t, double* x, double* f) {
  before_.assign(state.modes.begin(), state.modes.end());
  if (!model_.UpdateModes(state, t, x)) return false;  // the common case: nothing switched
  model_.Evaluate(state, t, x, f);
  for (std::size_t k = 0; k < moded_.size(); ++k) switched_[k] = ModesDiffer(*moded_[k], before_, state.modes);
  for (;;) {
    bool more = false;
    for (std::size_t k = 0; k < moded_.size(); ++k)
      if (!switched_[k] && moded_[k]->UpdateMode(t, x, state.y.data(), state.modes.data())) switched_[k] = 1, more = true;
    if (!more) return true;
    model_.Evaluate(state, t, x, f);
  }
}

}  // namespace skidflow
