// A switching function block's expression ("switching": true): every place where it jumps or
// kinks is a mode, frozen within a step and chosen between steps, with a switching function
// whose root the solver locates (Block::Roots), so that no step straddles a jump or a kink.
//
// The places: each comparison < <= > >= (its truth; the function p - q), sign(a) and abs(a)
// (the sign of a; a), min and max (which argument, pairwise left to right as the kernels take
// them; a - b), and clamp(x, lo, hi) (below, inside or above; x - lo and x - hi). Conditionals,
// && || ! and the other operations combine them as written. == and != have no crossing and
// are refused, as is an expression with no place to switch. floor and ceil stay as written.
//
// Each place's mode is its branch (comparison 1 true, 0 false; sign 0, 1, 2 for -, 0, +; abs
// 1 for a >= 0, 0 below; min, max 1 for the first argument; clamp 0 lo, 1 x, 2 hi), -1 before
// the first choice, when the place is evaluated as written. The parts without a place are
// compiled programs (ExpressionProgram); the native code (Emit) computes the same operations.
#pragma once

#include <string>
#include <vector>

#include "engine/expr/expression.h"
#include "engine/expr/expression_program.h"

namespace skidflow {

class CodeWriter;

class SwitchingExpression {
 public:
  // Why a resolved and folded expression cannot switch ("" if it can).
  static std::string Refusal(const ExprNode& root);
  SwitchingExpression() = default;
  explicit SwitchingExpression(const Expression& expression);

  int num_modes() const { return modes_; }
  int num_roots() const { return roots_; }
  // m: this block's modes.
  double Evaluate(const double* y, const double* m) const { return Value(root_, y, m, false); }
  void Reset(double* m) const;
  // Chooses every place's branch from the signals y; true if one changed from a chosen branch.
  bool Choose(const double* y, double* m) const;
  // The switching functions, of the branches chosen.
  void Roots(const double* y, const double* m, double* g) const;
  // Statements computing the value into `target` (mode_index: the block's first mode).
  void Emit(CodeWriter& w, int mode_index, const std::string& target) const;

 private:
  enum class Kind { kPlain, kCompare, kSign, kAbs, kMin, kMax, kClamp, kCombine };
  struct Node {
    Kind kind = Kind::kPlain;
    const ExprNode* source = nullptr;
    std::string symbol;         // the operator or function of kCompare and kCombine
    std::vector<int> children;  // indices into nodes_
    int mode = -1, root = -1;   // offsets among the block's modes and switching functions
    ExpressionProgram program;  // kPlain
  };
  int Build(const Expression& expression, const ExprNode& node);
  int Add(Node node);
  double Value(int i, const double* y, const double* m, bool as_written) const;
  double Combine(const Node& n, const double* a) const;
  std::string EmitNode(CodeWriter& w, int i, int mode_index, const std::string& prefix) const;

  std::vector<Node> nodes_;
  int root_ = -1, modes_ = 0, roots_ = 0;
};

}  // namespace skidflow
