// Block type "ramp". A ramp source: "from" until "start_time", a straight line to "to" over "duration", then "to" (the form of the report's eq 2.1).
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeRampBlock(BlockBuilder& builder);

}  // namespace skidflow
