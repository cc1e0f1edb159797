// Reading the axes and values of lookup tables: {"unit": "in", "values": [...]}, converted
// to internal units, with every problem reported at its JSON pointer.
#pragma once

#include <string>
#include <vector>

#include "blocks/block_builder.h"

namespace skidflow {

struct TableAxis {
  Unit unit;
  std::vector<double> values;  // internal units
};

// The most breakpoints an axis may have (the repository's longest has 17).
inline constexpr std::size_t kMaxTablePoints = 100000;

// Reads the axis at `key`. With `increasing`, the values must rise strictly (breakpoints).
// `min_size` is the fewest values allowed.
bool ReadTableAxis(BlockBuilder& builder, const std::string& key, bool increasing,
                   std::size_t min_size, TableAxis* axis);

// How a table continues past its ends.
enum class TableEnds { kClamp, kExtrapolate };
bool ReadTableEnds(BlockBuilder& builder, TableEnds* ends);

}  // namespace skidflow
