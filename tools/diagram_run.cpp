// diagram_run: runs a case and writes what it recorded.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "engine/spec/case.h"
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
      "command-line use), and no output file is left half-written.\n"
      "The run options (--solver to --interval) override the case's run and record settings; "
      "each default is that of a case that leaves the setting out."};
  std::string case_path, out_path, summary_path;
  std::vector<std::string> sets;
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
    if (!out_path.empty()) WriteFileAtomically(out_path, RecordingToCsv(result.recording));
    if (!summary_path.empty()) WriteFileAtomically(summary_path, summary.dump(2) + "\n");
    std::string text = RunSummaryText(summary);
    text.insert(text.find('\n') + 1, "  " + SolverSettingsText(c.run) + "\n");
    std::cout << text;
    if (!out_path.empty()) std::cout << "  recorded " << result.recording.rows.size() << " rows to " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "diagram_run: " << e.what() << "\n";
    return 1;
  }
}
