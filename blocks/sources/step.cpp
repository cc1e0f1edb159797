// Block type "step". A step source: "before" until "time", "after" from then on; the solver lands on the switching time.

#include "blocks/block_types.h"

#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {
class StepBlock : public Block {
 public:
  StepBlock(double time, double before, double after)
      : time_(time), before_(before), after_(after) {}
  // Modes: whether it has stepped, and the value of the present mode, which native code reads.
  int num_modes() const override { return 2; }
  void CalcOutput(const EvalContext& c) const override { c.y[output_slot_] = c.m[mode_index_ + 1]; }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = " + w.Mode(mode_index_ + 1) + ";");
  }
  bool has_breakpoints() const override { return true; }
  void ResetMode(double t, const double* /*x*/, double* m) const override { SetStepped(t >= time_, m); }
  bool UpdateMode(double t, double* /*x*/, const double* /*y*/, double* m) const override {
    const bool before = m[mode_index_] != 0.0;
    SetStepped(t >= time_, m);
    return (m[mode_index_] != 0.0) != before;
  }
  double NextBreakpoint(double t) const override {
    return t < time_ ? time_ : std::numeric_limits<double>::infinity();
  }

 private:
  double time_, before_, after_;
  void SetStepped(bool stepped, double* m) const {
    m[mode_index_] = stepped ? 1.0 : 0.0;
    m[mode_index_ + 1] = stepped ? after_ : before_;
  }
};
}  // namespace

std::unique_ptr<Block> MakeStepBlock(BlockBuilder& builder) {
  builder.AllowKeys({"time", "before", "after"});
  const Unit& unit = builder.output_unit();
  double time = builder.Constant("time", ParseUnit("s"), true, 0.0);
  double before = builder.Constant("before", unit, true, 0.0);
  double after = builder.Constant("after", unit, true, 0.0);
  auto block = std::make_unique<StepBlock>(time, before, after);
  builder.Finish(*block);
  block->mutable_info().label = "step at " + FormatNumber(time) + " s";
  return block;
}

}  // namespace skidflow
