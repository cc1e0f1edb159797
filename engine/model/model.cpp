#include "engine/model/model.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace skidflow {

int Model::FindSignal(const std::string& name) const {
  for (std::size_t i = 0; i < signals_.size(); ++i)
    if (signals_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::optional<Expression::Binding> Model::BindSignal(const std::string& name) const {
  int slot = FindSignal(name);
  if (slot < 0) return std::nullopt;
  return Expression::Binding{true, 0.0, slot, signals_[static_cast<std::size_t>(slot)].unit.dimension};
}

const Block* Model::FindBlock(const std::string& instance, const std::string& id) const {
  for (const auto& b : blocks_)
    if (b->info().instance == instance && b->info().id == id) return b.get();
  return nullptr;
}

void Model::InitialState(double* x) const {
  for (const Block* b : stateful_) b->InitialState(x + b->state_index());
}

void Model::ResetModes(double t) {
  for (Block* b : moded_) b->ResetMode(t);
}

void Model::Evaluate(double t, const double* x, double* xdot) {
  ++evaluations_;
  if (evaluator_) {
    evaluator_->Evaluate(t, x, xdot, y_.data());
    return;
  }
  EvalContext c{t, x, xdot, y_.data()};
  for (const auto& b : blocks_) b->CalcOutput(c);
  for (const Block* b : stateful_) b->CalcDerivative(c);
}

bool Model::UpdateModes(double t, double* x) {
  bool changed = false;
  for (Block* b : moded_) changed = b->UpdateMode(t, x, y_.data()) || changed;
  return changed;
}

void Model::Roots(double t, const double* x, double* g) {
  EvalContext c{t, x, nullptr, y_.data()};
  for (const Block* b : rooted_) {
    b->Roots(c, g);
    g += b->num_roots();
  }
}

double Model::NextBreakpoint(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const Block* b : timed_) next = std::min(next, b->NextBreakpoint(t));
  return next;
}

std::string Model::Describe(const Block& block) {
  const BlockInfo& i = block.info();
  std::string out = "block " + i.id;
  if (!i.eq.empty() && i.eq != i.id) out += " (eq " + i.eq + ")";
  if (!i.instance.empty()) out += " of " + i.instance;
  out += " [" + i.type + " -> " + i.output + "]";
  return out;
}

std::string Model::DiagnoseNonFinite(double t, const double* x) {
  for (int i = 0; i < num_states_; ++i) {
    if (std::isfinite(x[i])) continue;
    for (const Block* b : stateful_)
      if (i >= b->state_index() && i < b->state_index() + b->num_states())
        return "the state of " + Describe(*b) + " is " + FormatNumber(x[i]) +
               " (the step before produced it; a tighter tolerance or smaller step may help)";
  }
  std::vector<double> xdot(static_cast<std::size_t>(num_states_) + 1, 0.0);
  EvalContext c{t, x, xdot.data(), y_.data()};
  for (const auto& b : blocks_) {
    b->CalcOutput(c);
    double v = y_[b->output_slot()];
    if (!std::isfinite(v))
      return Describe(*b) + " (" + b->info().where.Describe() + ") gives " + b->info().output +
             " = " + FormatNumber(v) + ": " + b->ExplainNonFinite(c);
  }
  for (const Block* b : stateful_) {
    b->CalcDerivative(c);
    for (int k = 0; k < b->num_states(); ++k) {
      double v = xdot[b->state_index() + k];
      if (!std::isfinite(v))
        return "the derivative of " + Describe(*b) + " is " + FormatNumber(v) + ": " +
               b->ExplainNonFinite(c);
    }
  }
  return "";
}

double Model::EvaluateBlock(const Block& block,
                            const std::vector<std::pair<std::string, double>>& inputs, double t,
                            const std::vector<double>& x) {
  for (const auto& [name, value] : inputs) {
    int slot = FindSignal(name);
    if (slot < 0) throw std::invalid_argument("no signal named '" + name + "'");
    y_[slot] = value;
  }
  std::vector<double> states = x;
  states.resize(static_cast<std::size_t>(num_states_) + 1, 0.0);
  std::vector<double> xdot(states.size(), 0.0);
  EvalContext c{t, states.data(), xdot.data(), y_.data()};
  block.CalcOutput(c);
  return y_[block.output_slot()];
}

double Model::EvaluateBlockDerivative(const Block& block,
                                      const std::vector<std::pair<std::string, double>>& inputs,
                                      const std::vector<double>& x) {
  EvaluateBlock(block, inputs, 0.0, x);
  std::vector<double> states = x;
  states.resize(static_cast<std::size_t>(num_states_) + 1, 0.0);
  std::vector<double> xdot(states.size(), 0.0);
  EvalContext c{0.0, states.data(), xdot.data(), y_.data()};
  block.CalcDerivative(c);
  return xdot[block.state_index()];
}

}  // namespace skidflow
