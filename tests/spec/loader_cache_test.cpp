// The loader's cache (engine/spec/loader_cache.h): files parsed once while their text is
// unchanged, and a load through it returning and reporting what a load without it does.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/file_access.h"
#include "engine/spec/loader_cache.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

// A torque source (TQ = 8) and one wheel (K = 4, the diagram's) in `folder`/case.json.
std::string OneWheelCase(const std::string& folder) {
  WriteFile(folder, "wheel.json", kWheelDiagram);
  WriteFile(folder, "torque.json", kTorqueDiagram);
  return WriteFile(folder, "case.json", R"({"name": "one", "title": "one wheel",
    "modules": [
      {"instance": "torque", "diagram": "torque.json"},
      {"instance": "wheel", "diagram": "wheel.json", "bind": {"T": "TL", "W": "WL"}}
    ],
    "run": {"solver": "dopri5", "rtol": 1e-10, "atol": 1e-12, "t_end": 10}})");
}

double FinalWL(const Case& c) {
  Model model = Link(c);
  return FinalValue(Simulation(model, c.run, c.record).Run(), "WL");
}

std::string LoadErrorOf(const std::string& path, LoaderCache* cache) {
  try {
    LoadCase(path, cache);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a load through the cache returns what a load without it does, parsing each diagram once",
          "[loader][cache]") {
  std::string path = OneWheelCase(NewTempFolder());
  LoaderCache cache;
  Case plain = LoadCase(path);
  Case first = LoadCase(path, &cache);
  Case second = LoadCase(path, &cache);
  CHECK(first.file_hashes == plain.file_hashes);
  CHECK(second.file_hashes == plain.file_hashes);
  REQUIRE(second.modules.size() == 2);
  CHECK(second.modules[1].name == "wheel");
  CHECK(second.modules[1].diagram == first.modules[1].diagram);  // the same parse, kept
  CHECK(plain.modules[1].diagram != first.modules[1].diagram);
  // Steady state W = TQ/K = 8/4 (the files' values), whichever way the case was loaded.
  CHECK_THAT(FinalWL(plain), WithinRel(8.0 / 4, 1e-8));
  CHECK(FinalWL(second) == FinalWL(plain));
}

TEST_CASE("a file changed between two loads through the cache is parsed anew", "[loader][cache]") {
  std::string folder = NewTempFolder();
  std::string path = OneWheelCase(folder);
  LoaderCache cache;
  Case before = LoadCase(path, &cache);
  std::string changed = kWheelDiagram;
  const std::string k4 = R"("K": {"value": 4,)";
  REQUIRE(changed.find(k4) != std::string::npos);
  changed.replace(changed.find(k4), k4.size(), R"("K": {"value": 2,)");
  WriteFile(folder, "wheel.json", changed);
  Case after = LoadCase(path, &cache);
  CHECK(after.modules[1].diagram != before.modules[1].diagram);
  CHECK(after.file_hashes.at(folder + "/wheel.json") != before.file_hashes.at(folder + "/wheel.json"));
  CHECK(after.file_hashes == LoadCase(path).file_hashes);
  // I W' = T - K W from rest: W(t) = TQ/K (1 - exp(-K t/I)), with the new K = 2 (I = 2,
  // TQ = 8) at t = 10 s: 4 (1 - exp(-10)).
  CHECK_THAT(FinalWL(after), WithinRel(8.0 / 2 * (1 - std::exp(-10.0)), 1e-8));
}

TEST_CASE("through the cache, a file gone is reported at the pointer that names it, and a bad diagram at every load",
          "[loader][cache]") {
  std::string folder = NewTempFolder();
  std::string path = OneWheelCase(folder);
  LoaderCache cache;
  LoadCase(path, &cache);
  std::filesystem::remove(folder + "/wheel.json");
  CHECK_THAT(LoadErrorOf(path, &cache),
             Contains(folder + "/case.json: /modules/1/diagram: " + folder + "/wheel.json: cannot open the file: no such file"));
  // A parameter's range misspelt: the diagram's problem, from its parse kept in the cache, is
  // reported by the second load as by the first.
  std::string bad = kWheelDiagram;
  const std::string k4 = R"("K": {"value": 4,)";
  bad.replace(bad.find(k4), k4.size(), R"("K": {"value": 4, "range": "positiv",)");
  WriteFile(folder, "wheel.json", bad);
  const std::string first = LoadErrorOf(path, &cache);
  CHECK_THAT(first, Contains(folder + "/wheel.json: /parameters/K/range: expected \"positive\" or \"non-negative\", got \"positiv\""));
  CHECK(LoadErrorOf(path, &cache) == first);
  CHECK(LoadErrorOf(path, nullptr) == first);
}

TEST_CASE("text kept by the caller stands for the file while the file holds that text", "[loader][cache]") {
  std::string folder = NewTempFolder();
  std::string path = OneWheelCase(folder);
  LoaderCache cache;
  const std::string text = ReadInputFile(path);
  cache.Keep(path, text, ParseJsonText(text, path));
  CHECK(&cache.Get(path, text) == &cache.Get(path, text));
  CHECK(LoadCase(path, &cache).file_hashes == LoadCase(path).file_hashes);
  cache.Forget(path);
  CHECK(LoadCase(path, &cache).file_hashes == LoadCase(path).file_hashes);
}
