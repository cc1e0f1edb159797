#include "engine/model/jacobian_pattern.h"

#include <algorithm>

#include "engine/model/model.h"

namespace skidflow {

namespace {

// Every state one block's derivatives depend on: its own states, and those reached from its
// inputs back through feedthrough inputs (a block's output depends on its own states and on
// what its feedthrough inputs depend on). Walked with an explicit stack, so a chain of any
// length is no recursion; `stamp` marks the signals visited for this block.
std::vector<int> StatesReached(const Model& model, const Block& block, int mark, std::vector<int>& stamp,
                               std::vector<int>& stack) {
  std::vector<int> states;
  auto add_own = [&states](const Block& b) {
    for (int k = 0; k < b.num_states(); ++k) states.push_back(b.state_index() + k);
  };
  add_own(block);
  for (const Block::Input& in : block.inputs()) stack.push_back(in.slot);
  while (!stack.empty()) {
    const int slot = stack.back();
    stack.pop_back();
    if (stamp[static_cast<std::size_t>(slot)] == mark) continue;
    stamp[static_cast<std::size_t>(slot)] = mark;
    const int producer = model.signals()[static_cast<std::size_t>(slot)].producer;
    if (producer < 0) continue;  // an open input: a constant here
    const Block& p = *model.blocks()[static_cast<std::size_t>(producer)];
    add_own(p);
    for (const Block::Input& in : p.inputs())
      if (in.feedthrough) stack.push_back(in.slot);
  }
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  return states;
}

}  // namespace

// Sparse throughout: rows and columns are lists of indices, so the storage is proportional
// to the nonzeros, never states x states or signals x states (issue 23: dense bitsets took
// 1.4 GB for 50,000 states and 50,000 functions).
JacobianPattern FindJacobianPattern(const Model& model) {
  const auto n = static_cast<std::size_t>(model.num_states());
  std::vector<int> stamp(static_cast<std::size_t>(model.num_signals()), -1), stack;
  std::vector<std::vector<int>> row(n);  // row i: the states derivative i depends on, ascending
  int mark = 0;
  for (const auto& b : model.blocks()) {
    if (b->num_states() == 0) continue;
    std::vector<int> reached = StatesReached(model, *b, mark++, stamp, stack);
    for (int k = 0; k < b->num_states(); ++k) row[static_cast<std::size_t>(b->state_index() + k)] = reached;
  }
  JacobianPattern p;
  p.size = static_cast<int>(n);
  p.rows_of_column.resize(n);
  for (std::size_t i = 0; i < n; ++i)  // rows in order, so each column's rows come ascending
    for (int j : row[i]) p.rows_of_column[static_cast<std::size_t>(j)].push_back(static_cast<int>(i));
  // Greedy grouping, columns in order: each joins the first group it shares no row with. A
  // group shares a row with column j if a column already in it has a row of column j;
  // `forbidden[g] == j` marks those groups.
  std::vector<int> group_of(n, -1), forbidden;
  for (std::size_t j = 0; j < n; ++j) {
    for (int i : p.rows_of_column[j])
      for (int k : row[static_cast<std::size_t>(i)])
        if (const int g = group_of[static_cast<std::size_t>(k)]; g >= 0) forbidden[static_cast<std::size_t>(g)] = static_cast<int>(j);
    std::size_t g = 0;
    while (g < p.groups.size() && forbidden[g] == static_cast<int>(j)) ++g;
    if (g == p.groups.size()) {
      p.groups.emplace_back();
      forbidden.push_back(-1);
    }
    p.groups[g].push_back(static_cast<int>(j));
    group_of[j] = static_cast<int>(g);
  }
  // What the construction held at its largest (nothing was freed before this point).
  std::size_t held = stamp.capacity() + stack.capacity() + group_of.capacity() + forbidden.capacity();
  for (const auto& r : row) held += r.capacity();
  p.construction_entries = static_cast<long>(held) + p.stored_entries();
  return p;
}

}  // namespace skidflow
