// diagram_run: runs a case and writes what it recorded.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "engine/spec/loader.h"
#include "engine/model/linker.h"
#include "engine/report/output_files.h"
#include "engine/run/simulation.h"
#include "engine/report/summary.h"
#include "engine/spec/run_options.h"

using namespace skidflow;

int main(int argc, char** argv) {
  CLI::App app{
      "Runs a skidflow case (cases/*.json): links its module diagrams, integrates to the end "
      "time or the stop condition, writes the recorded signals as CSV and prints a summary.\n"
      "Exit status 0 on success; on any error, a message on stderr, exit status 1 (2 for bad "
      "command-line use), and no output file is left half-written; 3 when the case has a stop "
      "condition and the run reached its end time without meeting it (unless --allow-no-stop), "
      "its outputs written and its stop's metrics withheld.\n"
      "The run options (--solver to --interval) override the case's run and record settings; "
      "each default is that of a case that leaves the setting out."};
  std::string case_path, out_path, summary_path;
  std::vector<std::string> sets;
  bool allow_no_stop = false, check_tolerance = false;
  app.add_option("case", case_path, "the case JSON file")->required();
  app.add_option("--set", sets,
                 "override a parameter: NAME=VALUE in its declared unit, or NAME=VALUE UNIT; NAME "
                 "is instance.PARAM, or PARAM where one instance has it (repeatable)");
  app.add_option("--out", out_path, "write the recorded signals to this CSV file");
  app.add_option("--summary", summary_path, "write the summary as JSON to this file");
  // The run options, from their table: each flag overrides the case's value (the default is
  // that of a case without it), and its text is checked as the case's would be.
  std::vector<std::string> texts(RunOptions().size());
  std::vector<CLI::Option*> flags;
  for (std::size_t i = 0; i < RunOptions().size(); ++i)
    flags.push_back(app.add_option(FlagOf(RunOptions()[i]), texts[i], RunOptionHelp(RunOptions()[i]))
                        ->type_name(RunOptions()[i].check == OptionCheck::kName ? "NAME" : "NUMBER"));
  app.add_flag("--check-tolerance", check_tolerance,
               "run again at a tenth of rtol and atol and report every metric that moves by more than 0.1 %: "
               "a stop whose numbers depend on the tolerance has no single answer");
  app.add_flag("--allow-no-stop", allow_no_stop,
               "exit 0 when the run reaches its end time without meeting the case's stop condition");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    Case c = LoadCase(case_path);
    std::vector<CommandLineOption> given;
    for (std::size_t i = 0; i < flags.size(); ++i)
      if (flags[i]->count() > 0) given.push_back(CommandLineOption{&RunOptions()[i], texts[i]});
    for (const std::string& note : ApplyCommandLineOptions(given, c)) std::cout << "note: " << note << "\n";
    LinkOptions options;
    for (const std::string& s : sets) options.overrides.push_back(ParseSetArgument(s));
    Model model = Link(c, options);
    std::string unchecked = UncheckedBlocksText(model);
    if (!unchecked.empty()) std::cout << unchecked;
    Simulation simulation(model, c.run, c.record, c.metrics);
    RunResult result = simulation.Run();
    Json summary = RunSummaryJson(model, c, result);
    if (check_tolerance) {
      // The same case at a tenth of the tolerances: a metric moving by more than 0.1 % lies on
      // a path the tolerance chooses (the stop bifurcates), and is reported as a range.
      Case tight = c;
      tight.run.rtol /= 10;
      tight.run.atol /= 10;
      Model tight_model = Link(tight, options);
      RunResult tight_result = Simulation(tight_model, tight.run, tight.record, tight.metrics).Run();
      Json check = {{"rtol", {c.run.rtol, tight.run.rtol}}};
      Json moved = Json::object();
      bool sensitive = false;  // a stop's metric (stop_only: the distance, time, efficiency) moved
      for (std::size_t k = 0; k < result.metrics.size() && k < tight_result.metrics.size(); ++k) {
        const double a = result.metrics[k].value, b = tight_result.metrics[k].value;
        if (!(std::abs(a - b) > 1e-3 * std::max(std::abs(a), std::abs(b)))) continue;
        moved[result.metrics[k].id] = {a, b};
        sensitive = sensitive || result.metrics[k].stop_only;
      }
      check["moved"] = moved;
      check["path_sensitive"] = sensitive;
      summary["tolerance_check"] = check;
    }
    if (!out_path.empty()) WriteFileAtomically(out_path, RecordingToCsv(result.recording));
    if (!summary_path.empty()) WriteFileAtomically(summary_path, summary.dump(2) + "\n");
    std::string text = RunSummaryText(summary);
    text.insert(text.find('\n') + 1, "  " + SolverSettingsText(c.run) + "\n");
    std::cout << text;
    if (!out_path.empty()) std::cout << "  recorded " << result.recording.rows.size() << " rows to " << out_path << "\n";
    if (summary.contains("stopped") && !summary["stopped"].get<bool>() && !allow_no_stop) return 3;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "diagram_run: " << e.what() << "\n";
    return 1;
  }
}
