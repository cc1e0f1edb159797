// The solver registry's names (engine/solvers/registry.h): one list each, read by messages and
// by the factory.
#include <catch2/catch.hpp>

#include "engine/solvers/registry.h"

using namespace skidflow;
using Catch::Matchers::Contains;

TEST_CASE("each setting's names are listed once, as the README documents them", "[solver][registry]") {
  // README, "Diagrams and cases": rk4, dopri5 or cvode; interpreted or native; auto, small_lu,
  // klu; largest, current.
  CHECK(NameList(SolverNames()) == "rk4, dopri5 or cvode");
  CHECK(NameList(EvaluationNames()) == "interpreted or native");
  CHECK(NameList(LinearSolverNames()) == "auto, small_lu or klu");
  CHECK(NameList(RtolReferenceNames(), true) == R"("largest" or "current")");
  CHECK(IsNameIn(SolverNames(), "cvode"));
  CHECK_FALSE(IsNameIn(SolverNames(), "CVODE"));
}

TEST_CASE("the factory refuses a name not in its list, listing the list", "[solver][registry][bad-input]") {
  StepperSettings s;
  s.solver = "euler";
  CHECK_THROWS_WITH(MakeStepper(s, 1), Contains("unknown solver 'euler' (known: rk4, dopri5 or cvode)"));
  s = StepperSettings{};
  s.linear_solver = "lapack";
  CHECK_THROWS_WITH(MakeStepper(s, 1), Contains("unknown linear solver 'lapack' (known: auto, small_lu or klu)"));
  s = StepperSettings{};
  s.solver = "rk4";
  CHECK_THROWS_WITH(MakeStepper(s, 1), Contains("the rk4 solver needs a positive step dt"));
}
