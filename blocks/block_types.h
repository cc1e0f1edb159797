// The factories of the primitive block types, one per type; blocks/registry.cpp names them.
// Each reads its keys from the builder, reports every problem there, and returns the block
// (or nullptr when a problem leaves nothing to build). What each type computes is said at
// the top of its source file.
#pragma once

#include <memory>

#include "blocks/block.h"
#include "blocks/block_builder.h"

namespace skidflow {

// blocks/sources/
std::unique_ptr<Block> MakeConstantBlock(BlockBuilder& builder);  // "constant"
std::unique_ptr<Block> MakeClockBlock(BlockBuilder& builder);  // "clock"
std::unique_ptr<Block> MakeStepBlock(BlockBuilder& builder);  // "step"
std::unique_ptr<Block> MakeRampBlock(BlockBuilder& builder);  // "ramp"
// blocks/continuous/
std::unique_ptr<Block> MakeIntegratorBlock(BlockBuilder& builder);  // "integrator"
std::unique_ptr<Block> MakeLimitedIntegratorBlock(BlockBuilder& builder);  // "limited_integrator"
std::unique_ptr<Block> MakeLagBlock(BlockBuilder& builder);  // "lag"
// blocks/nonlinear/
std::unique_ptr<Block> MakeLimiterBlock(BlockBuilder& builder);  // "limiter"
std::unique_ptr<Block> MakeDeadZoneBlock(BlockBuilder& builder);  // "dead_zone"
std::unique_ptr<Block> MakeRelayBlock(BlockBuilder& builder);  // "relay"
std::unique_ptr<Block> MakeSwitchBlock(BlockBuilder& builder);  // "switch"
// blocks/tables/
std::unique_ptr<Block> MakeLookup1dBlock(BlockBuilder& builder);  // "lookup_1d"
std::unique_ptr<Block> MakeLookup2dBlock(BlockBuilder& builder);  // "lookup_2d"
// blocks/
std::unique_ptr<Block> MakeFunctionBlock(BlockBuilder& builder);  // "function"

}  // namespace skidflow
