// Block type "integrator". An integrator: output = initial + integral of "in". Its output depends on its state only, so it breaks algebraic loops.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeIntegratorBlock(BlockBuilder& builder);

}  // namespace skidflow
