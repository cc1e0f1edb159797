// A composite module: a file like a diagram whose parts are module instances (diagrams or
// other composites) instead of blocks, such as a main gear made of its strut, tire, brake,
// line, valve, sensor and controller. A case instances it as it does a diagram.
//
//   { "name": "brake_channel", "title": "...", "source": "...", "notes": "...",
//     "interface": { "inputs":  [ {"name": "PMV", "unit": "psi"} ],
//                    "outputs": [ {"name": "TBT", "unit": "lbf*in"} ] },
//     "parameters": { "CB1": {"value": 6.2e5, "unit": "lbf/in", "source": "eq 1.14"} },
//     "modules": [ {"instance": "line", "diagram": "../hydraulics/line_option_c.json"},
//                  {"instance": "brake", "diagram": "../brake.json", "bind": {"WB": "W"},
//                   "parameters": {"CB1": "CB1", "NR": 4}} ] }
//
// Inside, a part's interface signals bind to the composite's names (by default their own):
// a name of the composite's interface is the composite's input or output, any other name is
// internal. Loaded into a case (engine/spec/loader.h), a composite instance "left_gear"
// becomes its parts "left_gear.brake", ..., each bound through the composite's interface to
// the case's names; internal names are prefixed by the instance path ("left_gear.XPD", and
// "left_gear.brake.FB" inside a part). A part's parameter is a number (in its declared unit),
// {"value", "unit"}, or the name of one of the composite's parameters, which passes that
// parameter down: the case sets "left_gear.CB1" (or the instance's "parameters") and every
// part given "CB1" takes it. The composite's parameters are numbers with their units.
#pragma once

#include <string>
#include <vector>

#include "engine/spec/case.h"
#include "engine/spec/diagram.h"

namespace skidflow {

struct Composite {
  Diagram header;  // name, title, source, interface and parameters; no blocks
  // Its instances: bind maps a part's interface name to the composite's name; a parameter
  // value may be a string, a composite parameter's name. Paths resolved against the file.
  std::vector<ModuleInstance> parts;
};

// True if the JSON looks like a composite: "modules" and no "blocks" (a diagram's), no "run"
// or "extends" (a case has one of them).
bool IsCompositeJson(const Json& json);
// Reads a composite's shape (keys, types, units, names); problems are added to `diagnostics`.
Composite ParseComposite(const Json& json, const std::string& path, Diagnostics& diagnostics);

}  // namespace skidflow
