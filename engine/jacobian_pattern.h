// Which states each state derivative depends on, read off the linked diagrams: a block's
// output depends on its own states and on what its feedthrough inputs depend on; a
// derivative, on its block's states and on everything its inputs depend on. Modes count as
// constants (they change only between steps). From the pattern, a grouping of the columns
// (states) such that no two in one group touch the same derivative, so that one perturbed
// evaluation per group gives all their Jacobian columns (Curtis, Powell and Reid 1974).
#pragma once

#include <vector>

namespace skidflow {

class Model;

struct JacobianPattern {
  int size = 0;
  // For each column j (a state), the rows i (derivatives) with d xdot_i / d x_j possibly
  // nonzero, ascending; the diagonal is always included (the Newton matrix I - gamma*J has it).
  std::vector<std::vector<int>> rows_of_column;
  // Groups of columns whose row sets are disjoint; every column in exactly one group.
  std::vector<std::vector<int>> groups;
  long nonzeros() const;
};

JacobianPattern FindJacobianPattern(const Model& model);

}  // namespace skidflow
