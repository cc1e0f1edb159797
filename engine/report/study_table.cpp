#include "engine/report/study_table.h"

#include <algorithm>

#include "engine/core/fingerprint.h"
#include "engine/core/units.h"
#include "engine/core/version.h"
#include "engine/study/statistics.h"

namespace skidflow {

namespace {

std::string Header(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

// The shortest text that reads back as the same double (nlohmann's, as in the JSON table).
std::string Exact(double value) { return Json(value).dump(); }

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// An input in its column's unit.
std::string InputText(const Json& input, const std::string& column_unit) {
  if (input.is_null()) return "";
  if (input.is_string()) return input.get<std::string>();
  const double value = input.at("value").get<double>();
  const std::string unit = input.at("unit").get<std::string>();
  if (unit == column_unit || unit.empty() || column_unit.empty()) return Exact(value);
  return Exact(ParseUnit(column_unit).FromInternal(ParseUnit(unit).ToInternal(value)));
}

}  // namespace

Json StudyTableHeader(const Study& study, const std::string& shard) {
  const StudySpec& s = study.spec();
  Json factors = Json::array(), metrics = Json::array();
  for (const Factor& f : s.factors) factors.push_back({{"name", f.name}, {"unit", f.unit}});
  for (const MetricColumn& m : study.metrics()) metrics.push_back({{"id", m.id}, {"name", m.name}, {"unit", m.unit}});
  const std::string objective = !s.objective.empty() ? s.objective : study.metrics().empty() ? "" : study.metrics()[0].id;
  // One hash of every input (the study file's and each case's files'), and each file's.
  const std::map<std::string, std::string> files = study.FileHashes();
  std::string all;
  for (const auto& [path, hash] : files) all += path + " " + hash + "\n";
  return {{"study", s.name}, {"title", s.title}, {"file", s.path}, {"hash", Fingerprint(all)}, {"file_hashes", files},
          {"design", s.design},
          {"runs", study.points().size()}, {"factors", factors}, {"metrics", metrics},
          {"objective", {{"metric", objective}, {"better", s.higher_is_better ? "higher" : "lower"}}},
          {"shard", shard}};
}

Json StudyRowJson(const Study& study, const StudyRow& row) {
  Json inputs = Json::object(), metrics = Json::object();
  const StudySpec& s = study.spec();
  for (std::size_t j = 0; j < s.factors.size(); ++j) {
    const auto& v = row.inputs[j];
    inputs[s.factors[j].name] = !v ? Json(nullptr) : v->is_name() ? Json(v->name) : Json{{"value", v->number}, {"unit", v->unit}};
  }
  for (std::size_t k = 0; k < study.metrics().size(); ++k)
    metrics[study.metrics()[k].id] = row.metrics[k] ? Json(*row.metrics[k]) : Json(nullptr);
  return {{"run", row.index}, {"inputs", inputs}, {"status", row.status}, {"message", row.message},
          {"metrics", metrics}, {"wall_time_s", row.wall_seconds}};
}

Json StudyTableJson(const StudyTable& table, std::size_t expected_rows) {
  return {{"header", table.header}, {"complete", table.rows.size() == expected_rows}, {"rows", table.rows}};
}

std::string StudyTableCsv(const StudyTable& table) {
  const Json& factors = table.header.at("factors");
  const Json& metrics = table.header.at("metrics");
  std::string out = "run";
  for (const Json& f : factors) out += "," + CsvField(Header(f.at("name"), f.at("unit")));
  out += ",status,message";
  for (const Json& m : metrics) out += "," + CsvField(Header(m.at("id"), m.at("unit")));
  out += ",wall_time_s\n";
  for (const Json& row : table.rows) {
    out += std::to_string(row.at("run").get<std::size_t>());
    for (const Json& f : factors)
      out += "," + CsvField(InputText(row.at("inputs").at(f.at("name").get<std::string>()), f.at("unit")));
    out += "," + CsvField(row.at("status")) + "," + CsvField(row.at("message"));
    for (const Json& m : metrics) {
      const Json& v = row.at("metrics").at(m.at("id").get<std::string>());
      out += "," + (v.is_null() ? std::string() : Exact(v.get<double>()));
    }
    out += "," + FormatNumber(row.at("wall_time_s").get<double>(), 4) + "\n";
  }
  return out;
}

Json StudySummaryJson(const StudyTable& table) {
  Json by_status = Json::object(), failures = Json::array(), metrics = Json::object();
  for (const Json& row : table.rows) {
    const std::string status = row.at("status");
    by_status[status] = by_status.value(status, 0) + 1;
    if (status == "failed") failures.push_back({{"run", row.at("run")}, {"message", row.at("message")}});
  }
  for (const Json& m : table.header.at("metrics")) {
    const std::string id = m.at("id");
    std::vector<double> values;
    for (const Json& row : table.rows)
      if (const Json& v = row.at("metrics").at(id); !v.is_null()) values.push_back(v.get<double>());
    if (values.empty()) {
      metrics[id] = {{"count", 0}, {"unit", m.at("unit")}};
      continue;
    }
    const MetricStatistics s = StatisticsOf(values);
    metrics[id] = {{"name", m.at("name")}, {"unit", m.at("unit")}, {"count", s.count}, {"mean", s.mean},
                   {"std", s.std}, {"min", s.min}, {"p5", s.p5}, {"p50", s.p50}, {"p95", s.p95}, {"max", s.max}};
  }
  Json summary = {{"study", table.header.at("study")}, {"runs", table.rows.size()}, {"by_status", by_status},
                  {"failures", failures}, {"metrics", metrics}};
  summary["inputs"] = {{"program", std::string("skidflow ") + ProgramVersion()}, {"file", table.header.value("file", "")},
                       {"hash", table.header.at("hash")}, {"file_hashes", table.header.value("file_hashes", Json::object())}};
  const std::string objective = table.header.at("objective").at("metric");
  const bool higher = table.header.at("objective").at("better") == "higher";
  const Json* best = nullptr;
  const Json* worst = nullptr;
  for (const Json& row : table.rows) {
    if (objective.empty() || row.at("metrics").at(objective).is_null()) continue;
    const double v = row.at("metrics").at(objective).get<double>();
    auto better = [&](const Json* than) {
      const double w = than->at("metrics").at(objective).get<double>();
      return higher ? v > w : v < w;
    };
    if (best == nullptr || better(best)) best = &row;
    if (worst == nullptr || !better(worst)) worst = &row;
  }
  if (best != nullptr) {
    auto pick = [&](const Json* row) {
      return Json{{"run", row->at("run")}, {"inputs", row->at("inputs")}, {objective, row->at("metrics").at(objective)}};
    };
    summary["objective"] = table.header.at("objective");
    summary["best"] = pick(best);
    summary["worst"] = pick(worst);
  }
  return summary;
}

std::string StudySummaryText(const Json& summary) {
  std::string out = "study " + summary.at("study").get<std::string>() + ": " +
                    std::to_string(summary.at("runs").get<std::size_t>()) + " runs (";
  bool first = true;
  for (auto it = summary.at("by_status").begin(); it != summary.at("by_status").end(); ++it) {
    out += (first ? "" : ", ") + std::to_string(it.value().get<int>()) + " " + it.key();
    first = false;
  }
  out += ")\n";
  for (auto it = summary.at("metrics").begin(); it != summary.at("metrics").end(); ++it) {
    const Json& m = it.value();
    if (m.at("count").get<std::size_t>() == 0) continue;
    out += "  " + it.key() + " [" + m.at("unit").get<std::string>() + "]: mean " + FormatNumber(m.at("mean")) +
           ", std " + FormatNumber(m.at("std")) + ", p5 " + FormatNumber(m.at("p5")) + ", p50 " +
           FormatNumber(m.at("p50")) + ", p95 " + FormatNumber(m.at("p95")) + "\n";
  }
  if (summary.contains("best")) {
    const std::string id = summary.at("objective").at("metric");
    out += "  best run " + std::to_string(summary.at("best").at("run").get<std::size_t>()) + " (" + id + " " +
           FormatNumber(summary.at("best").at(id)) + "), worst run " +
           std::to_string(summary.at("worst").at("run").get<std::size_t>()) + " (" + id + " " +
           FormatNumber(summary.at("worst").at(id)) + ")\n";
  }
  for (const Json& f : summary.at("failures")) {
    out += "  run " + std::to_string(f.at("run").get<std::size_t>()) + " failed: " + f.at("message").get<std::string>() + "\n";
  }
  return out;
}

void SortRows(StudyTable& table, const std::string& where) {
  std::stable_sort(table.rows.begin(), table.rows.end(),
                   [](const Json& a, const Json& b) { return a.at("run").get<std::size_t>() < b.at("run").get<std::size_t>(); });
  for (std::size_t i = 1; i < table.rows.size(); ++i)
    if (table.rows[i].at("run") == table.rows[i - 1].at("run"))
      throw InputError({Problem{Location{where, "", "", ""},
                                "run " + table.rows[i].at("run").dump() + " is there twice"}});
}

StudyTable ReadStudyTable(const std::string& path) {
  const Json json = LoadJsonFile(path);
  StudyTable t;
  try {
    t.header = json.at("header");
    for (const char* key : {"study", "hash", "runs", "factors", "metrics", "objective", "shard"}) (void)t.header.at(key);
    for (const Json& row : json.at("rows")) {
      for (const char* key : {"run", "inputs", "status", "message", "metrics", "wall_time_s"}) (void)row.at(key);
      t.rows.push_back(row);
    }
  } catch (const Json::exception& e) {
    throw InputError({Problem{Location{path, "", "", ""}, std::string("not a study table: ") + e.what()}});
  }
  SortRows(t, path);
  return t;
}

}  // namespace skidflow
