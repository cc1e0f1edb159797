// Block type "relay". A relay with hysteresis (none if "on_above" equals "off_below"): switches on when "in" >= "on_above", off when "in" <= "off_below", between steps, at the instant every solver locates; its output depends on its mode only.

#include "blocks/block_types.h"

#include "engine/expr/code_writer.h"

namespace skidflow {

namespace {
class RelayBlock : public Block {
 public:
  void Configure(double on_above, double off_below, double on_value, double off_value,
                 bool initially_on) {
    on_above_ = on_above;
    off_below_ = off_below;
    on_value_ = on_value;
    off_value_ = off_value;
    initially_on_ = initially_on;
  }

  // Modes: whether it is on, and the value of the present mode, which native code reads.
  int num_modes() const override { return 2; }
  void CalcOutput(const EvalContext& c) const override { c.y[output_slot_] = c.m[mode_index_ + 1]; }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = " + w.Mode(mode_index_ + 1) + ";");
  }
  // Off, it switches on where the input rises through on_above; on, off where it falls
  // through off_below.
  int num_roots() const override { return 1; }
  void Roots(const EvalContext& c, double* g) const override {
    double u = c.y[inputs_[0].slot];
    g[0] = c.m[mode_index_] != 0.0 ? u - off_below_ : u - on_above_;
  }
  void ResetMode(double /*t*/, const double* /*x*/, double* m) const override {
    SetOn(initially_on_, m);
  }
  bool UpdateMode(double /*t*/, double* /*x*/, const double* y, double* m) const override {
    double u = y[inputs_[0].slot];
    const bool before = m[mode_index_] != 0.0;
    if (!before && u >= on_above_) SetOn(true, m);
    else if (before && u <= off_below_) SetOn(false, m);
    return (m[mode_index_] != 0.0) != before;
  }

 private:
  double on_above_ = 0, off_below_ = 0, on_value_ = 0, off_value_ = 0;
  bool initially_on_ = false;
  void SetOn(bool on, double* m) const {
    m[mode_index_] = on ? 1.0 : 0.0;
    m[mode_index_ + 1] = on ? on_value_ : off_value_;
  }
};
}  // namespace

std::unique_ptr<Block> MakeRelayBlock(BlockBuilder& builder) {
  builder.AllowKeys({"in", "on_above", "off_below", "on_value", "off_value", "initial"});
  std::string initial = builder.reader().OptionalString("initial", "off");
  if (initial != "on" && initial != "off")
    builder.Problem("initial", "expected \"on\" or \"off\", got \"" + initial + "\"");
  auto block = std::make_unique<RelayBlock>();
  Unit in_unit;
  bool have_input = builder.AddInput(*block, "in", false, &in_unit);
  // Thresholds are in the input's unit; without an input there is nothing to compare.
  if (have_input) {
    double on_above = builder.Constant("on_above", in_unit, true, 0.0);
    double off_below = builder.Constant("off_below", in_unit, true, 0.0);
    if (!(on_above >= off_below))  // equal: no hysteresis, a comparator
      builder.Problem("off_below", "the relay's hysteresis needs off_below below on_above, or equal to it for none");
    double on_value = builder.Constant("on_value", builder.output_unit(), true, 0.0);
    double off_value = builder.Constant("off_value", builder.output_unit(), true, 0.0);
    block->Configure(on_above, off_below, on_value, off_value, initial == "on");
    block->mutable_info().label = "on >= " + FormatNumber(in_unit.FromInternal(on_above)) +
                                  ", off <= " + FormatNumber(in_unit.FromInternal(off_below)) +
                                  " " + in_unit.text;
  }
  std::string label = block->info().label;
  builder.Finish(*block);
  block->mutable_info().label = label;
  return block;
}

}  // namespace skidflow
