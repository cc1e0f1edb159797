// Block type "limited_integrator". An integrator held between "lower" and "upper": at a limit the derivative is gated to zero while the input pushes outward, as Modelica's LimIntegrator does; the limit is taken and released only between steps.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

std::unique_ptr<Block> MakeLimitedIntegratorBlock(BlockBuilder& builder);

}  // namespace skidflow
