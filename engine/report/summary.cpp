#include "engine/report/summary.h"

#include <algorithm>

#include "engine/core/version.h"

namespace skidflow {

namespace {
// " kt" after a number; nothing for the dimensionless unit "1" ("releases = 13", not "13 1").
std::string UnitSuffix(const std::string& unit) { return unit == "1" || unit.empty() ? "" : " " + unit; }

// The states that limited the most steps (StepperStats::limiting), most first: each state by
// its signal's global name (a block's k-th state as SIGNAL[k]) and its count of steps.
Json LimitingStates(const Model& model, const std::vector<long>& limiting) {
  std::vector<std::pair<long, std::string>> counted;
  for (const auto& b : model.blocks())
    for (int k = 0; k < b->num_states(); ++k) {
      const auto j = static_cast<std::size_t>(b->state_index() + k);
      if (j >= limiting.size() || limiting[j] == 0) continue;
      counted.emplace_back(limiting[j], b->info().output + (k == 0 ? "" : "[" + std::to_string(k) + "]"));
    }
  std::sort(counted.begin(), counted.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  Json out = Json::array();
  for (std::size_t i = 0; i < counted.size() && i < 5; ++i) out.push_back({{"state", counted[i].second}, {"steps", counted[i].first}});
  return out;
}

}  // namespace

Json RunSummaryJson(const Model& model, const Case& the_case, const RunResult& result) {
  Json s;
  s["case"] = the_case.name;
  s["solver"] = the_case.run.solver;
  s["t_final_s"] = result.t_final;
  s["stop_reason"] = result.stop_reason;
  // A case with a stop condition that ended at t_end did not stop: its stop's metrics
  // (stop_only) are withheld, so that no distance run is read as a stopping distance.
  const bool has_stop = !the_case.run.stop.empty();
  const bool stopped = has_stop && MetStopCondition(result);
  if (has_stop) s["stopped"] = stopped;
  s["steps"] = result.stats.steps;
  s["rejected_steps"] = result.stats.rejected;
  s["derivative_evaluations"] = result.stats.evaluations;
  s["output_evaluations"] = result.output_evaluations;
  s["jacobians"] = result.stats.jacobians;
  s["factorizations"] = result.stats.factorizations;
  s["newton_iterations"] = result.stats.newton_iterations;
  s["mode_changes"] = result.mode_changes;
  if (result.stats.jacobians > 0) {
    s["error_test_failures"] = result.stats.error_test_failures;
    s["newton_convergence_failures"] = result.stats.newton_failures;
    s["root_returns"] = result.stats.root_returns;
    s["limiting_states"] = LimitingStates(model, result.stats.limiting);
  }
  s["wall_time_s"] = result.wall_seconds;
  s["evaluation"] = result.evaluation;
  s["native_build_s"] = result.native_build_seconds;
  s["trim_iterations"] = result.trim_iterations;
  s["real_time_factor"] = result.wall_seconds > 0 ? (result.t_final - the_case.run.t_start) / result.wall_seconds : 0.0;
  Json finals = Json::object();
  const Recording& r = result.recording;
  for (std::size_t i = 1; i < r.names.size(); ++i) {
    int slot = model.FindSignal(r.names[i]);
    const Unit& u = r.units[i];
    finals[r.names[i]] = {{"value", u.FromInternal(result.final_signals[slot])}, {"unit", u.text}};
  }
  s["final_values"] = finals;
  Json metrics = Json::object(), notes = Json::array();
  std::string not_stopped;
  for (const MetricValue& m : result.metrics) {
    if (has_stop && !stopped && !m.not_stopped_say.empty())
      not_stopped += (not_stopped.empty() ? "" : ", ") + FormatNumber(m.value, 6) + UnitSuffix(m.unit.text) + " " + m.not_stopped_say;
    if (has_stop && !stopped && m.stop_only) {
      metrics[m.id] = {{"name", m.name}, {"value", nullptr}, {"unit", m.unit.text}, {"withheld", "did not stop"}};
      continue;
    }
    metrics[m.id] = {{"name", m.name}, {"value", m.value}, {"unit", m.unit.text}};
    if (!m.note.empty()) {
      metrics[m.id]["note"] = m.note;
      notes.push_back(m.name + ": " + m.note);
    }
  }
  s["metrics"] = metrics;
  if (has_stop && !stopped)
    s["did_not_stop"] = "did not stop: " + (not_stopped.empty() ? "" : not_stopped + " ") + "(" +
                        FormatNumber(result.t_final, 6) + " s)";
  if (!notes.empty()) s["notes"] = notes;
  return s;
}

Json RunInputsJson(const Case& the_case, const std::string& case_path, const std::vector<std::string>& sets,
                   const Json& options) {
  return {{"program", std::string("skidflow ") + ProgramVersion()}, {"case_file", case_path},
          {"file_hashes", Json(the_case.file_hashes)}, {"set", sets}, {"options", options}};
}

std::string RunSummaryText(const Json& s) {
  std::string out;
  out += "case " + s["case"].get<std::string>() + " (" + s["solver"].get<std::string>() + ")\n";
  out += "  stopped at t = " + FormatNumber(s["t_final_s"].get<double>(), 8) + " s: " +
         s["stop_reason"].get<std::string>() + "\n";
  out += "  steps " + std::to_string(s["steps"].get<long>()) + ", rejected " +
         std::to_string(s["rejected_steps"].get<long>()) + ", derivative evaluations " +
         std::to_string(s["derivative_evaluations"].get<long>()) + " (+" +
         std::to_string(s["output_evaluations"].get<long>()) + " for output), mode changes " +
         std::to_string(s["mode_changes"].get<long>()) + "\n";
  if (s["jacobians"].get<long>() > 0)
    out += "  implicit solver: " + std::to_string(s["jacobians"].get<long>()) + " Jacobians, " +
           std::to_string(s["factorizations"].get<long>()) + " factorizations, " +
           std::to_string(s["newton_iterations"].get<long>()) + " Newton iterations\n";
  if (s.contains("limiting_states")) {
    out += "  rejected: " + std::to_string(s["error_test_failures"].get<long>()) + " by the error test, " +
           std::to_string(s["newton_convergence_failures"].get<long>()) + " by Newton failing to converge; " +
           std::to_string(s["root_returns"].get<long>()) + " steps ended on a switching root\n";
    out += "  steps limited by (largest weighted local error):";
    for (const Json& l : s["limiting_states"])
      out += " " + l["state"].get<std::string>() + " " + std::to_string(l["steps"].get<long>()) + ",";
    if (out.back() == ',') out.pop_back();
    out += "\n";
  }
  if (s["trim_iterations"].get<int>() > 0)
    out += "  started in static equilibrium (trim: " + std::to_string(s["trim_iterations"].get<int>()) + " Newton iterations)\n";
  out += "  wall time " + FormatNumber(s["wall_time_s"].get<double>(), 4) + " s, real-time factor " +
         FormatNumber(s["real_time_factor"].get<double>(), 4) + "; evaluation " +
         s["evaluation"].get<std::string>();
  if (s["native_build_s"].get<double>() > 0.0)
    out += " in " + FormatNumber(s["native_build_s"].get<double>(), 3) + " s before the run";
  out += "\n";
  if (s.contains("did_not_stop")) out += "  " + s["did_not_stop"].get<std::string>() + "\n";
  // --check-tolerance: a metric that moved by more than 0.1 % at a tenth of the tolerance is
  // given as the range of the two runs, not as one number.
  const Json* moved = nullptr;
  if (s.contains("tolerance_check")) {
    const Json& c = s["tolerance_check"];
    moved = &c["moved"];
    out += "  tolerance check at rtol " + FormatNumber(c["rtol"][0].get<double>(), 3) + " and " +
           FormatNumber(c["rtol"][1].get<double>(), 3) + ": " +
           (c["path_sensitive"].get<bool>()
                ? "path-sensitive, the stop has no single answer: " + std::to_string(moved->size()) +
                      " metrics move by more than 0.1 % (given as ranges)\n"
                : "the stop's metrics move by less than 0.1 %" +
                      (moved->empty() ? std::string() : "; " + std::to_string(moved->size()) + " others do (given as ranges)") + "\n");
  }
  if (!s["metrics"].empty()) {
    out += "  results:\n";
    for (auto it = s["metrics"].begin(); it != s["metrics"].end(); ++it) {
      if (it.value()["value"].is_null()) continue;
      if (moved != nullptr && moved->contains(it.key()))
        out += "    " + it.value()["name"].get<std::string>() + " = " + FormatNumber((*moved)[it.key()][0].get<double>(), 6) +
               " to " + FormatNumber((*moved)[it.key()][1].get<double>(), 6) + UnitSuffix(it.value()["unit"].get<std::string>()) +
               " (moves with the tolerance)";
      else
        out += "    " + it.value()["name"].get<std::string>() + " = " + FormatNumber(it.value()["value"].get<double>(), 6) +
               UnitSuffix(it.value()["unit"].get<std::string>());
      if (it.value().contains("note")) out += " (" + it.value()["note"].get<std::string>() + ")";
      out += "\n";
    }
  }
  out += "  final values:\n";
  for (auto it = s["final_values"].begin(); it != s["final_values"].end(); ++it)
    out += "    " + it.key() + " = " + FormatNumber(it.value()["value"].get<double>(), 8) +
           UnitSuffix(it.value()["unit"].get<std::string>()) + "\n";
  return out;
}

std::string UncheckedBlocksText(const Model& model) {
  std::string out;
  for (const auto& b : model.blocks())
    if (!b->info().unchecked.empty())
      out += "  " + Model::Describe(*b) + ": " + b->info().unchecked + "\n";
  return out.empty() ? "" : "blocks not dimensionally checked:\n" + out;
}

}  // namespace skidflow
