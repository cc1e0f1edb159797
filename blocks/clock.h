// Block type "clock". The simulation time as a signal.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeClockBlock(BlockBuilder& builder);

}  // namespace skidflow
