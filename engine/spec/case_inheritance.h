// Case inheritance: a case that says "extends": "base.json" (relative to itself) is the base
// with the case's own text merged over it. The rule, applied from the root of the files down:
//   - an object merges key by key, recursively; a key whose value is null is removed;
//   - the arrays "modules", "trim" and "metrics" merge element by element, matched by the
//     element's name ("instance", "stage", "id"): a named element merges into the base's
//     element of that name, in its place; a new name is appended; {"instance": "x",
//     "remove": true} (or "stage", "id") removes the base's element;
//   - any other array, and any scalar, replaces the base's value whole.
// A base may extend another; a circle of cases is an error. A "metrics" path names a file
// holding the array, read in the metrics' place before the merge. Every part of the merged
// text keeps the file and pointer it was read from, so that problems are reported there: in
// the derived case where it overrides, in the base where the base's text stands.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "engine/core/json_file.h"

namespace skidflow {

// A JSON document put together from several files, with where each of its values was read.
struct SourcedJson {
  std::string file;  // the file read first (the derived case); locations in `json` name it
  Json json;
  std::map<std::string, Location> origins;  // JSON pointer in `json` -> its file and pointer

  // The file and pointer that `where` (a location in `json`) was read from; a location not
  // in `json` (another file, a line:column) as it is.
  Location Relocate(const Location& where) const;
  // The file the value at `pointer` (or the nearest value holding it) was read from.
  std::string FileOf(const std::string& pointer) const;
};

// Reads a file's JSON once, or reports (at `referrer`, the pointer that named the file) why
// it cannot: nullptr then.
using JsonReader = std::function<const Json*(const std::string& path, const Location& referrer)>;

// The case at `path` with every case it extends merged in, and named metrics files read in
// place. Problems are added to `diagnostics`.
SourcedJson ReadCaseJson(const std::string& path, const JsonReader& read, Diagnostics& diagnostics);

}  // namespace skidflow
