// libFuzzer target: the JSON loader (engine/core/json_file.h) on any bytes. Every input must
// parse or raise InputError; anything else (a crash, a sanitizer report, another exception)
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/json_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    skidflow::Json json = skidflow::ParseJsonText(text, "fuzz.json");
    skidflow::Json copy = json;  // the recursive copy the depth limit protects
    (void)copy.dump();
  } catch (const skidflow::InputError&) {
  }
  return 0;
}
