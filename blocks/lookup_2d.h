// Block type "lookup_2d". Bilinear interpolation in a table of two variables, with an explicit end behaviour.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeLookup2dBlock(BlockBuilder& builder);

}  // namespace skidflow
