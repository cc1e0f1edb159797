#include "engine/run/mode_settling.h"

namespace skidflow {

ModeSettler::ModeSettler(const Model& model) : model_(model) {
  for (const auto& b : model.blocks())
    if (b->num_modes() > 0) moded_.push_back(b.get());
  switched_.resize(moded_.size());
}

bool ModeSettler::Settle(RunState& state, double t, double* x, double* f) {
  before_.assign(state.modes.begin(), state.modes.end());
  if (!model_.UpdateModes(state, t, x)) return false;  // the common case: nothing switched
  model_.Evaluate(state, t, x, f);
  for (std::size_t k = 0; k < moded_.size(); ++k) {
    const int first = moded_[k]->mode_index();
    switched_[k] = 0;
    for (int i = first; i < first + moded_[k]->num_modes(); ++i)
      if (!(before_[static_cast<std::size_t>(i)] == state.modes[static_cast<std::size_t>(i)])) switched_[k] = 1;
  }
  for (;;) {
    bool more = false;
    for (std::size_t k = 0; k < moded_.size(); ++k)
      if (!switched_[k] && moded_[k]->UpdateMode(t, x, state.y.data(), state.modes.data())) switched_[k] = 1, more = true;
    if (!more) return true;
    model_.Evaluate(state, t, x, f);
  }
}

}  // namespace skidflow
