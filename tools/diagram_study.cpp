// diagram_study: runs a study (studies/*.json): a case over grids of factors or Monte Carlo
// samples, on the machine's cores, and writes one table of the runs and its summary.
// Built a second time as diagram_study_mpi (SKIDFLOW_MPI) to spread the runs over the ranks
// of `mpirun -n N`, the table gathered on rank 0.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#ifdef SKIDFLOW_MPI
#include <mpi.h>

#include "tools/study_mpi.h"
#endif

#include "engine/core/error.h"
#include "engine/report/output_files.h"
#include "engine/report/study_journal.h"
#include "engine/report/study_table.h"
#include "engine/study/study.h"

using namespace skidflow;
namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};

// Ctrl-C: no more runs start; those going finish and every row is kept. A second Ctrl-C
// ends the process at once (the journal still holds every finished row).
extern "C" void OnInterrupt(int) {
  if (g_stop.exchange(true)) std::_Exit(130);
}

InputError ArgumentError(const std::string& argument, const std::string& message) {
  return InputError({Problem{Location{argument, "", "", ""}, message}});
}

// "i/N", 1 <= i <= N.
std::pair<int, int> ParseShard(const std::string& text) {
  int i = 0, n = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &rest) != 2 || n < 1 || i < 1 || i > n)
    throw ArgumentError("--shard " + text, "expected i/N with 1 <= i <= N (the shard's number, and how many)");
  return {i, n};
}

// Runs done of the total, rate, ETA and failures on stderr, at most every 2 s (and at the end).
// Rows come from the workers and, under MPI, from rank 0's dealer thread: one at a time.
struct Progress {
  std::size_t total = 0, done = 0, failed = 0;
  bool quiet = false;
  std::mutex mutex;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last = start;

  void Add(std::size_t rows, std::size_t failures) {
    std::lock_guard<std::mutex> lock(mutex);
    done += rows;
    failed += failures;
    const auto now = std::chrono::steady_clock::now();
    if (quiet || (done < total && now - last < std::chrono::seconds(2))) return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0 && total > done ? static_cast<double>(total - done) / rate : 0.0;
    std::fprintf(stderr, "study: %zu/%zu runs, %.3g runs/s, ETA %.0f s, %zu failed\n", done, total, rate, eta, failed);
  }
};

void WriteOutputs(const std::string& dir, const StudyTable& table, std::size_t expected, bool quiet) {
  const Json summary = StudySummaryJson(table);
  OutputFiles files;
  files.Add((fs::path(dir) / "table.json").string(), StudyTableJson(table, expected).dump(1) + "\n");
  files.Add((fs::path(dir) / "table.csv").string(), StudyTableCsv(table));
  files.Add((fs::path(dir) / "summary.json").string(), summary.dump(1) + "\n");
  files.Commit();
  if (!quiet) std::cout << StudySummaryText(summary) << "  table: " << (fs::path(dir) / "table.csv").string() << "\n";
}

// Merges the tables of a study's shards into the whole study's table.
int Merge(const std::vector<std::string>& dirs, const std::string& out, bool quiet) {
  StudyTable merged;
  std::set<std::string> shards;
  for (const std::string& dir : dirs) {
    const std::string path = (fs::path(dir) / "table.json").string();
    StudyTable t = ReadStudyTable(path);
    Json header = t.header;
    const std::string shard = header.at("shard");
    header["shard"] = "";
    if (merged.header.is_null()) merged.header = header;
    if (header != merged.header)
      throw ArgumentError("--merge " + dir, "its table is of another study than " + dirs[0] + "'s (" +
                                               header.at("hash").get<std::string>() + " against " +
                                               merged.header.at("hash").get<std::string>() + ")");
    if (!shards.insert(shard).second) throw ArgumentError("--merge " + dir, "shard '" + shard + "' is given twice");
    merged.rows.insert(merged.rows.end(), t.rows.begin(), t.rows.end());
  }
  SortRows(merged, "--merge");
  const std::size_t runs = merged.header.at("runs");
  if (merged.rows.size() != runs)
    throw ArgumentError("--merge", "the tables hold " + std::to_string(merged.rows.size()) + " of the study's " +
                                       std::to_string(runs) + " runs: a shard is missing or unfinished");
  WriteOutputs(out, merged, runs, quiet);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int rank = 0, ranks = 1;
#ifdef SKIDFLOW_MPI
  // The ranks' worker threads call MPI one at a time (tools/study_mpi.h).
  int threading = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &threading);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (threading < MPI_THREAD_SERIALIZED) {
    if (rank == 0)
      std::fprintf(stderr, "diagram_study_mpi: this MPI gives thread level %d, below MPI_THREAD_SERIALIZED (%d), "
                           "which dealing runs to threads needs\n", threading, MPI_THREAD_SERIALIZED);
    MPI_Finalize();
    return 1;
  }
