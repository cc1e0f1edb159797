// Writing results: CSV of a recording, and any text file, each written whole or not at all
// (to a temporary file in the same folder, then renamed), so an error never leaves a
// half-written output behind.
#pragma once

#include <string>

#include "engine/run/simulation.h"

namespace skidflow {

// "t [s],VF [in/s],..." then one row per recorded instant, 10 significant digits.
std::string RecordingToCsv(const Recording& recording);

// Throws std::runtime_error naming the file if it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace skidflow
