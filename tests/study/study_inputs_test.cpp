// What a study and a run record of their inputs: the hash covers every file read (the study,
// the case, every case it extends, its metrics file, the diagrams), so that a table or a
// summary names exactly what produced it, and changing any of them changes the hash (and so
// refuses --resume and --merge of the old rows).
#include <catch2/catch.hpp>

#include "engine/report/study_table.h"
#include "engine/report/summary.h"
#include "engine/spec/loader.h"
#include "engine/study/study.h"
#include "tests/study/sled_fixture.h"
#include "tests/test_support.h"

using namespace skidflow;
using namespace skidflow::test;

namespace {

// A study of the sled case that extends a base (sled_fixture.h).
struct SledStudy : SledFiles {
  std::string study;
  explicit SledStudy(const std::string& f) : SledFiles(f) {
    study = WriteFile(folder, "study.json", R"({"name": "sled", "case": "derived.json",
      "factors": {"sled.V0": {"from": "80 ft/s", "to": "100 ft/s", "count": 2}}})");
  }
  Json Header() const { return StudyTableHeader(Study(LoadStudy(study)), ""); }
};

}  // namespace

TEST_CASE("a study's hash covers the study, the case, the cases it extends, the metrics file and the diagrams",
          "[study][inputs]") {
  const SledStudy s(NewTempFolder());
  const Json header = s.Header();
  const Json& files = header.at("file_hashes");
  for (const std::string& path : {s.study, s.diagram, s.base, s.metrics, s.derived}) {
    INFO(path);
    CHECK(files.contains(path));
  }
  CHECK(files.size() == 5);
  const std::string hash = header.at("hash");
  SECTION("changing the extended base file changes the hash") {
    WriteFile(s.folder, "base.json", SledFiles::BaseText("30"));
    const Json after = s.Header();
    CHECK(after.at("hash") != hash);
    CHECK(after.at("file_hashes").at(s.base) != files.at(s.base));
    CHECK(after.at("file_hashes").at(s.derived) == files.at(s.derived));
  }
  SECTION("changing the metrics file changes the hash") {
    WriteFile(s.folder, "metrics.json", SledFiles::MetricsText("max"));
    CHECK(s.Header().at("hash") != hash);
  }
  SECTION("changing a diagram changes the hash") {
    WriteFile(s.folder, "sled.json", SledFiles::DiagramText("600"));
    CHECK(s.Header().at("hash") != hash);
  }
  SECTION("the study's summary records the hashes") {
    const Json summary = StudySummaryJson(StudyTable{header, {}});
    CHECK(summary.at("inputs").at("hash") == hash);
    CHECK(summary.at("inputs").at("file_hashes") == files);
    CHECK(summary.at("inputs").at("program").get<std::string>().rfind("skidflow ", 0) == 0);
  }
}

TEST_CASE("a run's summary hashes every file its case read, the extended base and the metrics file too",
          "[study][inputs]") {
  const SledStudy s(NewTempFolder());
  const Json inputs = RunInputsJson(LoadCase(s.derived), s.derived, {}, Json::object());
  const Json& files = inputs.at("file_hashes");
  CHECK(files.size() == 4);
  for (const std::string& path : {s.diagram, s.base, s.metrics, s.derived}) {
    INFO(path);
    CHECK(files.contains(path));
  }
  WriteFile(s.folder, "base.json", SledFiles::BaseText("30"));
  CHECK(RunInputsJson(LoadCase(s.derived), s.derived, {}, Json::object()).at("file_hashes").at(s.base) != files.at(s.base));
}
