// Block type "switch". Chooses between two signals: "above" when "control" >= "threshold", else "otherwise".
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeSwitchBlock(BlockBuilder& builder);

}  // namespace skidflow
