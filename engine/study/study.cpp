#include "engine/study/study.h"

#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "engine/model/linker.h"
#include "engine/run/native_evaluation.h"
#include "engine/run/simulation.h"
#include "engine/spec/loader.h"
#include "engine/spec/run_options.h"

namespace skidflow {

struct Study::Prepared {
  Case c;
};

namespace {

// The factor's value as --set NAME=VALUE would give it, for each parameter it sets.
void AddOverrides(const Factor& f, const FactorValue& v, std::vector<ValueOverride>& overrides) {
  Json value = v.is_name() ? Json(v.name) : v.unit.empty() ? Json(v.number) : Json{{"value", v.number}, {"unit", v.unit}};
  for (const std::string& name : f.parameters) overrides.push_back(ValueOverride{name, value, f.where});
}

// The module and block a scale factor names ("runway.9.1"): the longest instance name that
// is a prefix (instance names may hold dots, left_gear.brake, and so may block ids, 9.1).
std::pair<int, int> FindTable(const Case& c, const std::string& target) {
  int module = -1;
  std::size_t best = 0;
  for (std::size_t m = 0; m < c.modules.size(); ++m) {
    const std::string& name = c.modules[m].name;
    if (name.size() + 1 < target.size() && name.size() > best && target.compare(0, name.size(), name) == 0 &&
        target[name.size()] == '.') {
      module = static_cast<int>(m);
      best = name.size();
    }
  }
  if (module < 0) return {-1, -1};
  const std::string id = target.substr(best + 1);
  const auto& blocks = c.modules[module].diagram->blocks;
  for (std::size_t b = 0; b < blocks.size(); ++b)
    if (blocks[b].id == id) return {module, static_cast<int>(b)};
  return {module, -1};
}

// A run option's value as its flag's text: a name, or a number in the option's unit (the
// study file's reader put every time in s). Nothing, and `problem` said, for another unit.
std::optional<std::string> OptionText(const RunOption& o, const FactorValue& v, std::string& problem) {
  if (v.is_name()) return v.name;
  if (v.unit.empty() || (o.unit == "s" && v.unit == "s")) return Json(v.number).dump();  // shortest, exact
  problem = "'" + v.Text() + "': " + o.object + "." + o.name + " is " +
            (o.unit == "s" ? "a time (in s, or \"VALUE UNIT\" of a time)" : "a plain number (" + o.unit + ")");
  return std::nullopt;
}

// The run options a point sets, as the flags that would set them, each at its factor; with
// `refused`, a value in a unit its option is not in is counted there and left out, else it throws.
std::vector<CommandLineOption> RunOptionsOf(const StudySpec& spec, const RunPoint& point, int* refused = nullptr) {
  std::vector<CommandLineOption> given;
  for (std::size_t j = 0; j < spec.factors.size(); ++j) {
    const Factor& f = spec.factors[j];
    if (!f.is_run_option() || !point.values[j]) continue;
    const RunOption& o = RunOptionNamed(f.run_option);
    std::string problem;
    const std::optional<std::string> text = OptionText(o, *point.values[j], problem);
    if (!text && refused == nullptr) throw std::logic_error(problem);  // Check refused it before any run
    if (!text) ++*refused;
    else given.push_back(CommandLineOption{&o, *text, f.where});
  }
  return given;
}

// The values a parameter factor is checked at before anything runs.
std::vector<FactorValue> CheckedValues(const Factor& f) {
  if (!f.distribution) return f.values;
  const Distribution& d = *f.distribution;
  if (d.kind == "uniform") return {{d.a, d.unit, ""}, {d.b, d.unit, ""}};
  if (d.kind == "truncated_normal") return {{d.min, d.unit, ""}, {d.max, d.unit, ""}};
  return {{d.a, d.unit, ""}};  // normal: the mean; lognormal: the median
}

}  // namespace

Study::Study(StudySpec spec) : spec_(std::move(spec)) {
  points_ = DesignPoints(spec_);
  Diagnostics d;
  for (const FactorValue& v : spec_.factors.at(0).values) {
    auto p = std::make_unique<Prepared>();
    try {
      p->c = LoadCase(PathRelativeTo(spec_.path, v.name));
    } catch (const InputError& e) {
      for (const Problem& problem : e.problems()) d.Add(problem.where, problem.message);
    }
    cases_.push_back(std::move(p));
  }
  d.ThrowIfAny();
  std::set<std::string> seen;
  for (const auto& p : cases_)
    for (const MetricSpec& m : p->c.metrics)
      if (seen.insert(m.id).second) metrics_.push_back(MetricColumn{m.id, m.name, m.unit_text});
  if (!spec_.objective.empty() && !seen.count(spec_.objective))
    d.Add(Location{spec_.path, "/objective/metric", "", ""}, "'" + spec_.objective + "' is no metric of the case");
  d.ThrowIfAny();
  Check();
}

Study::~Study() = default;

void Study::Check() {
  Diagnostics d;
  std::set<std::string> said;
  auto add = [&](const Problem& p) {
    if (said.insert(p.Describe()).second) d.Add(p.where, p.message);
  };
  for (std::size_t k = 0; k < cases_.size(); ++k) {
    const Case& c = cases_[k]->c;
    for (std::size_t j = 1; j < spec_.factors.size(); ++j) {
      const Factor& f = spec_.factors[j];
      for (std::size_t t = 0; t < f.tables.size(); ++t) {
        const auto [module, block] = FindTable(c, f.tables[t]);
        const Location at{spec_.path, f.where.pointer + "/scale/" + std::to_string(t), "", ""};
        if (module < 0 || block < 0) {
          add(Problem{at, "'" + f.tables[t] + "' is no block of " + c.path + (module < 0 ? " (no such instance)" : "")});
          continue;
        }
        const std::string& type = c.modules[module].diagram->blocks[block].type;
        if (type != "lookup_1d" && type != "lookup_2d")
          add(Problem{at, "'" + f.tables[t] + "' is a " + type + " block, not a lookup table"});
      }
      if (f.is_scale()) continue;
      if (f.is_run_option()) {
        for (const FactorValue& v : f.values) {
          std::string problem;
          if (!OptionText(RunOptionNamed(f.run_option), v, problem)) add(Problem{f.where, problem});
        }
        continue;
      }
      for (const FactorValue& v : CheckedValues(f)) {
        LinkOptions options;
        AddOverrides(f, v, options.overrides);
        try {
          Link(c, options);
        } catch (const InputError& e) {
          for (const Problem& p : e.problems()) add(p);
        }
      }
    }
  }
  CheckRunOptions(d);
  d.ThrowIfAny();
  // The native library once per case, before the runs share it.
  for (const auto& p : cases_) {
    if (p->c.run.evaluation != "native") continue;
    try {
      UseNativeEvaluation(Link(p->c));
    } catch (const std::exception& e) {
      d.Add(Location{p->c.path, "/run/evaluation", "", ""}, e.what());
    }
  }
  d.ThrowIfAny();
}

// Each case with every set of run options its points give, applied as the flags are.
void Study::CheckRunOptions(Diagnostics& d) {
  std::set<std::string> said;
  for (std::size_t k = 0; k < cases_.size(); ++k) {
    std::set<std::vector<std::string>> checked;
    for (const RunPoint& point : points_) {
      if (&CaseOf(point) != cases_[k].get()) continue;
      int refused = 0;  // in a unit its option is not in: said by Check, the others checked here
      const std::vector<CommandLineOption> given = RunOptionsOf(spec_, point, &refused);
      std::vector<std::string> texts;
      for (const CommandLineOption& g : given) texts.push_back(g.option->name + "=" + g.text);
      if (given.empty() || !checked.insert(texts).second) continue;
      Case c = cases_[k]->c;
      try {
        for (const std::string& note : ApplyCommandLineOptions(given, c))
          if (said.insert(c.path + note).second) notes_.push_back(c.path + ": " + note);
      } catch (const InputError& e) {
        for (const Problem& p : e.problems())
          if (said.insert(p.Describe() + c.path).second) d.Add(p.where, p.message + " (case " + c.path + ")");
      }
    }
  }
}

std::map<std::string, std::string> Study::FileHashes() const {
  std::map<std::string, std::string> files{{spec_.path, spec_.hash}};
  for (const auto& p : cases_) files.insert(p->c.file_hashes.begin(), p->c.file_hashes.end());
  return files;
}

const Study::Prepared& Study::CaseOf(const RunPoint& point) const {
  const FactorValue& v = *point.values.at(0);
  for (std::size_t k = 0; k < cases_.size(); ++k)
    if (spec_.factors[0].values[k] == v) return *cases_[k];
  throw std::logic_error("a design point names a case the study does not");
}

Case Study::RunCase(const RunPoint& point, std::vector<ValueOverride>& overrides) const {
  Case c = CaseOf(point).c;
  ApplyCommandLineOptions(RunOptionsOf(spec_, point), c);  // its notes are the check's
  for (std::size_t j = 1; j < spec_.factors.size(); ++j) {
    if (!point.values[j]) continue;
    const Factor& f = spec_.factors[j];
    if (f.is_run_option()) continue;
    if (!f.is_scale()) {
      AddOverrides(f, *point.values[j], overrides);
      continue;
    }
    for (const std::string& target : f.tables) {
      const auto [module, block] = FindTable(c, target);
      auto diagram = std::make_shared<Diagram>(*c.modules[module].diagram);  // this run's copy
      Json& b = diagram->blocks[block].json;
      const double s = point.values[j]->number;
      if (b.at("type") == "lookup_1d") {
        for (Json& y : b.at("y").at("values")) y = y.get<double>() * s;
      } else {
        for (Json& row : b.at("z").at("values"))
          for (Json& z : row) z = z.get<double>() * s;
      }
      c.modules[module].diagram = diagram;
    }
  }
  return c;
}

StudyRow Study::Run(const RunPoint& point) const {
  const auto start = std::chrono::steady_clock::now();
  StudyRow row;
  row.index = point.index;
  row.inputs = point.values;
  row.metrics.assign(metrics_.size(), std::nullopt);
  try {
    LinkOptions options;
    const Case c = RunCase(point, options.overrides);
    const Model model = Link(c, options);
    const RunResult r = Simulation(model, c.run, c.record, c.metrics).Run();
    const bool has_stop = !c.run.stop.empty(), stopped = MetStopCondition(r);
    row.status = !has_stop ? "ended" : stopped ? "stopped" : "did not stop";
    if (has_stop && !stopped) row.message = "did not stop by t = " + FormatNumber(r.t_final, 6) + " s";
    for (const MetricValue& m : r.metrics) {
      if (has_stop && !stopped && m.stop_only) continue;  // withheld, as in the run's summary
      for (std::size_t k = 0; k < metrics_.size(); ++k)
        if (metrics_[k].id == m.id) row.metrics[k] = m.value;
    }
  } catch (const std::exception& e) {
    row.status = "failed";
    row.message = e.what();
  }
  row.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

void Study::RunAll(const std::vector<std::size_t>& which, int jobs, const std::function<void(const StudyRow&)>& done,
                   const std::atomic<bool>& stop) const {
  std::size_t next = 0;  // the function below is called by one thread at a time
  RunAll([&]() -> std::optional<std::size_t> {
    if (next >= which.size()) return std::nullopt;
    return which[next++];
  }, jobs, done, stop);
}

void Study::RunAll(const std::function<std::optional<std::size_t>()>& next, int jobs,
                   const std::function<void(const StudyRow&)>& done, const std::atomic<bool>& stop) const {
  std::mutex taking, report;
  auto work = [&] {
    while (!stop.load()) {
      std::optional<std::size_t> i;
      {
        std::lock_guard<std::mutex> lock(taking);
        i = next();
      }
      if (!i) return;
      StudyRow row = Run(points_.at(*i));
      std::lock_guard<std::mutex> lock(report);
      done(row);
    }
  };
  std::vector<std::thread> workers;
  for (int w = 1; w < jobs; ++w) workers.emplace_back(work);
  work();
  for (std::thread& t : workers) t.join();
}

}  // namespace skidflow
