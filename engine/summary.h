// The short summary of a run: what the solver did and the final values of the recorded
// signals, as text for the terminal and as JSON for --summary.
#pragma once

#include <string>

#include "engine/case.h"
#include "engine/json_file.h"
#include "engine/model.h"
#include "engine/simulation.h"

namespace skidflow {

Json RunSummaryJson(const Model& model, const Case& the_case, const RunResult& result);
std::string RunSummaryText(const Json& summary);
// Blocks marked "unchecked", one line each with the reason; "" if none.
std::string UncheckedBlocksText(const Model& model);

}  // namespace skidflow
