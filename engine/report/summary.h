// The short summary of a run: what the solver did and the final values of the recorded
// signals, as text for the terminal and as JSON for --summary.
#pragma once

#include <string>

#include "engine/spec/case.h"
#include "engine/core/json_file.h"
#include "engine/model/model.h"
#include "engine/run/simulation.h"

namespace skidflow {

Json RunSummaryJson(const Model& model, const Case& the_case, const RunResult& result);
std::string RunSummaryText(const Json& summary);
// What produced a run, for its summary's "inputs": the program version, the case file, the
// hash of each file read for it (Case::file_hashes: the case, the cases it extends, its
// metrics file, every diagram and composite), every --set as given, and the command line's options (flag -> value).
Json RunInputsJson(const Case& the_case, const std::string& case_path, const std::vector<std::string>& sets,
                   const Json& options);
// Blocks marked "unchecked", one line each with the reason; "" if none.
std::string UncheckedBlocksText(const Model& model);

}  // namespace skidflow
