// Reading a case: the one stage that reads input files. It reads the case, the cases it
// extends (engine/spec/case_inheritance.h), its metrics file and every diagram and composite
// (engine/spec/composite.h) its instances name, each file once, and returns a Case whose
// instances are flat, each holding its diagram, so that linking (engine/model/linker.h) reads
// nothing. Every problem is reported at once in an InputError; a file that cannot be read is
// named together with the pointer that named it ("case.json: /modules/3/diagram: ...").
#pragma once

#include <string>

#include "engine/spec/case.h"

namespace skidflow {

class LoaderCache;

// `cache`, if given, keeps what is parsed for the next loads (engine/spec/loader_cache.h).
Case LoadCase(const std::string& path, LoaderCache* cache = nullptr);

// A case of one diagram or composite, for running or drawing it alone (instance name "").
Case SingleDiagramCase(const std::string& diagram_path, LoaderCache* cache = nullptr);

}  // namespace skidflow
