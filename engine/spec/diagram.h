// A diagram: one report module (or one alternate of it) as read from diagrams/*.json.
//
//   { "name": "brake", "title": "...", "source": "report §III.1, Figure 5",
//     "notes": "..." or [...],
//     "interface": { "inputs":  [ {"name": "PB", "unit": "psi", "description": "..."} ],
//                    "outputs": [ {"name": "TBT", "unit": "lbf*in", "description": "..."} ] },
//     "parameters": { "CB1": {"value": 6.2e5, "unit": "lbf/in", "source": "eq 1.14",
//                             "range": "positive"} },
//     "blocks": [ {"id": "1.9", "type": "function", "out": "TBT", "unit": "lbf*in",
//                  "expr": "2*RBT*NR*FB*MUBS", "provenance": "reading", "reason": "..."} ] }
//
// Loading checks the shape of the file (keys, types, units); what the names mean is checked
// when a case links the diagram (engine/model/linker.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/json_file.h"
#include "engine/core/units.h"

namespace skidflow {

struct SignalDecl {
  std::string name;
  Unit unit;
  std::string description;
  Location where;
};

struct ParameterDecl {
  std::string name;
  Json value;  // a number in `unit`, or an expression (string) of other parameters
  Unit unit;
  std::string source;
  // "positive" or "non-negative" where the physics demands it (a mass, a stiffness, an area,
  // a time constant), checked at link whatever value a case gives; "" for any value.
  std::string range;
  // "choices": {NAME: number, ...}: the only values the parameter may take (in `unit`), and
  // the names a case or --set may give instead of the number (a runway surface by name).
  std::vector<std::pair<std::string, double>> choices;
  Location where;
};

struct BlockDecl {
  std::string id, eq, type, out;
  std::optional<Unit> unit;  // the output's unit, if the block declares it
  std::string provenance, reason, unchecked;
  Json json;  // the whole block object, for its type's own keys
  Location where;
};

struct Diagram {
  std::string path;
  std::string name, title, source;
  std::vector<SignalDecl> inputs, outputs;
  std::vector<ParameterDecl> parameters;
  std::vector<BlockDecl> blocks;

  const SignalDecl* FindInput(const std::string& name) const;
  const SignalDecl* FindOutput(const std::string& name) const;
  const ParameterDecl* FindParameter(const std::string& name) const;
};

// The most blocks a linked model may have, and so one diagram (the F-111 system has 139). Set
// for the Jacobian pattern's dense bits, 150 MB at 20,000 states; it is sparse now, so a larger
// bound waits only on the linker and interpreter measured at that size (issue 23).
inline constexpr std::size_t kMaxModelBlocks = 20000;

// The keys every block may have, whatever its type.
const std::vector<std::string>& CommonBlockKeys();

// Reads a diagram; every problem with its shape is reported at once in an InputError.
Diagram LoadDiagram(const std::string& path);
Diagram ParseDiagram(const Json& json, const std::string& path);

// Reads what a diagram and a composite (engine/spec/composite.h) both have: "name", "title",
// "source", "interface" and "parameters".
void ReadModuleHeader(ObjectReader& top, Diagnostics& diagnostics, Diagram& into);

// True if the JSON looks like a diagram (has "blocks"), false if like a case.
bool IsDiagramJson(const Json& json);

}  // namespace skidflow
