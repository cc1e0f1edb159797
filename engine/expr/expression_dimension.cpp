// Dimension inference for expressions (expression.h): proves an expression dimensionally
// homogeneous, or names the first sub-expression that is not.
#include <cmath>

#include "engine/expr/expression.h"
#include "engine/expr/expression_functions.h"

namespace skidflow {

namespace {

std::string Show(const DimensionInfo& d) {
  return d.any ? "a zero of any dimension" : d.dimension.ToString();
}

// A term's dimension as a message shows it: "a dimensionless term", "lbf".
std::string ShowTerm(const DimensionInfo& d) {
  if (!d.any && d.dimension.dimensionless()) return "a dimensionless term";
  return Show(d);
}

bool Compatible(const DimensionInfo& a, const DimensionInfo& b) {
  return a.any || b.any || a.dimension == b.dimension;
}

DimensionInfo Merge(const DimensionInfo& a, const DimensionInfo& b) { return a.any ? b : a; }

class Inferrer {
 public:
  explicit Inferrer(const Expression& expr) : expr_(expr) {}

  DimensionInfo Infer(ExprNode& node) {
    switch (node.kind) {
      case ExprNode::Kind::kNumber:
        if (node.symbol == "pi") node.dim = DimensionInfo{};
        return node.dim;  // set by the parser: dimensionless, zero (any) or number[unit]
      case ExprNode::Kind::kName:
        if (node.ref == ExprNode::Ref::kUnresolved)
          throw DimensionError("'" + node.symbol + "' is not resolved");
        return node.dim;  // set by Resolve
      case ExprNode::Kind::kUnary: {
        DimensionInfo x = Infer(*node.args[0]);
        if (node.symbol == "!") {
          RequireDimensionless(node, x, "negates (logical not)");
          node.dim = DimensionInfo{};
        } else {
          node.dim = x;
        }
        return node.dim;
      }
      case ExprNode::Kind::kBinary: return node.dim = InferBinary(node);
      case ExprNode::Kind::kConditional: {
        DimensionInfo c = Infer(*node.args[0]);
        RequireDimensionless(*node.args[0], c, "is used as a condition");
        DimensionInfo a = Infer(*node.args[1]);
        DimensionInfo b = Infer(*node.args[2]);
        if (!Compatible(a, b))
          Fail(node, "has branches of unlike dimensions: " + Show(a) + " and " + Show(b));
        return node.dim = Merge(a, b);
      }
      case ExprNode::Kind::kCall: return node.dim = InferCall(node);
    }
    return node.dim;
  }

 private:
  DimensionInfo InferBinary(ExprNode& node) {
    DimensionInfo a = Infer(*node.args[0]);
    DimensionInfo b = Infer(*node.args[1]);
    const std::string& op = node.symbol;
    if (op == "+" || op == "-") {
      if (!Compatible(a, b)) {
        if (op == "+")
          Fail(node, "adds " + ShowTerm(a) + " to " + ShowTerm(b));
        Fail(node, "subtracts " + ShowTerm(b) + " from " + ShowTerm(a));
      }
      return Merge(a, b);
    }
    if (op == "*") {
      if (a.any || b.any) return DimensionInfo{Dimension(), true};
      return DimensionInfo{a.dimension * b.dimension, false};
    }
    if (op == "/") {
      if (a.any) return DimensionInfo{Dimension(), true};
      return DimensionInfo{a.dimension / (b.any ? Dimension() : b.dimension), false};
    }
    if (op == "^") return Power(node, a, b);
    if (op == "&&" || op == "||") {
      RequireDimensionless(*node.args[0], a, "is used as a truth value");
      RequireDimensionless(*node.args[1], b, "is used as a truth value");
      return DimensionInfo{};
    }
    // comparisons
    if (!Compatible(a, b))
      Fail(node, "compares " + ShowTerm(a) + " with " + ShowTerm(b));
    return DimensionInfo{};
  }

  DimensionInfo Power(ExprNode& node, const DimensionInfo& base, const DimensionInfo& exponent) {
    if (!exponent.any && !exponent.dimension.dimensionless())
      Fail(*node.args[1], "is an exponent with dimension " + exponent.dimension.ToString() +
                              "; an exponent must be dimensionless");
    if (base.any) return base;
    if (base.dimension.dimensionless()) return DimensionInfo{};
    const ExprNode& e = *node.args[1];
    if (!IsConstantTree(e))
      Fail(node, "raises " + base.dimension.ToString() +
                     " to an exponent that varies; the dimension would change with it");
    double value = EvaluateTree(e, nullptr);
    return DimensionInfo{base.dimension.Pow(value), false};
  }

  DimensionInfo InferCall(ExprNode& node) {
    const FunctionInfo* f = FindFunction(node.symbol);
    std::vector<DimensionInfo> args;
    for (auto& arg : node.args) args.push_back(Infer(*arg));
    switch (f->id) {
      case FunctionId::kAbs: return args[0];
      case FunctionId::kSign: return DimensionInfo{};
      case FunctionId::kSqrt:
        if (args[0].any) return args[0];
        return DimensionInfo{args[0].dimension.Pow(0.5), false};
      case FunctionId::kMin:
      case FunctionId::kMax:
      case FunctionId::kHypot:
      case FunctionId::kClamp: {
        DimensionInfo result = args[0];
        for (std::size_t i = 1; i < args.size(); ++i) {
          if (!Compatible(result, args[i]))
            Fail(node, "mixes " + Show(result) + " and " + Show(args[i]) + " in " + node.symbol);
          result = Merge(result, args[i]);
        }
        return result;
      }
      case FunctionId::kAtan2:
        if (!Compatible(args[0], args[1]))
          Fail(node, "takes atan2 of unlike dimensions " + Show(args[0]) + " and " + Show(args[1]));
        return DimensionInfo{};
      case FunctionId::kPow: return Power(node, args[0], args[1]);
      case FunctionId::kIf:
        RequireDimensionless(*node.args[0], args[0], "is used as a condition");
        if (!Compatible(args[1], args[2]))
          Fail(node, "has branches of unlike dimensions: " + Show(args[1]) + " and " + Show(args[2]));
        return Merge(args[1], args[2]);
      default:  // exp, log, trigonometric, hyperbolic, floor, ceil
        RequireDimensionless(*node.args[0], args[0],
                             "is the argument of " + node.symbol + ", which must be dimensionless");
        return DimensionInfo{};
    }
  }

  static bool IsConstantTree(const ExprNode& node) {
    if (node.kind == ExprNode::Kind::kName) return node.ref == ExprNode::Ref::kConstant;
    for (const auto& arg : node.args)
      if (!IsConstantTree(*arg)) return false;
    return true;
  }

  void RequireDimensionless(const ExprNode& node, const DimensionInfo& d, const std::string& role) {
    if (d.any || d.dimension.dimensionless()) return;
    Fail(node, role + " but has dimension " + d.dimension.ToString());
  }

  [[noreturn]] void Fail(const ExprNode& node, const std::string& why) const {
    throw DimensionError("'" + expr_.Source(node) + "' " + why);
  }

  const Expression& expr_;
};

}  // namespace

DimensionInfo Expression::InferDimension() { return Inferrer(*this).Infer(*root_); }

}  // namespace skidflow
