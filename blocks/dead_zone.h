// Block type "dead_zone". Zero inside ["lower", "upper"], the excess outside it.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeDeadZoneBlock(BlockBuilder& builder);

}  // namespace skidflow
