#include "engine/run/recorded_units.h"

#include <stdexcept>

namespace skidflow {

namespace {

std::string Trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

std::string UnitName(const Unit& u) { return u.text.empty() ? "1" : u.text; }

}  // namespace

RecordedSignalText SplitRecordedSignal(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return {Trimmed(text), ""};
  return {Trimmed(text.substr(0, colon)), Trimmed(text.substr(colon + 1))};
}

Unit RecordingUnit(const std::string& name, const Unit& declared, const std::string& unit_text) {
  if (unit_text.empty()) return declared;
  Unit unit;
  try {
    unit = ParseUnit(unit_text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the unit for " + name + ": " + e.what());
  }
  if (unit.dimension != declared.dimension)
    throw std::invalid_argument("'" + name + "' is in " + UnitName(declared) + " (" + declared.dimension.ToString() +
                                "), '" + unit_text + "' is " + unit.dimension.ToString() +
                                ": give a unit of the signal's dimension");
  return unit;
}

std::vector<int> DefaultRecordedSlots(const Model& model) {
  std::vector<int> slots;
  for (int i = 0; i < model.num_signals(); ++i)
    if (model.signals()[i].interface) slots.push_back(i);
  if (slots.empty())  // a diagram without an interface: everything
    for (int i = 0; i < model.num_signals(); ++i) slots.push_back(i);
  return slots;
}

void AddRecordArguments(const Model& model, RecordSettings& record, const std::vector<std::string>& texts,
                        const std::string& option, bool keep_default) {
  if (texts.empty()) return;
  if (record.signals.empty() && keep_default)
    for (int slot : DefaultRecordedSlots(model)) record.signals.push_back(model.signals()[slot].name);
  record.signal_where.resize(record.signals.size());
  for (const std::string& text : texts) {
    const RecordedSignalText asked = SplitRecordedSignal(text);
    const Location at{option + " " + text, "", "", ""};
    bool found = false;
    for (std::size_t i = 0; i < record.signals.size(); ++i)
      if (SplitRecordedSignal(record.signals[i]).name == asked.name) {
        record.signals[i] = text;
        record.signal_where[i] = at;
        found = true;
      }
    if (!found) {
      record.signals.push_back(text);
      record.signal_where.push_back(at);
    }
  }
}

}  // namespace skidflow
