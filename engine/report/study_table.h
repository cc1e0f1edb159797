// A study's results as one table, a row per run (engine/study/study.h), in JSON and CSV, and
// its summary. The table's header names the study (the hash of its inputs), the columns and their
// units, so that tables of shards (or of MPI ranks) are merged, and a study resumed, from the
// tables alone.
//
//   row: {"run": 3, "inputs": {"airplane.VF0": {"value": 110, "unit": "kt"}, "runway.SURFACE": "wet"},
//         "status": "stopped", "message": "", "metrics": {"DIST": 3012.5, ...}, "wall_time_s": 0.9}
//   an input the run left at the case's value is null; a withheld or absent metric is null.
#pragma once

#include <string>
#include <vector>

#include "engine/core/json_file.h"
#include "engine/study/study.h"

namespace skidflow {

struct StudyTable {
  // study, title, file, hash (of every input file), file_hashes (each file's), design, runs,
  // factors, metrics, objective, shard
  Json header;
  std::vector<Json> rows;  // in run order
};

// The header of a study's table; `shard` "i/N" or "" for the whole study.
Json StudyTableHeader(const Study& study, const std::string& shard);
Json StudyRowJson(const Study& study, const StudyRow& row);

// {"header": ..., "complete": every run of the header's shard is there, "rows": [...]}.
Json StudyTableJson(const StudyTable& table, std::size_t expected_rows);
// "run,airplane.VF0 [kt],...,status,message,DIST [ft],...,wall_time_s"; each number in the
// shortest text that reads back as the same double.
std::string StudyTableCsv(const StudyTable& table);
// Per metric over the runs that have it: count, mean, std, min, p5, p50, p95, max (engine/
// study/statistics.h); the runs by status and the failures' messages; the best and the worst
// run by the objective; its inputs (the program's version, the header's hashes).
Json StudySummaryJson(const StudyTable& table);
std::string StudySummaryText(const Json& summary);

// Reads a table written by StudyTableJson. Throws InputError naming the file.
StudyTable ReadStudyTable(const std::string& path);
// Puts rows in run order; throws InputError if two have one run number.
void SortRows(StudyTable& table, const std::string& where);

}  // namespace skidflow
