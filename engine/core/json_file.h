// Reading JSON input: files with line:column syntax errors and duplicate-key detection, and a
// checker for the keys of an object, so that a misspelt key is an error, never ignored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace skidflow {

using Json = nlohmann::ordered_json;

// The deepest nesting of objects and arrays read: a repository file nests at most 6 deep, and
// nlohmann's copies and comparisons recurse once per level.
inline constexpr int kMaxJsonDepth = 64;
// The most keys one object may have (the repository's most, a diagram's parameters, are 33):
// nlohmann's ordered objects find a key by a linear search, so adding n keys costs n^2.
inline constexpr std::size_t kMaxJsonObjectKeys = 10000;

// Reads and parses `path`. Throws InputError naming the file and, for a syntax error, the
// line and column; a key given twice in one object is an error too (nlohmann keeps only the
// last one, which would silently drop the first). Only a regular file is read, of at most
// kMaxInputFileBytes (engine/core/file_access.h); nesting deeper than kMaxJsonDepth, and a
// number beyond a double's range (1e999), are errors at their line and column, an object of
// more than kMaxJsonObjectKeys keys at its pointer.
Json LoadJsonFile(const std::string& path);
// The same for text already in memory; `name` stands for the file in messages.
Json ParseJsonText(const std::string& text, const std::string& name);

// A path written in an input file, taken relative to that file's folder (absolute paths as
// they are).
std::string PathRelativeTo(const std::string& file, const std::string& path);

// Appends a key or index to a JSON pointer ("/blocks" + 3 = "/blocks/3").
std::string PointerTo(const std::string& pointer, const std::string& key);
std::string PointerTo(const std::string& pointer, std::size_t index);

// Checks one JSON object's keys and reads its values, adding a problem to `diagnostics` for
// each key that is missing, unknown or of the wrong type. Reads never throw.
class ObjectReader {
 public:
  ObjectReader(const Json& object, Location where, Diagnostics& diagnostics);

  bool ok() const { return ok_; }
  bool Has(const std::string& key) const;
  const Json* Get(const std::string& key) const;
  // The value of a key that must be there; nullptr (and a problem) if missing.
  const Json* Require(const std::string& key);
  std::string RequireString(const std::string& key);
  // The same, and an empty string is a problem too ("" for an id or a name is never meant).
  std::string RequireNonEmptyString(const std::string& key);
  std::string OptionalString(const std::string& key, const std::string& fallback = "");
  double OptionalNumber(const std::string& key, double fallback);
  // Every key must be one of `allowed`; reports the others with the allowed list.
  void AllowOnly(const std::vector<std::string>& allowed);

  Location At(const std::string& key) const;
  const Location& where() const { return where_; }
  void Problem(const std::string& key, const std::string& message);

 private:
  const Json& object_;
  Location where_;
  Diagnostics& diagnostics_;
  bool ok_ = true;
};

}  // namespace skidflow
