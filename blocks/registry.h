// The block types a diagram may use, by the name its "type" key gives.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

using BlockFactory = std::unique_ptr<Block> (*)(BlockBuilder& builder);

// nullptr if the type is unknown.
BlockFactory FindBlockType(const std::string& type);
std::vector<std::string> BlockTypeNames();

}  // namespace skidflow
