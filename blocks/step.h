// Block type "step". A step source: "before" until "time", "after" from then on; the solver lands on the switching time.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeStepBlock(BlockBuilder& builder);

}  // namespace skidflow
