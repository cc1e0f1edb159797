// The command-line tools, as a user runs them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/test_support.h"

using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
const std::string kRun = SKIDFLOW_DIAGRAM_RUN;
const std::string kDot = SKIDFLOW_DIAGRAM_DOT;
const std::string kExample = SourcePath("cases/examples/spring_mass_damper.json");
}  // namespace

TEST_CASE("diagram_run runs the example case and writes CSV and a summary", "[cli]") {
  std::string csv = WriteTemp("out.csv", ""), summary = WriteTemp("summary.json", "");
  CommandResult r = RunCommand(kRun + " " + kExample + " --out " + csv + " --summary " + summary);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("steps") && Contains("rejected") && Contains("derivative evaluations") &&
                        Contains("wall time") && Contains("X = "));
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header == "t [s],F [lbf],X [in],XD [in/s],mass.XDD [in/s^2]");
  std::ifstream s(summary);
  skidflow::Json j = skidflow::Json::parse(s);
  CHECK(j.at("t_final_s").get<double>() == 0.05);
  CHECK(j.at("final_values").contains("X"));
}

TEST_CASE("diagram_run --help documents the options", "[cli]") {
  CommandResult r = RunCommand(kRun + " --help");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("--set") && Contains("--out") && Contains("--summary") && Contains("--solver") &&
                        Contains("--dt") && Contains("--t-end") && Contains("--evaluation") &&
                        Contains("--rtol") && Contains("--atol") && Contains("--max-step") &&
                        Contains("--linear-solver") && Contains("--rtol-relative-to"));
}

TEST_CASE("diagram_run fails cleanly and leaves no half-written output", "[cli][bad-input]") {
  std::string folder = std::filesystem::path(WriteTemp("x", "")).parent_path().string();
  std::string csv = folder + "/never.csv";
  CommandResult r = RunCommand(kRun + " " + kExample + " --set mass.C=-1e99 --set mass.Q=1 --out " + csv);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, StartsWith("diagram_run: ") && Contains("has no parameter 'Q'"));
  CHECK_FALSE(std::filesystem::exists(csv));
  CHECK_FALSE(std::filesystem::exists(csv + ".partial"));
  CommandResult missing = RunCommand(kRun + " /nonexistent/case.json");
  CHECK(missing.status == 1);
  CHECK_THAT(missing.err, Contains("/nonexistent/case.json: cannot open the file"));
  CommandResult bad_solver = RunCommand(kRun + " " + kExample + " --solver euler");
  CHECK(bad_solver.status == 1);
  CHECK_THAT(bad_solver.err, Contains("expected rk4, dopri5 or cvode, got euler"));
  CommandResult bad_evaluation = RunCommand(kRun + " " + kExample + " --evaluation compiled");
  CHECK(bad_evaluation.status == 1);
  CHECK_THAT(bad_evaluation.err, Contains("--evaluation") && Contains("expected interpreted or native, got compiled"));
  CommandResult bad_linear_solver = RunCommand(kRun + " " + kExample + " --linear-solver lapack");
  CHECK(bad_linear_solver.status == 1);
  CHECK_THAT(bad_linear_solver.err, Contains("--linear-solver") && Contains("expected auto, small_lu or klu, got lapack"));
  CommandResult bad_reference = RunCommand(kRun + " " + kExample + " --rtol-relative-to peak");
  CHECK(bad_reference.status == 1);
  CHECK_THAT(bad_reference.err, Contains("--rtol-relative-to") && Contains("expected largest or current, got peak"));
  CommandResult bad_tolerance = RunCommand(kRun + " " + kExample + " --rtol -1");
  CHECK(bad_tolerance.status == 1);
  CHECK_THAT(bad_tolerance.err, Contains("--rtol"));
  CommandResult no_case = RunCommand(kRun);
  CHECK(no_case.status == 2);
}

TEST_CASE("diagram_run's options override the case", "[cli]") {
  // With rk4 at a 1e-5 s step to 0.02 s: the summary says rk4 and 2000 steps.
  std::string summary = WriteTemp("summary.json", "");
  CommandResult r = RunCommand(kRun + " " + kExample + " --solver rk4 --dt 1e-5 --t-end 0.02 --summary " + summary);
  REQUIRE(r.status == 0);
  std::ifstream s(summary);
  skidflow::Json j = skidflow::Json::parse(s);
  CHECK(j.at("solver") == "rk4");
  CHECK(j.at("steps").get<long>() == 2000);
  CHECK(j.at("t_final_s").get<double>() == 0.02);
}

TEST_CASE("diagram_run --evaluation native gives the interpreted run's numbers", "[cli][native]") {
  // The native code computes what the blocks compute (tests/run/native_test.cpp), so the
  // two summaries agree in every final value and in the step count.
  std::string a = WriteTemp("interpreted.json", ""), b = WriteTemp("native.json", "");
  REQUIRE(RunCommand(kRun + " " + kExample + " --evaluation interpreted --summary " + a).status == 0);
  CommandResult r = RunCommand(kRun + " " + kExample + " --evaluation native --summary " + b);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("evaluation native"));
  std::ifstream sa(a), sb(b);
  skidflow::Json ja = skidflow::Json::parse(sa), jb = skidflow::Json::parse(sb);
  CHECK(jb.at("evaluation").get<std::string>().rfind("native", 0) == 0);
  CHECK(ja.at("steps") == jb.at("steps"));
  CHECK(ja.at("final_values") == jb.at("final_values"));
}

