// Block type "lag". A first-order lag: tau * d(out)/dt = in - out.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeLagBlock(BlockBuilder& builder);

}  // namespace skidflow
