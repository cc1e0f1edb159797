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
  builder.AddInputLikeOutput(*block, "in", true);
  builder.Finish(*block);
  block->mutable_info().label = "[" + FormatNumber(unit.FromInternal(lower)) + ", " +
                                FormatNumber(unit.FromInternal(upper)) + "] " + unit.text;
  return block;
}

}  // namespace skidflow
