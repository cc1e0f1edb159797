// Every kind of bad input gives a clear message naming where it is, never a crash.
#include <catch2/catch.hpp>

#include "engine/spec/diagram.h"
#include "engine/core/error.h"
#include "engine/core/json_file.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;

namespace {
std::string LoadError(const std::string& text) {
  try {
    LoadDiagram(WriteTemp("bad.json", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const char* kOneBlock = R"({"id": "1", "type": "constant", "out": "A", "unit": "in", "value": 1})";
}  // namespace

TEST_CASE("malformed JSON is reported with its line and column", "[bad-input]") {
  std::string message = LoadError("{\n  \"name\": \"x\",\n  \"title\" \"y\"\n}");
  // The column is that of the token's last character, as nlohmann's parser counts it: the
  // string "y" that should have been a ':' ends at column 13.
  CHECK_THAT(message, Contains("bad.json: line 3, column 13: JSON syntax error") && Contains("expected ':'"));
  CHECK_THAT(LoadError("{\"name\": \"x\",}"), Contains("line 1, column 14"));
}

TEST_CASE("a key given twice is an error, not silently dropped", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(kOneBlock, R"("K": {"value": 1, "unit": "in", "source": "a"},
                                                     "K": {"value": 2, "unit": "in", "source": "b"})")),
             Contains("/parameters/K: key given twice"));
}

TEST_CASE("a missing file is named", "[bad-input]") {
  try {
    LoadDiagram("/nonexistent/brake.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("/nonexistent/brake.json: cannot open the file"));
  }
}

TEST_CASE("an unknown block type lists the known ones", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "2.1", "type": "integrater", "out": "A", "unit": "in", "in": "B"})")),
             Contains("/blocks/0/type: eq 2.1: unknown block type 'integrater' (known: constant, clock, function,"));
}

TEST_CASE("an unknown key is never ignored", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "1", "type": "constant", "out": "A", "unit": "in", "valeu": 1, "value": 1})")),
             Contains("/blocks/0/valeu: eq 1: unknown key 'valeu' (allowed here: id, type, eq, out, unit,"));
  CHECK_THAT(LoadError(R"({"name": "x", "title": "y", "source": "z", "blocks": [], "paramters": {}})"),
             Contains("/paramters: unknown key 'paramters'"));
}

TEST_CASE("a missing parameter is reported at the expression", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "1.7", "type": "function", "out": "FBR", "unit": "lbf", "expr": "FBR0 + CBR*XP"})",
                                     R"("FBR0": {"value": 1330, "unit": "lbf", "source": "1.16"})",
                                     R"({"name": "XP", "unit": "in"})")),
             Contains("/blocks/0/expr: eq 1.7: unknown name 'CBR' in 'FBR0 + CBR*XP': it is not a parameter, an "
                      "interface input or a block output of diagram t"));
  CHECK_THAT(LoadError(R"({"name": "x", "title": "y", "source": "z", "blocks": [],
                           "parameters": {"K": {"unit": "in", "source": "s"}}})"),
             Contains("/parameters/K: missing required key 'value'"));
}

TEST_CASE("two producers of one signal are both named", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "1", "type": "constant", "out": "A", "unit": "in", "value": 1},
                                        {"id": "2", "type": "constant", "out": "A", "unit": "in", "value": 2})")),
             Contains("/blocks/1: eq 2: signal 'A' has two producers: this block and ") && Contains("/blocks/0: eq 1"));
}

TEST_CASE("an input that nothing produces is reported", "[bad-input]") {
  std::string json = DiagramJson(R"({"id": "1", "type": "function", "out": "A", "unit": "in", "expr": "2*XP"})", "",
                                 R"({"name": "XP", "unit": "in"})");
  CHECK_THAT(LinkErrorOf(json, false), Contains("input 'XP' is produced by nothing"));
  CHECK(LinkErrorOf(json, true) == "");
}

