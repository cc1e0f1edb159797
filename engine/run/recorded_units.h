// Units of recorded signals (issue 22): "VF:kt" in a case's "record": {"signals": [...]}, in
// diagram_run's --record and in the Python module's record=[...] records VF in knots; a
// signal without ":UNIT" is recorded in the unit its diagram declares.
#pragma once

#include <string>
#include <vector>

#include "engine/core/units.h"
#include "engine/model/model.h"
#include "engine/spec/case.h"

namespace skidflow {

struct RecordedSignalText {
  std::string name;  // "VF", "brake.XP"
  std::string unit;  // as written after the ':', "" for the declared unit
};

// "VF:kt" -> {"VF", "kt"}; "VF" -> {"VF", ""}; spaces around either part are dropped.
RecordedSignalText SplitRecordedSignal(const std::string& text);

// The unit `unit_text` for recording `name`, declared in `declared`; `declared` itself for "".
// Throws std::invalid_argument for a unit that does not parse (with the nearest names) or is
// of another dimension than the declared one (saying both).
Unit RecordingUnit(const std::string& name, const Unit& declared, const std::string& unit_text);

// The signals recorded when a case names none: its interface signals, or every signal of a
// diagram without an interface.
std::vector<int> DefaultRecordedSlots(const Model& model);

// Adds command-line --record arguments (`texts`, "NAME[:UNIT]") to `record`: a signal the case
// records already is recorded in the unit given (the last one given wins), any other is added
// after the case's; a case that names none records its default signals (DefaultRecordedSlots)
// and these, unless `keep_default` is false (then these alone: the Python module's record=).
// Each entry added carries its argument ("--record VF:kt") as its location; names and units
// are checked by the Simulation, with the other problems.
void AddRecordArguments(const Model& model, RecordSettings& record, const std::vector<std::string>& texts,
                        const std::string& option = "--record", bool keep_default = true);

}  // namespace skidflow
