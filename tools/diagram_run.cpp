// diagram_run: runs a case and writes what it recorded.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

#include "engine/spec/case.h"
#include "engine/model/linker.h"
#include "engine/report/output_files.h"
#include "engine/run/run_limits.h"
#include "engine/run/simulation.h"
#include "engine/solvers/registry.h"
#include "engine/report/summary.h"

using namespace skidflow;

namespace {

// Hardening (issue 23): --max-wall. A watchdog thread ends the process with an error once the
// time is up, unless the run is already writing its outputs (it holds g_finishing), so that
// no output is ever left half-written: they are written only after the run.
std::mutex g_finishing;

void StartWallClockLimit(double seconds) {
  std::thread([seconds] {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::lock_guard<std::mutex> finishing(g_finishing);
    std::fprintf(stderr, "diagram_run: --max-wall %s: the run took longer than %s s of wall-clock "
                 "time and was stopped; no output was written\n",
                 FormatNumber(seconds).c_str(), FormatNumber(seconds).c_str());
    std::fflush(stderr);
    std::_Exit(1);
  }).detach();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Runs a skidflow case (cases/*.json): links its module diagrams, integrates to the end "
      "time or the stop condition, writes the recorded signals as CSV and prints a summary.\n"
      "Exit status 0 on success; on any error, a message on stderr, exit status 1 (2 for bad "
      "command-line use), and no output file is left half-written."};
  std::string case_path, out_path, summary_path, solver, evaluation, linear_solver, rtol_relative_to;
  std::vector<std::string> sets;
  double dt = 0.0, t_end = 0.0, interval = -1.0, rtol = 0.0, atol = 0.0, max_step = -1.0;
  app.add_option("case", case_path, "the case JSON file")->required();
  app.add_option("--set", sets,
                 "override a parameter: NAME=VALUE in its declared unit, or NAME=VALUE UNIT; NAME "
                 "is instance.PARAM, or PARAM where one instance has it (repeatable)");
  app.add_option("--out", out_path, "write the recorded signals to this CSV file");
  app.add_option("--summary", summary_path, "write the summary as JSON to this file");
  app.add_option("--solver", solver, "override the case's solver: rk4, dopri5 or cvode (stiff BDF)");
  app.add_option("--dt", dt, "override the step (rk4) or first step (dopri5), s");
  app.add_option("--t-end", t_end, "override the end time, s");
  app.add_option("--evaluation", evaluation,
                 "override the case's evaluation: interpreted (block by block) or native (compiled "
                 "by the system's C++ compiler, cached; the same numbers, faster)");
  app.add_option("--rtol", rtol, "override the relative tolerance (dopri5, cvode)");
  app.add_option("--atol", atol, "override the absolute tolerance, internal units (dopri5, cvode)");
  app.add_option("--linear-solver", linear_solver,
                 "override the case's factorization of cvode's Newton matrix: auto, small_lu "
                 "(this project's, for small sparse systems) or klu (SuiteSparse)");
  app.add_option("--rtol-relative-to", rtol_relative_to,
                 "override what cvode's rtol is relative to, per state: largest (its largest magnitude "
                 "so far) or current (its magnitude now)");
  app.add_option("--max-step", max_step, "override the largest step, s (0: unlimited)");
  app.add_option("--interval", interval, "override the recording interval, s (0: every step)");
  // Hardening (issue 23): limits on a run's wall-clock time and recording size.
  double max_wall = 0.0, max_recorded_values = kMaxRecordedValues;
  app.add_option("--max-wall", max_wall,
                 "stop the run with an error (and no output) after this many seconds of wall-clock time");
  app.add_option("--max-recorded-values", max_recorded_values,
                 "refuse a run whose recording would hold more values (rows times columns) than this")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    // Hardening (issue 23): the outputs are checked before the run and written together after it.
    if (app.count("--out") > 0 && out_path.empty())
      throw InputError({Problem{Location{"--out \"\"", "", "", ""}, "the path is empty"}});
    if (app.count("--summary") > 0 && summary_path.empty())
      throw InputError({Problem{Location{"--summary \"\"", "", "", ""}, "the path is empty"}});
    std::vector<std::pair<std::string, std::string>> outputs;
    if (!out_path.empty()) outputs.emplace_back("--out", out_path);
    if (!summary_path.empty()) outputs.emplace_back("--summary", summary_path);
    CheckOutputPaths(outputs, {case_path});
    if (!(max_wall >= 0.0))
      throw InputError({Problem{Location{"--max-wall " + FormatNumber(max_wall), "", "", ""},
                                "expected a positive number of seconds"}});
    if (!(max_recorded_values > 0.0))
      throw InputError({Problem{Location{"--max-recorded-values " + FormatNumber(max_recorded_values), "", "", ""},
                                "expected a positive number"}});
    if (max_wall > 0.0) StartWallClockLimit(max_wall);
    Case c = LoadCase(case_path);
    if (!solver.empty()) {
      if (solver != "rk4" && solver != "dopri5" && solver != "cvode")
        throw InputError({Problem{Location{"--solver", "", "", ""}, "expected rk4, dopri5 or cvode, got " + solver}});
      c.run.solver = solver;
    }
    if (!evaluation.empty()) {
      if (evaluation != "interpreted" && evaluation != "native")
        throw InputError({Problem{Location{"--evaluation", "", "", ""},
                                  "expected interpreted or native, got " + evaluation}});
      c.run.evaluation = evaluation;
    }
    if (!linear_solver.empty()) {
      if (!IsLinearSolverName(linear_solver))
        throw InputError({Problem{Location{"--linear-solver", "", "", ""},
                                  "expected auto, small_lu or klu, got " + linear_solver}});
      c.run.linear_solver = linear_solver;
    }
    if (!rtol_relative_to.empty()) {
      if (!IsRtolReferenceName(rtol_relative_to))
        throw InputError({Problem{Location{"--rtol-relative-to", "", "", ""},
                                  "expected largest or current, got " + rtol_relative_to}});
      c.run.rtol_relative_to = rtol_relative_to;
    }
    if (dt < 0.0 || t_end < 0.0 || rtol < 0.0 || atol < 0.0)
      throw InputError({Problem{Location{"command line", "", "", ""},
                                "--dt, --t-end, --rtol and --atol must be positive"}});
    if (rtol > 0.0) c.run.rtol = rtol;
    if (atol > 0.0) c.run.atol = atol;
    if (max_step >= 0.0) c.run.max_step = max_step;
    if (interval >= 0.0) c.record.interval = interval;
    if (dt > 0.0) c.run.dt = dt;
    if (t_end > 0.0) c.run.t_end = t_end;
    if (c.run.solver == "rk4" && !(c.run.dt > 0.0))
      throw InputError({Problem{Location{case_path, "/run/dt", "", ""}, "the rk4 solver needs a step dt (or --dt)"}});
    LinkOptions options;
    for (const std::string& s : sets) options.overrides.push_back(ParseSetArgument(s));
    Model model = Link(c, options);
    std::string unchecked = UncheckedBlocksText(model);
    if (!unchecked.empty()) std::cout << unchecked;
    Simulation simulation(model, c.run, c.record, c.metrics);
    if (std::string problem = RecordingSizeProblem(c.run, c.record, simulation.recorded_columns(),
                                                   max_recorded_values);
        !problem.empty())
      throw InputError({Problem{c.record.where, problem}});
    RunResult result = simulation.Run();
    Json summary = RunSummaryJson(model, c, result);
    g_finishing.lock();  // held until the process exits: the wall-clock limit no longer fires
    OutputFiles files;
    if (!out_path.empty()) files.Add(out_path, RecordingToCsv(result.recording));
    if (!summary_path.empty()) files.Add(summary_path, summary.dump(2) + "\n");
    files.Commit();
    std::cout << RunSummaryText(summary);
    if (!out_path.empty()) std::cout << "  recorded " << result.recording.rows.size() << " rows to " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "diagram_run: " << e.what() << "\n";
    return 1;
  }
}
