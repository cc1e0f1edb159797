// Block type "relay". A relay with hysteresis: switches on when "in" >= "on_above", off when "in" <= "off_below", only between steps; its output depends on its mode only.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeRelayBlock(BlockBuilder& builder);

}  // namespace skidflow
