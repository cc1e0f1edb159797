// Block type "lookup_1d". Linear interpolation in a table of one variable, with an explicit end behaviour ("ends": "clamp" or "extrapolate"); with "derivative": true, the interpolant's slope (0 beyond clamped ends).
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeLookup1dBlock(BlockBuilder& builder);

}  // namespace skidflow
