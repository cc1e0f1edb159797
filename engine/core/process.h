// Running another program (the C++ compiler for native evaluation, graphviz's dot for
// drawings) without a shell, so that no path or argument is ever interpreted by one.
#pragma once

#include <string>
#include <vector>

namespace skidflow {

// Runs args[0] (looked up on PATH) with the arguments that follow, its standard output and
// error written to the file `log`, and waits for it. Returns its exit status; -1 if it could
// not be started or did not exit normally, 127 if the program was not found.
int RunProgram(const std::vector<std::string>& args, const std::string& log);

}  // namespace skidflow
