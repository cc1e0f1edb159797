#include "blocks/table_data.h"

#include <cmath>

namespace skidflow {

bool ReadTableAxis(BlockBuilder& builder, const std::string& key, bool increasing,
                   std::size_t min_size, TableAxis* axis) {
  const Json* node = builder.reader().Require(key);
  if (node == nullptr) return false;
  Diagnostics local;
  ObjectReader reader(*node, builder.reader().At(key), local);
  reader.AllowOnly({"unit", "values"});
  const Json* unit = reader.Require("unit");
  const Json* values = reader.Require("values");
  for (const Problem& p : local.problems()) builder.Problem(key, p.message + " (at " + p.where.pointer + ")");
  if (unit == nullptr || values == nullptr) return false;
  axis->unit = builder.UnitAt(key + "/unit", *unit);
  if (!values->is_array() || values->size() < min_size) {
    builder.Problem(key + "/values", "expected an array of at least " + std::to_string(min_size) +
                                         " numbers");
    return false;
  }
  if (values->size() > kMaxTablePoints) {
    builder.Problem(key + "/values", "the axis has " + std::to_string(values->size()) +
                                         " values; at most " + std::to_string(kMaxTablePoints) + " are allowed");
    return false;
  }
  axis->values.clear();
  for (std::size_t i = 0; i < values->size(); ++i) {
    const Json& v = (*values)[i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      builder.Problem(key + "/values/" + std::to_string(i), "expected a finite number");
      return false;
    }
    axis->values.push_back(axis->unit.ToInternal(v.get<double>()));
    if (increasing && i > 0 && !(axis->values[i] > axis->values[i - 1])) {
      builder.Problem(key + "/values/" + std::to_string(i),
                      "breakpoints must increase strictly");
      return false;
    }
  }
  return true;
}

bool ReadTableEnds(BlockBuilder& builder, TableEnds* ends) {
  const Json* value = builder.reader().Get("ends");
  std::string text = builder.reader().RequireString("ends");
  if (text == "clamp") *ends = TableEnds::kClamp;
  else if (text == "extrapolate") *ends = TableEnds::kExtrapolate;
  else {
    if (value != nullptr && value->is_string())  // else RequireString has said what is wrong
      builder.Problem("ends", "expected \"clamp\" or \"extrapolate\", got \"" + text + "\"");
    return false;
  }
  return true;
}

}  // namespace skidflow
