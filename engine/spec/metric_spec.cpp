#include "engine/spec/metric_spec.h"

namespace skidflow {

namespace {
const char* const kTakes[] = {"initial", "final", "max", "min", "mean", "integral",
                              "rising_count", "rising_rate", "dominant_frequency", "expr"};

}  // namespace

std::vector<MetricSpec> ParseMetrics(const Json& value, const Location& where, const std::string& case_path,
                                     Diagnostics& d) {
  Json list = value;
  Location at = where;
  if (value.is_string()) {
    std::string path = PathRelativeTo(case_path, value.get<std::string>());
    try {
      list = LoadJsonFile(path);
    } catch (const InputError& e) {
      for (const Problem& p : e.problems())
        d.Add(p.where, p.message + (p.where.pointer.empty() ? " (named at " + where.Describe() + ")" : ""));
      return {};
    }
    at = Location{path, "", "", ""};
  }
  std::vector<MetricSpec> specs;
  if (!list.is_array()) {
    d.Add(at, "expected an array of metrics (or the path of a JSON file holding one)");
    return specs;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    Location item = at;
    item.pointer = PointerTo(at.pointer, i);
    ObjectReader r(list[i], item, d);
    r.AllowOnly({"id", "name", "signal", "take", "expr", "while", "unit", "level", "description"});
    MetricSpec s;
    s.where = item;
    s.id = r.RequireString("id");
    s.name = r.OptionalString("name", s.id);
    s.take = r.RequireString("take");
    s.signal = r.OptionalString("signal");
    s.expr = r.OptionalString("expr");
    s.when = r.OptionalString("while");
    s.unit_text = r.OptionalString("unit", "1");
    s.level = r.OptionalNumber("level", 0.0);
    r.OptionalString("description");
    bool known = false;
    for (const char* t : kTakes) known = known || s.take == t;
    if (!s.take.empty() && !known) {
      std::string list_text;
      for (const char* t : kTakes) list_text += (list_text.empty() ? "" : ", ") + std::string(t);
      r.Problem("take", "unknown take '" + s.take + "' (known: " + list_text + ")");
    }
    if (s.take == "expr" && s.expr.empty()) r.Problem("", "a metric taken as expr needs an \"expr\"");
    if (s.take != "expr" && !s.take.empty() && s.signal.empty()) r.Problem("", "a metric needs the \"signal\" it is taken of");
    if (r.ok()) specs.push_back(s);
  }
  return specs;
}

}  // namespace skidflow
