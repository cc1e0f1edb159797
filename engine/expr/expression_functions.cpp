#include "engine/expr/expression_functions.h"

#include <cmath>
#include <iterator>

#include "engine/core/kernels.h"

namespace skidflow {

namespace {
const FunctionInfo kFunctions[] = {
    {"abs", FunctionId::kAbs, 1, 1},     {"sign", FunctionId::kSign, 1, 1},
    {"sqrt", FunctionId::kSqrt, 1, 1},   {"exp", FunctionId::kExp, 1, 1},
    {"log", FunctionId::kLog, 1, 1},     {"log10", FunctionId::kLog10, 1, 1},
    {"sin", FunctionId::kSin, 1, 1},     {"cos", FunctionId::kCos, 1, 1},
    {"tan", FunctionId::kTan, 1, 1},     {"asin", FunctionId::kAsin, 1, 1},
    {"acos", FunctionId::kAcos, 1, 1},   {"atan", FunctionId::kAtan, 1, 1},
    {"sinh", FunctionId::kSinh, 1, 1},   {"cosh", FunctionId::kCosh, 1, 1},
    {"tanh", FunctionId::kTanh, 1, 1},   {"floor", FunctionId::kFloor, 1, 1},
    {"ceil", FunctionId::kCeil, 1, 1},   {"min", FunctionId::kMin, 2, -1},
    {"max", FunctionId::kMax, 2, -1},    {"atan2", FunctionId::kAtan2, 2, 2},
    {"hypot", FunctionId::kHypot, 2, 2}, {"pow", FunctionId::kPow, 2, 2},
    {"clamp", FunctionId::kClamp, 3, 3}, {"if", FunctionId::kIf, 3, 3},
};
}  // namespace

const FunctionInfo* FindFunction(const std::string& name) {
  for (const FunctionInfo& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

std::string FunctionNames() {
  std::string out;
  for (const FunctionInfo& f : kFunctions) {
    if (!out.empty()) out += ", ";
    out += f.name;
  }
  return out;
}

double ApplyUnary(FunctionId id, double x) {
  switch (id) {
    case FunctionId::kAbs: return std::abs(x);
    case FunctionId::kSign: return kernels::Sign(x);
    case FunctionId::kSqrt: return std::sqrt(x);
    case FunctionId::kExp: return std::exp(x);
    case FunctionId::kLog: return std::log(x);
    case FunctionId::kLog10: return std::log10(x);
    case FunctionId::kSin: return std::sin(x);
    case FunctionId::kCos: return std::cos(x);
    case FunctionId::kTan: return std::tan(x);
    case FunctionId::kAsin: return std::asin(x);
    case FunctionId::kAcos: return std::acos(x);
    case FunctionId::kAtan: return std::atan(x);
    case FunctionId::kSinh: return std::sinh(x);
    case FunctionId::kCosh: return std::cosh(x);
    case FunctionId::kTanh: return std::tanh(x);
    case FunctionId::kFloor: return std::floor(x);
    case FunctionId::kCeil: return std::ceil(x);
    default: return std::nan("");
  }
}

double ApplyBinary(FunctionId id, double a, double b) {
  switch (id) {
    case FunctionId::kMin: return kernels::Min(a, b);
    case FunctionId::kMax: return kernels::Max(a, b);
    case FunctionId::kAtan2: return std::atan2(a, b);
    case FunctionId::kHypot: return std::hypot(a, b);
    case FunctionId::kPow: return std::pow(a, b);
    default: return std::nan("");
  }
}

}  // namespace skidflow