TEST_CASE("a bad unit string is named at its pointer", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "1", "type": "constant", "out": "A", "unit": "lbf/inch", "value": 1})")),
             Contains("/blocks/0/unit: eq 1: bad unit 'lbf/inch' at position 5: unknown unit 'inch'"));
}

TEST_CASE("an expression syntax error gives the position in the expression", "[bad-input]") {
  CHECK_THAT(LinkErrorOf(DiagramJson(R"({"id": "1.9", "type": "function", "out": "A", "unit": "1", "expr": "2*(3 + 4"})")),
             Contains("/blocks/0/expr: eq 1.9: syntax error in '2*(3 + 4' at position 9: expected ')'"));
}

TEST_CASE("all problems are reported at once", "[bad-input]") {
  // Problems with a file's shape are reported together when it loads ...
  std::string shape = LoadError(R"({"name": "x", "title": "y", "blocks": [
      {"id": "1", "type": "constant", "out": "A", "unit": "furlong", "value": 1},
      {"type": "constant", "out": "B", "unit": "in", "value": 1}], "colour": "red"})");
  CHECK_THAT(shape, Contains("4 problems in the input") && Contains("missing required key 'source'") &&
                        Contains("unknown unit 'furlong'") && Contains("/blocks/1: missing required key 'id'") &&
                        Contains("unknown key 'colour'"));
  // ... and problems with what the names mean, together when the case links.
  std::string meaning = LinkErrorOf(DiagramJson(
      R"({"id": "2", "type": "function", "out": "B", "unit": "1", "expr": "2*"},
         {"id": "3", "type": "limiter", "out": "C", "unit": "in", "in": "Q", "lower": 0, "upper": 1},
         {"id": "4", "type": "function", "out": "D", "unit": "in", "expr": "C + 1"},
         {"id": "5", "type": "function", "out": "E", "unit": "in", "expr": "K*C"})"));
  CHECK_THAT(meaning, Contains("4 problems in the input") && Contains("syntax error in '2*'") &&
                          Contains("unknown signal 'Q'") && Contains("'C + 1' adds in to a dimensionless term") &&
                          Contains("unknown name 'K'"));
}

TEST_CASE("division by zero at run time names the block, the time and the values", "[bad-input][run]") {
  // V falls linearly through zero at t = 0.5 s; 1/V is infinite there. The step lands on
  // t = 0.5 exactly (0.1 s steps), so the run must stop with the block's name and values.
  std::string json = DiagramJson(R"(
    {"id": "c", "type": "clock", "out": "T", "unit": "s"},
    {"id": "1.10", "type": "function", "out": "V", "unit": "in/s", "expr": "(0.5[s] - T)*1[in/s^2]"},
    {"id": "1.11", "type": "function", "out": "K", "unit": "s/in", "expr": "1/V"},
    {"id": "i", "type": "integrator", "out": "X", "unit": "s^2/in", "in": "K"})");
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.1;
  run.t_end = 1.0;
  try {
    RunDiagramText(json, run);
    FAIL("the run did not stop");
  } catch (const SimulationError& e) {
    CHECK_THAT(e.what(), Contains("at t = 0.") && Contains("block 1.11 [function -> K]") &&
                             Contains("'1/V' divides by zero") && Contains("'V' = 0"));
  }
}

TEST_CASE("NaN at run time names the block and its inputs", "[bad-input][run]") {
  std::string json = DiagramJson(R"J(
    {"id": "c", "type": "clock", "out": "T", "unit": "s"},
    {"id": "5.2", "type": "function", "out": "R", "unit": "s^0.5", "expr": "sqrt(0.25[s] - T)"})J");
  RunSettings run;
  run.solver = "rk4";
  run.dt = 0.1;
  run.t_end = 1.0;
  try {
    RunDiagramText(json, run);
    FAIL("the run did not stop");
  } catch (const SimulationError& e) {
    CHECK_THAT(e.what(), Contains("at t = 0.3 s") && Contains("block 5.2") &&
                             Contains("takes sqrt of a value out of its domain"));
  }
}