#endif
  CLI::App app{
      "Runs a study (studies/*.json): its case over a grid of factors (full factorial or one at a time) "
      "or Monte Carlo samples, in parallel, and writes in --out DIR the table of the runs (table.csv, "
      "table.json: a row per run with its inputs, every metric, the stop status and the wall time), its "
      "summary (summary.json) and the journal of finished rows (journal.jsonl), from which --resume continues "
      "an interrupted study.\nExit status 0 when the table is written (failed runs are rows); 1 on an error, "
      "2 for bad command-line use, 130 when interrupted (Ctrl-C: the rows so far are written)."};
  std::string study_path, out, shard_text;
  std::vector<std::string> merge;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  long max_runs = -1;
  bool resume = false, quiet = false;
  app.add_option("study", study_path, "the study JSON file");
  app.add_option("--out", out, "the folder for the table, the summary and the journal")->required();
  app.add_option("--jobs", jobs, "runs at once, on threads")->capture_default_str();
  app.add_option("--shard", shard_text,
                 "run only shard i of N (i/N: the runs numbered i-1, i-1+N, ...), for batch schedulers; "
                 "--merge joins the shards' tables");
  app.add_option("--merge", merge, "merge the tables in these folders (the shards of one study) into --out");
  app.add_option("--max-runs", max_runs, "start at most this many runs, then write the table (--resume continues)");
  app.add_flag("--resume", resume, "continue the study whose journal is in --out");
  app.add_flag("--quiet", quiet, "no progress on stderr, no summary on stdout");
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    status = app.exit(e) == 0 ? 0 : 2;
#ifdef SKIDFLOW_MPI
    MPI_Finalize();
