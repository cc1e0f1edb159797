#include "blocks/limiter.h"

namespace skidflow {

namespace {
class LimiterBlock : public Block {
 public:
  LimiterBlock(double lower, double upper) : lower_(lower), upper_(upper) {}
  void CalcOutput(const EvalContext& c) const override {
    double u = c.y[inputs_[0].slot];
    c.y[output_slot_] = u < lower_ ? lower_ : (u > upper_ ? upper_ : u);
  }

 private:
  double lower_, upper_;
};
}  // namespace

std::unique_ptr<Block> MakeLimiterBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "lower", "upper"});
  const Unit& unit = builder.output_unit();
  double lower = builder.Constant("lower", unit, true, 0.0);
  double upper = builder.Constant("upper", unit, true, 0.0);
  if (!(lower < upper)) builder.Problem("upper", "the upper limit must be above the lower limit");
  auto block = std::make_unique<LimiterBlock>(lower, upper);
  Unit in_unit;
  if (builder.AddInput(*block, "in", true, &in_unit) && in_unit.dimension != unit.dimension)
    builder.Problem("in", "the input is " + in_unit.dimension.ToString() + " but the output is " +
                              unit.dimension.ToString());
  builder.Finish(*block);
  block->mutable_info().label = "[" + FormatNumber(unit.FromInternal(lower)) + ", " +
                                FormatNumber(unit.FromInternal(upper)) + "] " + unit.text;
  return block;
}

}  // namespace skidflow
