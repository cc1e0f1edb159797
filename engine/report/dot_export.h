// Graphviz export in the report's flow-diagram style: a numbered rectangle per equation, a
// triangle per integrator, each module instance inside a dashed boundary with its interface
// inputs and outputs drawn outside it.
#pragma once

#include <string>

#include "engine/model/model.h"

namespace skidflow {

std::string ModelToDot(const Model& model, const std::string& title);

}  // namespace skidflow
