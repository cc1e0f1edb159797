#include "blocks/block.h"

namespace skidflow {

std::string Block::ExplainNonFinite(const EvalContext& c) const {
  std::string out = "inputs:";
  if (inputs_.empty()) out = "the block has no inputs";
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    out += std::string(i ? ", " : " ") + inputs_[i].name + " = " + FormatNumber(c.y[inputs_[i].slot]);
  return out;
}

}  // namespace skidflow
