// diagram_run: runs a case and writes what it recorded.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "engine/spec/loader.h"
#include "engine/model/linker.h"
#include "engine/report/output_files.h"
#include "engine/run/simulation.h"
#include "engine/solvers/registry.h"
#include "engine/report/summary.h"

using namespace skidflow;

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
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
    RunResult result = simulation.Run();
    Json summary = RunSummaryJson(model, c, result);
    if (!out_path.empty()) WriteFileAtomically(out_path, RecordingToCsv(result.recording));
    if (!summary_path.empty()) WriteFileAtomically(summary_path, summary.dump(2) + "\n");
    std::cout << RunSummaryText(summary);
    if (!out_path.empty()) std::cout << "  recorded " << result.recording.rows.size() << " rows to " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "diagram_run: " << e.what() << "\n";
    return 1;
  }
}
