// The one path from an expression's text to what runs: parse, resolve the names, check the
// dimension, fold the constants, compile to the instruction list (expression_program.h).
// Every expression of the engine takes it: block expressions and constant fields (linker),
// parameters (instance scope), the stop condition and trim guesses (simulation), metrics.
// The caller says what the names mean and what dimension is wanted, and words the message
// for unknown names, which differs by what the names may be (signals, parameters, metrics).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/expr/expression.h"
#include "engine/expr/expression_program.h"

namespace skidflow {

struct CompileRules {
  Expression::Resolver resolve;
  enum class Dimensions {
    kSkip,    // not inferred (a block marked "unchecked")
    kInfer,   // inferred, any dimension (an inhomogeneous expression still fails)
    kExpect,  // inferred and must be `expected` (a bare 0, of any dimension, passes)
  } dimensions = Dimensions::kInfer;
  Dimension expected;
  // What `expected` is, ending the mismatch message "'TEXT' has dimension D but ...": e.g.
  // "the parameter is declared psi (lbf/in^2)".
  std::string expected_is;
  bool fold = true;     // replace the sub-trees without signals by their values
  bool program = true;  // compile the instruction list (needs fold)
};

struct CompiledExpression {
  enum class Failure { kNone, kSyntax, kUnknownNames, kDimension, kMismatch, kProgram };
  Failure failure = Failure::kNone;
  // The syntax or dimension error, the mismatch or the program's refusal; "" for kNone and
  // for kUnknownNames, whose message is the caller's.
  std::string problem;
  std::vector<std::string> unknown;  // names the resolver did not know, in order of use
  DimensionInfo dimension;           // as inferred (not for kSkip)
  std::unique_ptr<Expression> expression;  // once parsed: resolved, and folded if asked
  ExpressionProgram program;
  bool ok() const { return failure == Failure::kNone; }
};

// Runs the stages in order and stops at the first that fails. Throws only what the resolver
// throws.
CompiledExpression CompileExpression(const std::string& text, const CompileRules& rules);

}  // namespace skidflow
