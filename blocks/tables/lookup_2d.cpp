// Block type "lookup_2d". Bilinear interpolation in a table of two variables, with an explicit end behaviour.

#include "blocks/block_types.h"

#include "engine/core/kernels.h"
#include "engine/expr/code_writer.h"

#include "blocks/table_data.h"

namespace skidflow {

namespace {
class Lookup2dBlock : public Block {
 public:
  Lookup2dBlock(std::vector<double> x, std::vector<double> y, std::vector<double> z, TableEnds ends)
      : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), ends_(ends) {}

  void CalcOutput(const EvalContext& c) const override {
    c.y[output_slot_] = kernels::Lookup2(x_.data(), static_cast<int>(x_.size()), y_.data(),
                                         static_cast<int>(y_.size()), z_.data(),
                                         ends_ == TableEnds::kClamp, c.y[inputs_[0].slot],
                                         c.y[inputs_[1].slot]);
  }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = kernels::Lookup2(" + w.Array(x_) + ", " +
                std::to_string(x_.size()) + ", " + w.Array(y_) + ", " + std::to_string(y_.size()) +
                ", " + w.Array(z_) + ", " + (ends_ == TableEnds::kClamp ? "true" : "false") + ", " +
                w.Y(inputs_[0].slot) + ", " + w.Y(inputs_[1].slot) + ");");
  }

 private:
  std::vector<double> x_, y_, z_;  // z_ row-major: z_[i * y.size() + j] at (x[i], y[j])
  TableEnds ends_;
};

// Reads "z": {"unit": ..., "values": [[row for x[0]], [row for x[1]], ...]}.
bool ReadGrid(BlockBuilder& builder, std::size_t rows, std::size_t columns, Unit* unit,
              std::vector<double>* z) {
  const Json* node = builder.reader().Require("z");
  if (node == nullptr) return false;
  if (!node->is_object() || !node->contains("unit") || !node->contains("values")) {
    builder.Problem("z", "expected {\"unit\": ..., \"values\": [[...], ...]}");
    return false;
  }
  for (auto it = node->begin(); it != node->end(); ++it)
    if (it.key() != "unit" && it.key() != "values")
      builder.Problem("z/" + it.key(), "unknown key '" + it.key() + "' (allowed here: unit, values)");
  *unit = builder.UnitAt("z/unit", node->at("unit"));
  const Json& values = node->at("values");
  if (!values.is_array() || values.size() != rows) {
    builder.Problem("z/values", "expected " + std::to_string(rows) + " rows, one per x breakpoint");
    return false;
  }
  for (std::size_t i = 0; i < rows; ++i) {
    const Json& row = values[i];
    if (!row.is_array() || row.size() != columns) {
      builder.Problem("z/values/" + std::to_string(i),
                      "expected " + std::to_string(columns) + " numbers, one per y breakpoint");
      return false;
    }
    for (std::size_t j = 0; j < columns; ++j) {
      if (!row[j].is_number()) {
        builder.Problem("z/values/" + std::to_string(i) + "/" + std::to_string(j), "expected a number");
        return false;
      }
      z->push_back(unit->ToInternal(row[j].get<double>()));
    }
  }
  return true;
}
}  // namespace

std::unique_ptr<Block> MakeLookup2dBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "x", "y", "z", "ends"});
  TableAxis x, y;
  TableEnds ends = TableEnds::kClamp;
  Unit z_unit;
  std::vector<double> z;
  bool ok = ReadTableAxis(builder, "x", true, 2, &x);
  ok = ReadTableAxis(builder, "y", true, 2, &y) && ok;
  ok = ReadTableEnds(builder, &ends) && ok;
  ok = ok && ReadGrid(builder, x.values.size(), y.values.size(), &z_unit, &z);
  if (ok && z_unit.dimension != builder.output_unit().dimension)
    builder.Problem("z/unit", "the table's values are " + z_unit.dimension.ToString() +
                                  " but the output is " + builder.output_unit().dimension.ToString());
  auto block = std::make_unique<Lookup2dBlock>(x.values, y.values, z, ends);
  const Json* in = builder.reader().Require("in");
  if (in != nullptr && (!in->is_array() || in->size() != 2)) {
    builder.Problem("in", "expected two signal names: [x input, y input]");
  } else if (in != nullptr) {
    Unit u, v;
    bool have_u = builder.AddInputAt(*block, "in", 0, true, &u);
    bool have_v = builder.AddInputAt(*block, "in", 1, true, &v);
    if (ok && have_u && u.dimension != x.unit.dimension)
      builder.Problem("in/0", "the input is " + u.dimension.ToString() + " but the x breakpoints are " +
                                  x.unit.dimension.ToString());
    if (ok && have_v && v.dimension != y.unit.dimension)
      builder.Problem("in/1", "the input is " + v.dimension.ToString() + " but the y breakpoints are " +
                                  y.unit.dimension.ToString());
  }
  builder.Finish(*block);
  block->mutable_info().label =
      "table " + std::to_string(x.values.size()) + " x " + std::to_string(y.values.size());
  return block;
}

}  // namespace skidflow
