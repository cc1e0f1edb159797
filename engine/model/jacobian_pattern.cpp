#include "engine/model/jacobian_pattern.h"

#include <boost/dynamic_bitset.hpp>

#include "engine/model/model.h"

namespace skidflow {

JacobianPattern FindJacobianPattern(const Model& model) {
  using Bits = boost::dynamic_bitset<>;
  const auto n = static_cast<std::size_t>(model.num_states());
  std::vector<Bits> depends(static_cast<std::size_t>(model.num_signals()), Bits(n));
  auto own_states = [n](const Block& b) {
    Bits own(n);
    for (int k = 0; k < b.num_states(); ++k) own.set(static_cast<std::size_t>(b.state_index() + k));
    return own;
  };
  // Outputs in evaluation order: a feedthrough input's producer comes first.
  for (const auto& b : model.blocks()) {
    Bits d = own_states(*b);
    for (const Block::Input& in : b->inputs())
      if (in.feedthrough) d |= depends[static_cast<std::size_t>(in.slot)];
    depends[static_cast<std::size_t>(b->output_slot())] = d;
  }
  std::vector<Bits> row(n, Bits(n));
  for (const auto& b : model.blocks()) {
    if (b->num_states() == 0) continue;
    Bits d = own_states(*b);
    for (const Block::Input& in : b->inputs()) d |= depends[static_cast<std::size_t>(in.slot)];
    for (int k = 0; k < b->num_states(); ++k) row[static_cast<std::size_t>(b->state_index() + k)] = d;
  }
  JacobianPattern p;
  p.size = static_cast<int>(n);
  p.rows_of_column.resize(n);
  std::vector<Bits> column(n, Bits(n));
  for (std::size_t i = 0; i < n; ++i) {
    row[i].set(i);
    for (std::size_t j = row[i].find_first(); j != Bits::npos; j = row[i].find_next(j)) column[j].set(i);
  }
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = column[j].find_first(); i != Bits::npos; i = column[j].find_next(i))
      p.rows_of_column[j].push_back(static_cast<int>(i));
  // Greedy grouping, columns in order: each joins the first group it shares no row with.
  std::vector<Bits> group_rows;
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t g = 0;
    while (g < group_rows.size() && group_rows[g].intersects(column[j])) ++g;
    if (g == group_rows.size()) {
      group_rows.emplace_back(n);
      p.groups.emplace_back();
    }
    group_rows[g] |= column[j];
    p.groups[g].push_back(static_cast<int>(j));
  }
  return p;
}

}  // namespace skidflow
