// The units a case, a --set value or a --record argument may name: docs/units.md, written by
// `diagram_run --units --markdown` from the table the parser reads (engine/core/units.h), and
// read by the plot scripts (tools/run_csv.py) to convert a CSV column's unit.
#pragma once

#include <string>

namespace skidflow {

// Every unit with its size in the internal units (inch, lbf, second, radian, degR, ampere) to
// 17 significant digits and its dimension; as a text table or as Markdown.
std::string UnitReferenceText();
std::string UnitReferenceMarkdown();

}  // namespace skidflow
