#include "blocks/lookup_1d.h"

#include "blocks/table_data.h"

namespace skidflow {

namespace {
class Lookup1dBlock : public Block {
 public:
  Lookup1dBlock(std::vector<double> x, std::vector<double> y, TableEnds ends)
      : x_(std::move(x)), y_(std::move(y)), ends_(ends) {}

  void CalcOutput(const EvalContext& c) const override {
    double u = c.y[inputs_[0].slot];
    if (ends_ == TableEnds::kClamp) {
      if (u <= x_.front()) { c.y[output_slot_] = y_.front(); return; }
      if (u >= x_.back()) { c.y[output_slot_] = y_.back(); return; }
    }
    std::size_t i = FindInterval(x_, u);
    double s = (u - x_[i]) / (x_[i + 1] - x_[i]);
    c.y[output_slot_] = y_[i] + s * (y_[i + 1] - y_[i]);
  }

 private:
  std::vector<double> x_, y_;
  TableEnds ends_;
};
}  // namespace

std::unique_ptr<Block> MakeLookup1dBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "x", "y", "ends"});
  TableAxis x, y;
  TableEnds ends = TableEnds::kClamp;
  bool ok = ReadTableAxis(builder, "x", true, 2, &x);
  ok = ReadTableAxis(builder, "y", false, 2, &y) && ok;
  ok = ReadTableEnds(builder, &ends) && ok;
  if (ok && x.values.size() != y.values.size()) {
    builder.Problem("y", "has " + std::to_string(y.values.size()) + " values for " +
                             std::to_string(x.values.size()) + " breakpoints");
    ok = false;
  }
  if (ok && y.unit.dimension != builder.output_unit().dimension)
    builder.Problem("y/unit", "the table's values are " + y.unit.dimension.ToString() +
                                  " but the output is " + builder.output_unit().dimension.ToString());
  auto block = std::make_unique<Lookup1dBlock>(x.values, y.values, ends);
  Unit in_unit;
  if (builder.AddInput(*block, "in", true, &in_unit) && ok &&
      in_unit.dimension != x.unit.dimension)
    builder.Problem("in", "the input is " + in_unit.dimension.ToString() +
                              " but the table's breakpoints are " + x.unit.dimension.ToString());
  builder.Finish(*block);
  block->mutable_info().label = "table of " + std::to_string(x.values.size()) + " points";
  return block;
}

}  // namespace skidflow
