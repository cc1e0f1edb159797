#include "engine/report/output_files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/core/error.h"

namespace skidflow {

std::string RecordingToCsv(const Recording& recording) {
  std::string out;
  for (std::size_t i = 0; i < recording.names.size(); ++i) {
    if (i) out += ',';
    std::string unit = recording.units[i].text.empty() ? "1" : recording.units[i].text;
    out += recording.names[i] + " [" + unit + "]";
  }
  out += '\n';
  for (const std::vector<double>& row : recording.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += FormatNumber(row[i], 10);
    }
    out += '\n';
  }
  return out;
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write the file");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": writing the file failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move the finished file in place: " + ec.message());
  }
}

}  // namespace skidflow
