// Graphviz export in the report's flow-diagram style: a numbered rectangle per equation, a
// triangle per integrator, each module instance inside a dashed boundary with its interface
// inputs and outputs drawn outside it.
#pragma once

#include <string>

#include "engine/model/model.h"

namespace skidflow {

// The equation-level view: every block of every instance.
std::string ModelToDot(const Model& model, const std::string& title);

// The module-level view of the report's Figures 64-66: one box per module instance, and one
// edge per interface signal from the instance that produces it to each that reads it,
// labelled with the signal's name and unit. Inputs nothing produces enter from the left.
std::string ModulesToDot(const Model& model, const std::string& title);

}  // namespace skidflow
