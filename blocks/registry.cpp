#include "blocks/registry.h"

#include "blocks/block_types.h"

namespace skidflow {

namespace {
struct Entry {
  const char* name;
  BlockFactory factory;
};
const Entry kTypes[] = {
    {"constant", MakeConstantBlock},
    {"clock", MakeClockBlock},
    {"function", MakeFunctionBlock},
    {"integrator", MakeIntegratorBlock},
    {"limited_integrator", MakeLimitedIntegratorBlock},
    {"lag", MakeLagBlock},
    {"lookup_1d", MakeLookup1dBlock},
    {"lookup_2d", MakeLookup2dBlock},
    {"limiter", MakeLimiterBlock},
    {"dead_zone", MakeDeadZoneBlock},
    {"relay", MakeRelayBlock},
    {"switch", MakeSwitchBlock},
    {"step", MakeStepBlock},
    {"ramp", MakeRampBlock},
};
}  // namespace

BlockFactory FindBlockType(const std::string& type) {
  for (const Entry& e : kTypes)
    if (type == e.name) return e.factory;
  return nullptr;
}

std::vector<std::string> BlockTypeNames() {
  std::vector<std::string> names;
  for (const Entry& e : kTypes) names.push_back(e.name);
  return names;
}

}  // namespace skidflow
