// The evaluation order: a topological sort of the blocks over feedthrough edges only.
//
// An edge runs from the producer of a signal to each block whose output depends on that
// signal directly. An integrator's output depends on its state, not its input, so it has no
// incoming edges and closes feedback loops legally. A cycle of feedthrough edges is an
// algebraic loop: it is reported hop by hop with the equations and the signals between them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/block.h"

namespace skidflow {

// Returns block indices in evaluation order. `producer_of_slot[s]` is the index of the block
// writing signal slot s, or -1 for an external input. Throws InputError on an algebraic loop.
std::vector<int> ScheduleBlocks(const std::vector<std::unique_ptr<Block>>& blocks,
                                const std::vector<int>& producer_of_slot);

}  // namespace skidflow
