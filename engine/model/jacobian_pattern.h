// Which states each state derivative depends on, read off the linked diagrams: a block's
// output depends on its own states and on what its feedthrough inputs depend on; a
// derivative, on its block's states and on everything its inputs depend on. Modes count as
// constants (they change only between steps). From the pattern, a grouping of the columns
// (states) such that no two in one group touch the same derivative, so that one perturbed
// evaluation per group gives all their Jacobian columns (Curtis, Powell and Reid 1974).
#pragma once

#include "engine/solvers/sparsity.h"

namespace skidflow {

class Model;

JacobianPattern FindJacobianPattern(const Model& model);

}  // namespace skidflow
