// Block type "limiter". Clamps "in" between "lower" and "upper".
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeLimiterBlock(BlockBuilder& builder);

}  // namespace skidflow
