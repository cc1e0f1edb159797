// Block type "clock". The simulation time as a signal.

#include "blocks/block_types.h"

#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {
class ClockBlock : public Block {
 public:
  void CalcOutput(const EvalContext& c) const override { c.y[output_slot_] = c.t; }
  void EmitOutput(CodeWriter& w) const override { w.Statement(w.Y(output_slot_) + " = t;"); }
};
}  // namespace

std::unique_ptr<Block> MakeClockBlock(BlockBuilder& builder) {
  builder.AllowKeys({});
  if (builder.output_unit().dimension != Dimension::Time())
    builder.Problem("unit", "a clock's output is a time, but its unit is " +
                                builder.output_unit().dimension.ToString());
  else if (builder.output_unit().factor != 1.0)
    builder.Problem("unit", "a clock's output must be in s, the internal time unit");
  auto block = std::make_unique<ClockBlock>();
  builder.Finish(*block);
  block->mutable_info().label = "T";
  return block;
}

}  // namespace skidflow
