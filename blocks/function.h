// Block type "function". An expression over signals and parameters ("expr"), compiled once at load: one rectangle of the report's flow diagrams.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeFunctionBlock(BlockBuilder& builder);

}  // namespace skidflow
