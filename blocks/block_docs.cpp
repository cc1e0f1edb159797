#include "blocks/block_docs.h"

namespace skidflow {

namespace {
// "constant": a JSON number in the unit named, or a string expression of parameters and
// numbers with units ("ABP*100[psi]") whose dimension must be that unit's.
const std::vector<BlockTypeDoc> kDocs = {
    {"constant", "out = value", "no inputs; no state",
     {{"value", "constant (out's unit)", nullptr, "the output's value"}}},
    {"clock", "out = t", "no inputs; the simulation time as a signal (out's unit must be a time)", {}},
    {"function", "out = expr", "every signal the expression names is a direct (feedthrough) input",
     {{"expr", "expression", nullptr,
       "signals, parameters, numbers with units (1[ft/s]), + - * / ^, comparisons, && || !, c ? a : b, functions "
       "(README \"Diagrams and cases\"); proved dimensionally consistent with out's unit unless \"unchecked\". "
       "abs, sign, min, max, clamp and comparisons inside it are evaluated as written, not located: a kink or "
       "jump inside a step is left to the step-size control (a fixed rk4 step straddles it); to have the solver "
       "locate a switch, make the block switching or use a relay"},
      {"switching", "true or false", "false",
       "each comparison (< <= > >=), sign, abs, min, max and clamp in expr becomes a mode: within a step it keeps "
       "the branch chosen (a comparison its truth, sign and abs the sign of their argument, min and max the "
       "argument taken, pairwise left to right, clamp below, inside or above), and every solver ends the step "
       "where its switching function changes sign (p - q, the argument, a - b, x - lo and x - hi), where the "
       "branch is chosen anew; == and != are refused (no crossing to locate), floor and ceil stay as written"}}},
    {"integrator", "out = initial + integral of in dt", "one state; out depends on the state only, so it closes loops",
     {{"in", "signal (out's unit per second)", nullptr, "the rate integrated"},
      {"initial", "constant (out's unit)", "0", "the state at the start (a case's \"initial\" overrides it)"}}},
    {"limited_integrator", "out = integral of in dt, held in [lower, upper]",
     "one state and one mode. out is the state clamped to [lower, upper] in every evaluation, the solvers' stages "
     "included. Free, the state integrates in, and the instant it reaches a limit is located by every solver (a "
     "switching function, the state's distance to the limit) and the step ends there; held, the rate is zero while "
     "in pushes outward (the state stays on the limit) and is in again as soon as in turns back, without a located "
     "event (the rate is continuous there); the mode is free again once the state has left the limit",
     {{"in", "signal (out's unit per second)", nullptr, "the rate integrated"},
      {"initial", "constant (out's unit)", "0", "the state at the start, inside [lower, upper]"},
      {"lower", "constant (out's unit)", "no lower limit", "the lower limit"},
      {"upper", "constant (out's unit)", "no upper limit", "the upper limit, above lower"}}},
    {"lag", "tau * d(out)/dt = in - out", "one state; out depends on the state only",
     {{"in", "signal (out's unit)", nullptr, "the input followed"},
      {"tau", "constant (s)", nullptr, "the time constant"},
      {"initial", "constant (out's unit)", "0", "out at the start"}}},
    {"lookup_1d", "out = y(in), linear between the breakpoints x", "in is a direct input",
     {{"in", "signal (x's dimension)", nullptr, "the table's argument"},
      {"x", "{\"unit\": U, \"values\": [...]}", nullptr, "breakpoints, strictly rising, at least 2"},
      {"y", "{\"unit\": U, \"values\": [...]}", nullptr, "one value per breakpoint, in out's dimension"},
      {"ends", "\"clamp\" or \"extrapolate\"", nullptr, "past the ends: hold the end value, or continue the end segment"},
      {"derivative", "true or false", "false", "give the interpolant's slope dy/dx instead (0 beyond clamped ends)"}}},
    {"lookup_2d", "out = z(in[0], in[1]), bilinear in the grid x by y", "both inputs are direct",
     {{"in", "[signal, signal]", nullptr, "the arguments along x and along y"},
      {"x", "{\"unit\": U, \"values\": [...]}", nullptr, "breakpoints along in[0], strictly rising"},
      {"y", "{\"unit\": U, \"values\": [...]}", nullptr, "breakpoints along in[1], strictly rising"},
      {"z", "{\"unit\": U, \"values\": [[...], ...]}", nullptr, "one row per x breakpoint, one number per y breakpoint"},
      {"ends", "\"clamp\" or \"extrapolate\"", nullptr, "past the ends of either axis"}}},
    {"limiter", "out = min(max(in, lower), upper)", "in is a direct input",
     {{"in", "signal (out's dimension)", nullptr, "the signal limited"},
      {"lower", "constant (out's unit)", "no lower limit", "the lower limit"},
      {"upper", "constant (out's unit)", "no upper limit", "the upper limit, above lower"}}},
    {"dead_zone", "out = 0 inside [lower, upper], in - upper above it, in - lower below it", "in is a direct input",
     {{"in", "signal (out's dimension)", nullptr, "the input"},
      {"lower", "constant (out's unit)", nullptr, "the zone's lower edge"},
      {"upper", "constant (out's unit)", nullptr, "the zone's upper edge, above lower"}}},
    {"relay", "out = on_value once in >= on_above, off_value once in <= off_below, else as before",
     "one mode; out depends on the mode only; every solver locates the switching (the step ends there)",
     {{"in", "signal", nullptr, "the input compared"},
      {"on_above", "constant (in's unit)", nullptr, "switches on at or above this"},
      {"off_below", "constant (in's unit)", nullptr, "switches off at or below this; not above on_above (equal: no hysteresis)"},
      {"on_value", "constant (out's unit)", nullptr, "the output when on"},
      {"off_value", "constant (out's unit)", nullptr, "the output when off"},
      {"initial", "\"on\" or \"off\"", "\"off\"", "the state at the start"}}},
    {"switch", "out = above if control >= threshold, else otherwise", "all three inputs are direct",
     {{"control", "signal", nullptr, "the signal compared"},
      {"threshold", "constant (control's unit)", nullptr, "the level"},
      {"above", "signal (out's dimension)", nullptr, "taken at or above the threshold"},
      {"otherwise", "signal (out's dimension)", nullptr, "taken below it"}}},
    {"step", "out = before until time, after from then on", "no inputs; the solver lands on the switching time",
     {{"time", "constant (s)", nullptr, "when it steps"},
      {"before", "constant (out's unit)", nullptr, "the value before"},
      {"after", "constant (out's unit)", nullptr, "the value from then on"}}},
    {"ramp", "out = from until start_time, then a straight line to `to` over duration, then to (the form of eq 2.1)",
     "no inputs; the solver lands on the ramp's corners",
     {{"start_time", "constant (s)", "0", "when the ramp starts"},
      {"duration", "constant (s)", nullptr, "how long it takes"},
      {"from", "constant (out's unit)", nullptr, "the value before"},
      {"to", "constant (out's unit)", nullptr, "the value after"}}},
};

const std::vector<BlockKeyDoc> kCommon = {
    {"id", "string", nullptr, "the block's name in messages: the report's equation number where it has one"},
    {"type", "string", nullptr, "the block type (below)"},
    {"eq", "string", "none", "the report's equation the block implements, if not its id"},
    {"out", "signal name", nullptr, "the signal the block writes (one block per signal)"},
    {"unit", "unit", "the interface's", "out's unit; required unless out is an interface output"},
    {"provenance", "\"seed\", \"reading\" or \"reconstructed\"", "\"seed\"",
     "the report's text, a reading of a garbled equation, or rebuilt from the physics"},
    {"reason", "string", "none", "one line on why; required for reading and reconstructed"},
    {"unchecked", "string", "none", "the reason a function is exempt from the dimension proof"},
    {"description", "string", "none", "free text"},
    {"notes", "string", "none", "free text"},
};

void Line(std::string& out, const BlockKeyDoc& k) {
  out += "    " + std::string(k.key) + " (" + k.kind + (k.fallback ? std::string(", default ") + k.fallback : ", required") +
         "): " + k.meaning + "\n";
}

// Markdown's table cells may not hold a bare '|'.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void Table(std::string& out, const std::vector<BlockKeyDoc>& keys) {
  out += "| key | kind | default | meaning |\n|---|---|---|---|\n";
  for (const BlockKeyDoc& k : keys)
    out += "| `" + std::string(k.key) + "` | " + Cell(k.kind) + " | " + (k.fallback ? Cell(k.fallback) : "required") +
           " | " + Cell(k.meaning) + " |\n";
}
}  // namespace

