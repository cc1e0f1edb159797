// Files kept from one load to the next, for a process that loads many cases naming the same
// files: the case fuzz target (tests/fuzz/fuzz_case.cpp) loads a million cases, each naming
// the F-111 system's diagrams, whose parsing took most of its time per input. Each file is
// still read on every load; its fingerprint, JSON and diagram are reused only while its text
// is the very text they were made from, so a load with the cache reads, reports and returns
// what a load without it does.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/json_file.h"
#include "engine/spec/diagram.h"

namespace skidflow {

class LoaderCache {
 public:
  struct File {
    std::string text;  // what the rest was made from
    std::string hash;  // Fingerprint(text)
    std::shared_ptr<const Json> json;
    // ParseDiagram(*json, path) once asked for: the diagram, or null and its problems.
    bool diagram_parsed = false;
    std::shared_ptr<const Diagram> diagram;
    std::vector<Problem> diagram_problems;
  };

  // The file at `path` whose text is `text`: the kept one, or a new one parsed now (replacing
  // one of another text). Throws InputError, keeping nothing, if the text is not JSON.
  File& Get(const std::string& path, const std::string& text);
  // Keeps `json`, the caller's parse of `text`, as the file at `path`.
  void Keep(const std::string& path, const std::string& text, Json json);
  // Drops the file at `path` (the fuzz target drops its input after each load, so that what
  // an input allocates is freed with it and libFuzzer's leak check does not run it again).
  void Forget(const std::string& path) { files_.erase(path); }

 private:
  std::map<std::string, File> files_;
};

}  // namespace skidflow
