// The global signals of a case while it is being linked: one slot per name, with the unit and
// the declaration of its one producer.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "engine/core/error.h"
#include "engine/model/model.h"

namespace skidflow {

class SignalTable {
 public:
  // -1 if unknown.
  int Find(const std::string& name) const;
  // Adds a signal produced by the declaration at `where`. If the name has a producer already,
  // reports both producers and returns the existing slot.
  int AddProduced(SignalInfo info, const Location& where, Diagnostics& diagnostics);
  // Adds an input that nothing produces (open inputs), or returns its slot if present.
  int AddExternal(SignalInfo info);
  const SignalInfo& at(int slot) const { return signals_.at(static_cast<std::size_t>(slot)); }
  std::size_t size() const { return signals_.size(); }
  std::vector<SignalInfo> Release() { return std::move(signals_); }

 private:
  std::vector<SignalInfo> signals_;
  std::vector<Location> producer_where_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace skidflow
