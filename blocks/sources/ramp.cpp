// Block type "ramp". A ramp source: "from" until "start_time", a straight line to "to" over "duration", then "to" (the form of the report's eq 2.1).

#include "blocks/block_types.h"

#include "engine/core/kernels.h"
#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {
class RampBlock : public Block {
 public:
  RampBlock(double start, double duration, double from, double to)
      : start_(start), duration_(duration), from_(from), to_(to) {}
  void CalcOutput(const EvalContext& c) const override {
    c.y[output_slot_] = kernels::Ramp(c.t, start_, duration_, from_, to_);
  }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = kernels::Ramp(t, " + w.Constant(start_) + ", " +
                w.Constant(duration_) + ", " + w.Constant(from_) + ", " + w.Constant(to_) + ");");
  }
  bool has_breakpoints() const override { return true; }
  // The ramp is continuous; its corners are breakpoints so that no step straddles them.
  double NextBreakpoint(double t) const override {
    if (t < start_) return start_;
    if (t < start_ + duration_) return start_ + duration_;
    return std::numeric_limits<double>::infinity();
  }

 private:
  double start_, duration_, from_, to_;
};
}  // namespace

std::unique_ptr<Block> MakeRampBlock(BlockBuilder& builder) {
  builder.AllowKeys({"start_time", "duration", "from", "to"});
  const Unit& unit = builder.output_unit();
  const Unit seconds = ParseUnit("s");
  double start = builder.Constant("start_time", seconds, false, 0.0);
  double duration = builder.Constant("duration", seconds, true, 1.0);
  if (!(duration > 0.0)) builder.Problem("duration", "the ramp's duration must be positive");
  double from = builder.Constant("from", unit, true, 0.0);
  double to = builder.Constant("to", unit, true, 0.0);
  auto block = std::make_unique<RampBlock>(start, duration > 0.0 ? duration : 1.0, from, to);
  builder.Finish(*block);
  block->mutable_info().label = "ramp over " + FormatNumber(duration) + " s";
  return block;
}

}  // namespace skidflow