TEST_CASE("diagram_run --linear-solver: KLU and the small LU give the same stop", "[cli][lu]") {
  // Both factor the same Newton matrices exactly but for rounding, so the runs may part by
  // rounding only: final values agree far inside the tolerance (rtol 1e-6). The hydraulics
  // step under cvode (the case itself uses dopri5, which has no Newton matrix).
  std::string a = WriteTemp("small_lu.json", ""), b = WriteTemp("klu.json", "");
  const std::string c = SourcePath("cases/hydraulics_step.json") + " --solver cvode";
  REQUIRE(RunCommand(kRun + " " + c + " --linear-solver small_lu --summary " + a).status == 0);
  REQUIRE(RunCommand(kRun + " " + c + " --linear-solver klu --summary " + b).status == 0);
  std::ifstream sa(a), sb(b);
  skidflow::Json ja = skidflow::Json::parse(sa), jb = skidflow::Json::parse(sb);
  REQUIRE(ja.at("solver") == "cvode");
  for (const auto& [name, value] : ja.at("final_values").items()) {
    INFO(name);
    const double x = value.at("value").get<double>(), y = jb.at("final_values").at(name).at("value").get<double>();
    CHECK(std::abs(x - y) <= 1e-6 * std::max(1.0, std::abs(y)));
  }
}

TEST_CASE("diagram_dot draws a case in the flow-diagram style", "[cli]") {
  CommandResult r = RunCommand(kDot + " " + kExample);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, StartsWith("digraph skidflow {"));
  CHECK_THAT(r.out, Contains("subgraph cluster_0") && Contains("subgraph cluster_1") && Contains("style=dashed"));
  CHECK_THAT(r.out, Contains("shape=triangle") && Contains("shape=box"));
  CHECK_THAT(r.out, Contains("XDD = (F - C*X - D*XD)/M"));
  // A diagram alone draws too: its inputs are open.
  CommandResult d = RunCommand(kDot + " " + SourcePath("diagrams/examples/spring_mass_damper.json"));
  CHECK(d.status == 0);
  CHECK_THAT(d.out, Contains("\"in::F\""));
}

TEST_CASE("diagram_dot draws a case that extends another, and a composite alone", "[cli][composite]") {
  CommandResult derived = RunCommand(kDot + " " + SourcePath("cases/f111/on_off_mechanical.json"));
  REQUIRE(derived.status == 0);
  CHECK_THAT(derived.out, Contains("on-off mechanical antiskid"));  // the derived case's title
  std::string composite = WriteTemp("channel.json", R"({"name": "channel", "title": "t", "source": "test",
    "modules": [{"instance": "line", "diagram": ")" + SourcePath("diagrams/hydraulics/line_option_c.json") + R"("},
                {"instance": "brake", "diagram": ")" + SourcePath("diagrams/brake.json") + R"("}]})");
  CommandResult alone = RunCommand(kDot + " " + composite);
  REQUIRE(alone.status == 0);
  CHECK_THAT(alone.out, Contains("subgraph cluster_1") && Contains("label=\"line: ") && Contains("label=\"brake: "));
}

TEST_CASE("diagram_dot renders SVG when graphviz is installed", "[cli]") {
  if (RunCommand("command -v dot").status != 0) {
    WARN("graphviz's dot is not installed; SVG rendering not tested");
    return;
  }
  std::string svg = WriteTemp("d.svg", "");
  CommandResult r = RunCommand(kDot + " " + kExample + " -o " + svg);
  REQUIRE(r.status == 0);
  std::ifstream in(svg);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(content, Contains("<svg"));
}

TEST_CASE("the spin-up case runs and plot_mu_slip.py draws its mu-slip curve", "[cli][flywheel]") {
  std::string csv = WriteTemp("spinup.csv", ""), png = WriteTemp("spinup.png", "");
  CommandResult run = RunCommand(kRun + " " + SourcePath("cases/flywheel_spinup.json") + " --out " + csv);
  REQUIRE(run.status == 0);
  if (RunCommand("/usr/bin/python3 -c 'import matplotlib'").status != 0) {
    WARN("python3-matplotlib is not installed; the plot is not drawn");
    return;
  }
  CommandResult plot = RunCommand(SourcePath("tools/plot_mu_slip.py") + " " + csv + " " + png);
  CHECK(plot.status == 0);
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  CHECK(std::string(magic + 1, 3) == "PNG");
}

TEST_CASE("the README's main job runs and plot_strip_chart.py draws its strip chart", "[cli][f111]") {
  // The first 2 s of the default F-111 case, to keep the test short.
  std::string csv = WriteTemp("f111.csv", ""), summary = WriteTemp("f111.json", "");
  std::string png = WriteTemp("f111.png", ""), svg = WriteTemp("f111.svg", "");
  CommandResult run = RunCommand(kRun + " " + SourcePath("cases/f111/modulated.json") + " --t-end 2 --out " + csv +
                                 " --summary " + summary);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Contains("stopping distance = ") && Contains("antiskid efficiency") && Contains("energy balance residual"));
  if (RunCommand("/usr/bin/python3 -c 'import matplotlib'").status != 0) {
    WARN("python3-matplotlib is not installed; the strip chart is not drawn");
    return;
  }
  CommandResult plot = RunCommand(SourcePath("tools/plot_strip_chart.py") + " " + csv + " " + png + " " + svg);
  CHECK(plot.status == 0);
  std::ifstream in(svg);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(content, Contains("<svg"));
}
