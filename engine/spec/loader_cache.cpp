#include "engine/spec/loader_cache.h"

#include "engine/core/fingerprint.h"

namespace skidflow {

LoaderCache::File& LoaderCache::Get(const std::string& path, const std::string& text) {
  auto it = files_.find(path);
  if (it != files_.end() && it->second.text == text) return it->second;
  Keep(path, text, ParseJsonText(text, path));
  return files_.at(path);
}

void LoaderCache::Keep(const std::string& path, const std::string& text, Json json) {
  File file;
  file.text = text;
  file.hash = Fingerprint(text);
  file.json = std::make_shared<const Json>(std::move(json));
  files_[path] = std::move(file);
}

}  // namespace skidflow