#endif
    return status;
  }
  try {
    if (out.empty()) throw ArgumentError("--out \"\"", "the path is empty");
    if (!merge.empty()) {
      if (!study_path.empty()) throw ArgumentError(study_path, "--merge takes the shards' folders, not a study");
      fs::create_directories(out);
      status = rank == 0 ? Merge(merge, out, quiet) : 0;
    } else {
      if (study_path.empty()) throw ArgumentError("study", "a study file is required (or --merge)");
      if (jobs < 1) throw ArgumentError("--jobs " + std::to_string(jobs), "expected 1 or more");
      if (app.count("--max-runs") > 0 && max_runs < 0)
        throw ArgumentError("--max-runs " + std::to_string(max_runs), "expected 0 or more");
      std::pair<int, int> shard{1, 1};
      if (!shard_text.empty()) shard = ParseShard(shard_text);
      if (ranks > 1) {
        if (!shard_text.empty()) throw ArgumentError("--shard " + shard_text, "under mpirun the ranks are the shards");
        shard = {rank + 1, ranks};
      }
      const std::string shard_name = shard.second > 1 ? std::to_string(shard.first) + "/" + std::to_string(shard.second) : "";
      Study study(LoadStudy(study_path));
      if (!quiet && rank == 0)
        for (const std::string& note : study.notes()) std::fprintf(stderr, "note: %s\n", note.c_str());
      fs::create_directories(out);
      const Json header = StudyTableHeader(study, shard_name);
      const std::string journal_name =
          ranks > 1 ? "journal-" + std::to_string(shard.first) + "-of-" + std::to_string(shard.second) + ".jsonl"
                    : "journal.jsonl";
      StudyJournal journal((fs::path(out) / journal_name).string(), header, resume);
      std::set<std::size_t> done;
      for (const Json& row : journal.rows()) done.insert(row.at("run").get<std::size_t>());
      // Without MPI this process runs its shard's runs (all for one shard); under mpirun rank 0
      // deals every run not done to the ranks as they ask (tools/study_mpi.h).
      std::size_t expected = 0;  // the rows of a complete table
      std::vector<std::size_t> todo;
      for (const RunPoint& p : study.points()) {
        if (ranks == 1 && static_cast<int>(p.index % shard.second) != shard.first - 1) continue;
        ++expected;
        if (!done.count(p.index) && (max_runs < 0 || static_cast<long>(todo.size()) < max_runs)) todo.push_back(p.index);
      }
      StudyTable table{header, journal.rows()};
      Progress progress;
      progress.total = todo.size();
      progress.quiet = quiet;
      if (!quiet && !done.empty() && ranks == 1)
        std::fprintf(stderr, "study: resuming with %zu of %zu runs done\n", done.size(), expected);
      std::signal(SIGINT, OnInterrupt);
      std::signal(SIGTERM, OnInterrupt);
      std::string write_error;
      auto record = [&](const StudyRow& row) {
        const Json json = StudyRowJson(study, row);
        try {
          journal.Append(json);
        } catch (const std::exception& e) {
          write_error = e.what();
          g_stop = true;
        }
        table.rows.push_back(json);
        progress.Add(1, row.status == "failed");
      };
#ifdef SKIDFLOW_MPI
      if (ranks > 1) {
        MpiRunDealer dealer(study.points().size(), done, max_runs, g_stop,
                            [&](std::size_t n, std::size_t failed) { progress.Add(n, failed); });
        progress.total = dealer.dealt_total();  // every rank's runs: rank 0 shows the study's progress
        progress.quiet = quiet || rank != 0;
        if (!progress.quiet && dealer.dealt_total() < study.points().size())
          std::fprintf(stderr, "study: resuming with %zu of %zu runs left\n", dealer.dealt_total(), study.points().size());
        study.RunAll([&] { return dealer.Next(); }, jobs, [&](const StudyRow& row) {
          record(row);
          dealer.Finished(row.status == "failed");
        }, g_stop);
        dealer.Close();
      } else
#endif
        study.RunAll(todo, jobs, record, g_stop);
      if (!write_error.empty()) throw std::runtime_error(write_error);
      SortRows(table, journal_name);
#ifdef SKIDFLOW_MPI
      if (ranks > 1) {
        // Every rank's rows to rank 0, as JSON text.
        const std::string text = Json(table.rows).dump();
        int length = static_cast<int>(text.size());
        std::vector<int> lengths(ranks), offsets(ranks);
        MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
        std::string all;
        if (rank == 0) {
          for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
          all.resize(static_cast<std::size_t>(offsets[ranks - 1] + lengths[ranks - 1]));
        }
        MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
        if (rank == 0) {
          table.header["shard"] = "";
          table.rows.clear();
          for (int r = 0; r < ranks; ++r)
            for (const Json& row : Json::parse(all.substr(offsets[r], lengths[r]))) table.rows.push_back(row);
          SortRows(table, "the ranks' rows");
        }
      }
#endif
      if (ranks > 1) expected = study.points().size();
      if (rank == 0) WriteOutputs(out, table, expected, quiet);
      if (g_stop) {
        if (rank == 0)
          std::fprintf(stderr, "study: interrupted after %zu of %zu runs; --resume continues it\n", table.rows.size(), expected);
        status = 130;
      } else if (table.rows.size() < expected && rank == 0 && !quiet) {
        std::fprintf(stderr, "study: %zu of %zu runs done (--max-runs); --resume continues it\n", table.rows.size(), expected);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "diagram_study: " << e.what() << "\n";
#ifdef SKIDFLOW_MPI
    if (ranks > 1) MPI_Abort(MPI_COMM_WORLD, 1);
#endif
    status = 1;
  }
#ifdef SKIDFLOW_MPI
  MPI_Finalize();
#endif
  return status;
}
