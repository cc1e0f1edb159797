// Block type "lookup_1d". Linear interpolation in a table of one variable, with an explicit end behaviour ("ends": "clamp" or "extrapolate"); with "derivative": true, the interpolant's slope (0 beyond clamped ends).

#include "blocks/block_types.h"

#include "engine/core/kernels.h"
#include "engine/expr/code_writer.h"

#include "blocks/table_data.h"

namespace skidflow {

namespace {
class Lookup1dBlock : public Block {
 public:
  Lookup1dBlock(std::vector<double> x, std::vector<double> y, TableEnds ends, bool derivative)
      : x_(std::move(x)), y_(std::move(y)), ends_(ends), derivative_(derivative) {}

  void CalcOutput(const EvalContext& c) const override {
    const int n = static_cast<int>(x_.size());
    const bool clamp = ends_ == TableEnds::kClamp;
    double u = c.y[inputs_[0].slot];
    c.y[output_slot_] = derivative_ ? kernels::Slope1(x_.data(), y_.data(), n, clamp, u)
                                    : kernels::Lookup1(x_.data(), y_.data(), n, clamp, u);
  }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = kernels::" + (derivative_ ? "Slope1(" : "Lookup1(") +
                w.Array(x_) + ", " + w.Array(y_) + ", " + std::to_string(x_.size()) + ", " +
                (ends_ == TableEnds::kClamp ? "true" : "false") + ", " + w.Y(inputs_[0].slot) + ");");
  }

 private:
  std::vector<double> x_, y_;
  TableEnds ends_;
  bool derivative_;  // the slope dy/dx of the interpolant instead of y
};
}  // namespace

std::unique_ptr<Block> MakeLookup1dBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "x", "y", "ends", "derivative"});
  bool derivative = false;
  if (const Json* d = builder.reader().Get("derivative")) {
    if (d->is_boolean()) derivative = d->get<bool>();
    else builder.Problem("derivative", "expected true or false");
  }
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
  const Dimension produced = derivative ? y.unit.dimension / x.unit.dimension : y.unit.dimension;
  if (ok && produced != builder.output_unit().dimension)
    builder.Problem("y/unit", std::string(derivative ? "the table's slope is " : "the table's values are ") +
                                  produced.ToString() + " but the output is " + builder.output_unit().dimension.ToString());
  auto block = std::make_unique<Lookup1dBlock>(x.values, y.values, ends, derivative);
  Unit in_unit;
  if (builder.AddInput(*block, "in", true, &in_unit) && ok &&
      in_unit.dimension != x.unit.dimension)
    builder.Problem("in", "the input is " + in_unit.dimension.ToString() +
                              " but the table's breakpoints are " + x.unit.dimension.ToString());
  builder.Finish(*block);
  block->mutable_info().label = std::string(derivative ? "slope of a table of " : "table of ") +
                                std::to_string(x.values.size()) + " points";
  return block;
}

}  // namespace skidflow
