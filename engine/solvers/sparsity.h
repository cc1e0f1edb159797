// The structure of an ODE system's Jacobian, as an implicit solver uses it: which
// derivatives each state can move, and a grouping of the states whose columns can be
// differenced together. The model fills it from its diagrams (engine/model/jacobian_pattern.h);
// the solvers only read it.
#pragma once

#include <vector>

namespace skidflow {

struct JacobianPattern {
  int size = 0;
  // For each column j (a state), the rows i (derivatives) with d xdot_i / d x_j possibly
  // nonzero, ascending; the diagonal is always included (the Newton matrix I - gamma*J has it).
  std::vector<std::vector<int>> rows_of_column;
  // Groups of columns whose row sets are disjoint; every column in exactly one group.
  std::vector<std::vector<int>> groups;
  long nonzeros() const {
    long n = 0;
    for (const auto& rows : rows_of_column) n += static_cast<long>(rows.size());
    return n;
  }
  // The integers the pattern holds (its row lists and groups, as allocated), and those its
  // construction held at its largest, pattern included: both proportional to the nonzeros.
  long stored_entries() const {
    long n = 0;
    for (const auto& rows : rows_of_column) n += static_cast<long>(rows.capacity());
    for (const auto& group : groups) n += static_cast<long>(group.capacity());
    return n;
  }
  long construction_entries = 0;
};

}  // namespace skidflow
