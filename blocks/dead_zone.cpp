#include "blocks/dead_zone.h"

namespace skidflow {

namespace {
class DeadZoneBlock : public Block {
 public:
  DeadZoneBlock(double lower, double upper) : lower_(lower), upper_(upper) {}
  void CalcOutput(const EvalContext& c) const override {
    double u = c.y[inputs_[0].slot];
    c.y[output_slot_] = u > upper_ ? u - upper_ : (u < lower_ ? u - lower_ : 0.0);
  }

 private:
  double lower_, upper_;
};
}  // namespace

std::unique_ptr<Block> MakeDeadZoneBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "lower", "upper"});
  const Unit& unit = builder.output_unit();
  double lower = builder.Constant("lower", unit, true, 0.0);
  double upper = builder.Constant("upper", unit, true, 0.0);
  if (!(lower <= upper)) builder.Problem("upper", "the upper edge must not be below the lower edge");
  auto block = std::make_unique<DeadZoneBlock>(lower, upper);
  builder.AddInputLikeOutput(*block, "in", true);
  builder.Finish(*block);
  block->mutable_info().label = "dead zone [" + FormatNumber(unit.FromInternal(lower)) + ", " +
                                FormatNumber(unit.FromInternal(upper)) + "] " + unit.text;
  return block;
}

}  // namespace skidflow
