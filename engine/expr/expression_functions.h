// The functions an expression may call: their arity and how each is evaluated. One table
// serves the parser (names, arity), the dimension checker, the tree evaluator and the compiler.
#pragma once

#include <string>

namespace skidflow {

enum class FunctionId {
  kAbs, kSign, kSqrt, kExp, kLog, kLog10, kSin, kCos, kTan, kAsin, kAcos, kAtan,
  kSinh, kCosh, kTanh, kFloor, kCeil, kMin, kMax, kAtan2, kHypot, kPow, kClamp, kIf,
};

struct FunctionInfo {
  const char* name;
  FunctionId id;
  int min_args;
  int max_args;  // -1: any number (min, max)
};

// nullptr if `name` is not a function.
const FunctionInfo* FindFunction(const std::string& name);

// A comma-separated list of every function name, for messages.
std::string FunctionNames();

// Evaluates a one-argument function.
double ApplyUnary(FunctionId id, double x);
// Evaluates a two-argument function (min, max, atan2, hypot, pow).
double ApplyBinary(FunctionId id, double a, double b);

}  // namespace skidflow
