// Every diagram and case in the repository loads, links and passes the dimension check.
#include <catch2/catch.hpp>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/model/linker.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;

TEST_CASE("every diagram in the repository links and is dimensionally consistent", "[repository][dimension]") {
  std::vector<std::string> files = JsonFilesUnder("diagrams");
  REQUIRE_FALSE(files.empty());
  for (const std::string& file : files) {
    INFO(file);
    LinkOptions options;
    options.open_inputs = true;  // a diagram alone: its inputs come from other modules
    CHECK_NOTHROW(Link(SingleDiagramCase(file), options));
  }
}

TEST_CASE("every case in the repository links and is dimensionally consistent", "[repository][dimension]") {
  std::vector<std::string> files = CaseFiles();
  REQUIRE_FALSE(files.empty());
  for (const std::string& file : files) {
    INFO(file);
    try {
      Case c = LoadCase(file);
      Model model = Link(c);
      Simulation simulation(model, c.run, c.record);  // the stop condition and records resolve
    } catch (const InputError& e) {
      FAIL(e.what());
    }
  }
}
