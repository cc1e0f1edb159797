#include "engine/report/case_run.h"

#include "engine/report/summary.h"

namespace skidflow {

CaseRun RunCase(const Model& model, const Case& the_case, double max_recorded_values, RunMonitor* monitor,
                double max_mode_rate, double max_fixed_steps) {
  Simulation simulation(model, the_case.run, the_case.record, the_case.metrics);
  if (std::string problem = FixedStepWorkProblem(the_case.run, max_fixed_steps); !problem.empty())
    throw InputError({Problem{Location{the_case.path, "/run", "", ""}, problem}});
  simulation.set_monitor(monitor);
  simulation.set_max_mode_rate(max_mode_rate);
  if (std::string problem = RecordingSizeProblem(the_case.run, the_case.record, simulation.recorded_columns(),
                                                 max_recorded_values);
      !problem.empty())
    throw InputError({Problem{the_case.record.where, problem}});
  CaseRun run;
  run.result = simulation.Run();
  run.summary = RunSummaryJson(model, the_case, run.result);
  return run;
}

}  // namespace skidflow
