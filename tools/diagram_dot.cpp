// diagram_dot: draws a diagram or a case as a graphviz flow diagram.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "engine/spec/loader.h"
#include "engine/spec/composite.h"
#include "engine/spec/diagram.h"
#include "engine/report/dot_export.h"
#include "engine/model/linker.h"
#include "engine/report/output_files.h"

using namespace skidflow;

namespace {
bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Draws a diagram (diagrams/*.json) or a case (cases/*.json) in the report's flow-diagram "
      "style: numbered rectangles for equations, triangles for integrators, each module inside "
      "a dashed boundary with its inputs and outputs outside. Writes DOT to stdout or to -o "
      "FILE.dot; -o FILE.svg renders with graphviz's dot, which must be installed."};
  std::string path, out_path;
  app.add_option("file", path, "the diagram or case JSON file")->required();
  app.add_option("-o,--output", out_path, "FILE.dot or FILE.svg");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    Json json = LoadJsonFile(path);
    bool alone = IsDiagramJson(json) || IsCompositeJson(json);  // else a case
    Case c = alone ? SingleDiagramCase(path) : LoadCase(path);
    LinkOptions options;
    options.open_inputs = alone;
    Model model = Link(c, options);
    std::string title = alone ? path : c.title;
    std::string dot = ModelToDot(model, title);
    if (out_path.empty()) {
      std::cout << dot;
    } else if (EndsWith(out_path, ".svg")) {
      std::string dot_file = out_path + ".dot.partial";
      WriteFileAtomically(dot_file, dot);
      std::string partial = out_path + ".partial";
      std::string command = "dot -Tsvg " + Quote(dot_file) + " -o " + Quote(partial);
      int status = std::system(command.c_str());
      std::remove(dot_file.c_str());
      if (status != 0) {
        std::remove(partial.c_str());
        throw std::runtime_error("graphviz's dot failed (status " + std::to_string(status) +
                                 "); is graphviz installed? Write FILE.dot instead to skip rendering");
      }
      if (std::rename(partial.c_str(), out_path.c_str()) != 0)
        throw std::runtime_error(out_path + ": cannot move the rendered file in place");
    } else {
      WriteFileAtomically(out_path, dot);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "diagram_dot: " << e.what() << "\n";
    return 1;
  }
}
