// Block type "relay". A relay with hysteresis: switches on when "in" >= "on_above", off when "in" <= "off_below", only between steps; its output depends on its mode only.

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
    SetOn(false);
  }

  void CalcOutput(const EvalContext& c) const override { c.y[output_slot_] = output_; }
  void EmitOutput(CodeWriter& w) const override {
    w.Statement(w.Y(output_slot_) + " = " + w.Mode(&output_) + ";");
  }
  bool has_modes() const override { return true; }
  // Off, it switches on where the input rises through on_above; on, off where it falls
  // through off_below.
  int num_roots() const override { return 1; }
  void Roots(const EvalContext& c, double* g) const override {
    double u = c.y[inputs_[0].slot];
    g[0] = on_ ? u - off_below_ : u - on_above_;
  }
  void ResetMode(double /*t*/) override { SetOn(initially_on_); }
  bool UpdateMode(double /*t*/, double* /*x*/, const double* y) override {
    double u = y[inputs_[0].slot];
    bool before = on_;
    if (!on_ && u >= on_above_) SetOn(true);
    else if (on_ && u <= off_below_) SetOn(false);
    return on_ != before;
  }

 private:
  double on_above_ = 0, off_below_ = 0, on_value_ = 0, off_value_ = 0;
  bool initially_on_ = false;
  void SetOn(bool on) {
    on_ = on;
    output_ = on ? on_value_ : off_value_;
  }
  bool on_ = false;
  double output_ = 0.0;  // the value of the present mode, which native code reads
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
    if (!(on_above > off_below))
      builder.Problem("off_below", "the relay's hysteresis needs off_below below on_above");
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
