// Block type "step". A step source: "before" until "time", "after" from then on; the solver lands on the switching time.

#include "blocks/block_types.h"

#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {
class StepBlock : public Block {
 public:
  StepBlock(double time, double before, double after)
      : time_(time), before_(before), after_(after), output_(before) {}
  void CalcOutput(const EvalContext& c) const override { c.y[output_slot_] = output_; }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = " + w.Mode(&output_) + ";");
  }
  bool has_modes() const override { return true; }
  bool has_breakpoints() const override { return true; }
  void ResetMode(double t) override { SetStepped(t >= time_); }
  bool UpdateMode(double t, double* /*x*/, const double* /*y*/) override {
    bool before = stepped_;
    SetStepped(t >= time_);
    return stepped_ != before;
  }
  double NextBreakpoint(double t) const override {
    return t < time_ ? time_ : std::numeric_limits<double>::infinity();
  }

 private:
  double time_, before_, after_;
  void SetStepped(bool stepped) {
    stepped_ = stepped;
    output_ = stepped ? after_ : before_;
  }
  bool stepped_ = false;
  double output_;  // the value of the present mode, which native code reads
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
