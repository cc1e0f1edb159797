// CVODE's failures reported with SUNDIALS' own message, the time and the step
// (engine/solvers/cvode/cvode_stepper.cpp): its error handler keeps the message and every
// return value is checked.
#include <catch2/catch.hpp>
#include <vector>

#include "engine/core/error.h"
#include "engine/solvers/cvode/cvode_stepper.h"

using namespace skidflow;
using Catch::Matchers::Contains;

namespace {
// x' = -x.
class Decay : public OdeSystem {
 public:
  int size() const override { return 1; }
  void Derivative(double, const double* x, double* xdot) override { xdot[0] = -x[0]; }
};

std::string FailureOf(CvodeStepper& stepper, OdeSystem& system, double& t, std::vector<double>& x,
                      std::vector<double>& f, double t_limit, double* failed_at) {
  try {
    stepper.Step(system, t, x, f, t_limit);
  } catch (const SimulationError& e) {
    *failed_at = e.time();
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("cvode reports SUNDIALS' message for an integration it refuses to start", "[solver][cvode][bad-input]") {
  // SUNDIALS' cvode.c refuses a first output time within two unit roundoffs of the start
  // (CV_TOO_CLOSE, "tout too close to t0 to start integration."): from t = 1 to the next
  // double above 1 is one roundoff.
  Decay system;
  CvodeStepper stepper(StepperSettings{}, 1);
  double t = 1.0, failed_at = -1.0;
  std::vector<double> x{1.0}, f{-1.0};
  std::string what = FailureOf(stepper, system, t, x, f, 1.0 + 2.220446049250313e-16, &failed_at);
  CHECK_THAT(what, Contains("at t = 1 s: cvode: CVode returned CV_TOO_CLOSE at step h = "));
  CHECK_THAT(what, Contains("SUNDIALS: CVode: tout too close to t0 to start integration."));
  CHECK(failed_at == 1.0);
}

TEST_CASE("cvode reports SUNDIALS' message for a stop time behind it", "[solver][cvode][bad-input]") {
  // After one step from 0 toward 1 the solver is past 0, so a limit of 0 is behind it:
  // CVodeSetStopTime returns CV_ILL_INPUT ("The value tstop = %lg is behind current t = %lg in
  // the direction of integration.", SUNDIALS' cvode_io.c).
  Decay system;
  CvodeStepper stepper(StepperSettings{}, 1);
  double t = 0.0, failed_at = -1.0;
  std::vector<double> x{1.0}, f{-1.0};
  stepper.Step(system, t, x, f, 1.0);
  REQUIRE(t > 0.0);
  std::string what = FailureOf(stepper, system, t, x, f, 0.0, &failed_at);
  CHECK_THAT(what, Contains("cvode: CVodeSetStopTime returned CV_ILL_INPUT at step h = "));
  CHECK_THAT(what, Contains("SUNDIALS: CVodeSetStopTime: The value tstop = 0 is behind current t = "));
  CHECK(failed_at == t);
}

TEST_CASE("cvode's setup reports the settings SUNDIALS refuses, with its message", "[solver][cvode][bad-input]") {
  // A negative rtol under SUNDIALS' own weights: CVodeSStolerances returns CV_ILL_INPUT
  // ("reltol < 0 illegal.", cvode.c). The run options never pass one
  // (engine/spec/run_options.h); settings made in code may, and the setup is checked.
  Decay system;
  StepperSettings settings;
  settings.solver = "cvode";
  settings.rtol_relative_to = "current";
  settings.rtol = -1.0;
  CvodeStepper stepper(settings, 1);
  double t = 0.5, failed_at = -1.0;
  std::vector<double> x{1.0}, f{-1.0};
  std::string what = FailureOf(stepper, system, t, x, f, 1.0, &failed_at);
  CHECK_THAT(what, Contains("at t = 0.5 s: cvode: CVodeSStolerances returned CV_ILL_INPUT"));
  CHECK_THAT(what, Contains("SUNDIALS: CVodeSStolerances: reltol < 0 illegal."));
  CHECK(failed_at == 0.5);
}
