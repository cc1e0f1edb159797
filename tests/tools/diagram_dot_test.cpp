// diagram_dot, as a user runs it: the module view of a case, the equation view of a diagram,
// rendering by graphviz, and the output formats it refuses.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/test_support.h"

using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
const std::string kDot = SKIDFLOW_DIAGRAM_DOT;
const std::string kExample = SourcePath("cases/examples/spring_mass_damper.json");

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool HaveGraphviz() { return RunCommand("command -v dot").status == 0; }
}  // namespace

TEST_CASE("diagram_dot draws a case's equations in the flow-diagram style on request", "[cli][dot]") {
  CommandResult r = RunCommand(kDot + " " + kExample + " --view equations");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, StartsWith("digraph skidflow {"));
  CHECK_THAT(r.out, Contains("subgraph cluster_0") && Contains("subgraph cluster_1") && Contains("style=dashed"));
  CHECK_THAT(r.out, Contains("shape=triangle") && Contains("shape=box"));
  CHECK_THAT(r.out, Contains("XDD = (F - C*X - D*XD)/M"));
  // A diagram alone draws its equations by default: its inputs are open.
  CommandResult d = RunCommand(kDot + " " + SourcePath("diagrams/examples/spring_mass_damper.json"));
  CHECK(d.status == 0);
  CHECK_THAT(d.out, StartsWith("digraph skidflow {") && Contains("\"in::F\""));
}

TEST_CASE("diagram_dot draws a case as its modules by default, one box per instance", "[cli][dot]") {
  // The F-111 flywheel total system (the report's Figure 64): its instances, and the brake
  // pressure PB going from the hydraulics to the brake, with its unit.
  CommandResult r = RunCommand(kDot + " " + SourcePath("cases/f111/modulated.json"));
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, StartsWith("digraph skidflow_modules {"));
  CHECK_THAT(r.out, !Contains("subgraph cluster") && !Contains("shape=triangle"));
  CHECK_THAT(r.out, Contains("label=\"brake\\n") && Contains("label=\"ctl\\n") &&
                        Contains("label=\"PB [psi]\""));
  // Far smaller than the equation view, which draws every block.
  CommandResult equations = RunCommand(kDot + " " + SourcePath("cases/f111/modulated.json") + " --view equations");
  REQUIRE(equations.status == 0);
  CHECK(r.out.size() * 4 < equations.out.size());
}

TEST_CASE("diagram_dot renders SVG, PNG and PDF with graphviz", "[cli][dot]") {
  if (!HaveGraphviz()) {
    WARN("graphviz's dot is not installed; rendering not tested");
    return;
  }
  // Each format by its signature: SVG's tag, PNG's and PDF's magic bytes.
  const std::pair<const char*, std::string> formats[] = {
      {"d.svg", "<svg"}, {"d.png", "\x89PNG"}, {"d.pdf", "%PDF"}};
  for (const auto& [name, signature] : formats) {
    INFO(name);
    std::string out = WriteTemp(name, "");
    CommandResult r = RunCommand(kDot + " " + kExample + " -o " + out);
    REQUIRE(r.status == 0);
    std::string content = ReadBytes(out);
    CHECK_THAT(content, Contains(signature));
    CHECK_FALSE(std::filesystem::exists(out + ".partial"));
  }
}

TEST_CASE("diagram_dot refuses an output format it does not know, and writes nothing", "[cli][dot][bad-input]") {
  std::string folder = std::filesystem::path(WriteTemp("x", "")).parent_path().string();
  std::string jpeg = folder + "/never.jpeg";
  CommandResult r = RunCommand(kDot + " " + kExample + " -o " + jpeg);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("-o " + jpeg + ": unknown output format (known: .dot, .gv, .svg, .png, .pdf)"));
  CHECK_FALSE(std::filesystem::exists(jpeg));
  CommandResult view = RunCommand(kDot + " " + kExample + " --view blocks");
  CHECK(view.status == 2);
  CHECK_THAT(view.err, Contains("--view"));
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
