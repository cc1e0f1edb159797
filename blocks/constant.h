// Block type "constant". A constant: "value" (a number in the output unit, or an expression of parameters).
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeConstantBlock(BlockBuilder& builder);

}  // namespace skidflow