const std::vector<BlockTypeDoc>& BlockTypeDocs() { return kDocs; }

const BlockTypeDoc* FindBlockTypeDoc(const std::string& type) {
  for (const BlockTypeDoc& d : kDocs)
    if (type == d.type) return &d;
  return nullptr;
}

const std::vector<BlockKeyDoc>& CommonBlockKeyDocs() { return kCommon; }

std::string BlockReferenceText(const std::string& type) {
  std::string out;
  if (type.empty()) {
    out += "Every block has these keys:\n";
    for (const BlockKeyDoc& k : kCommon) Line(out, k);
  }
  for (const BlockTypeDoc& d : kDocs) {
    if (!type.empty() && type != d.type) continue;
    out += std::string(out.empty() ? "" : "\n") + d.type + ": " + d.summary + "\n  " + d.behaviour + "\n";
    if (d.keys.empty()) out += "  no keys of its own\n";
    for (const BlockKeyDoc& k : d.keys) Line(out, k);
  }
  return out;
}

std::string BlockReferenceMarkdown() {
  std::string out =
      "# Block types\n\n"
      "Generated by `build/diagram_run --blocks --markdown` from the table the loader checks "
      "(`blocks/block_docs.cpp`); a test fails when this file differs from what it generates.\n\n"
      "A *constant* key takes a JSON number in the unit said, or a string: an expression of the "
      "diagram's parameters and numbers with units (`\"ABP*100[psi]\"`) whose dimension must be that "
      "unit's. A *signal* key names a signal: an interface input or another block's `out`.\n\n"
      "## Keys of every block\n\n";
  Table(out, kCommon);
  for (const BlockTypeDoc& d : kDocs) {
    out += "\n## `" + std::string(d.type) + "`\n\n" + d.summary + ".\n\n" + d.behaviour + ".\n\n";
    if (d.keys.empty()) out += "No keys of its own.\n";
    else Table(out, d.keys);
  }
  return out;
}

}  // namespace skidflow
