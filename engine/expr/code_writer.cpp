#include "engine/expr/code_writer.h"

#include <stdexcept>

#include "engine/expr/expression_functions.h"

namespace skidflow {

std::string CodeWriter::Constant(double value) {
  constants_.push_back(value);
  return "k[" + std::to_string(constants_.size() - 1) + "]";
}

std::string CodeWriter::Array(const std::vector<double>& values) {
  std::string ref = "(k + " + std::to_string(constants_.size()) + ")";
  constants_.insert(constants_.end(), values.begin(), values.end());
  return ref;
}

void CodeWriter::Statement(const std::string& statement) { body_ += "  " + statement + "\n"; }

void CodeWriter::Comment(const std::string& text) {
  std::string line;
  for (char ch : text) line += (ch == '\n' || ch == '\r') ? ' ' : ch;
  body_ += "  // " + line + "\n";
}

namespace {

bool IsConstantNode(const ExprNode& n) {
  return n.kind == ExprNode::Kind::kNumber ||
         (n.kind == ExprNode::Kind::kName && n.ref == ExprNode::Ref::kConstant);
}

std::string Truth(const std::string& condition) { return "kernels::Truth(" + condition + ")"; }

const char* UnaryFunction(FunctionId id) {
  switch (id) {
    case FunctionId::kAbs: return "std::abs";
    case FunctionId::kSign: return "kernels::Sign";
    case FunctionId::kSqrt: return "std::sqrt";
    case FunctionId::kExp: return "std::exp";
    case FunctionId::kLog: return "std::log";
    case FunctionId::kLog10: return "std::log10";
    case FunctionId::kSin: return "std::sin";
    case FunctionId::kCos: return "std::cos";
    case FunctionId::kTan: return "std::tan";
    case FunctionId::kAsin: return "std::asin";
    case FunctionId::kAcos: return "std::acos";
    case FunctionId::kAtan: return "std::atan";
    case FunctionId::kSinh: return "std::sinh";
    case FunctionId::kCosh: return "std::cosh";
    case FunctionId::kTanh: return "std::tanh";
    case FunctionId::kFloor: return "std::floor";
    case FunctionId::kCeil: return "std::ceil";
    default: return nullptr;
  }
}

const char* BinaryFunction(FunctionId id) {
  switch (id) {
    case FunctionId::kMin: return "kernels::Min";
    case FunctionId::kMax: return "kernels::Max";
    case FunctionId::kAtan2: return "std::atan2";
    case FunctionId::kHypot: return "std::hypot";
    case FunctionId::kPow: return "std::pow";
    default: return nullptr;
  }
}

}  // namespace

// Mirrors ExpressionProgram::Emit: the same specialised powers and the same constant forms
// (a - c is computed as a + (-c) there, so it is here).
std::string CodeWriter::Expression(const ExprNode& node) {
  switch (node.kind) {
    case ExprNode::Kind::kNumber:
      return Constant(node.value);
    case ExprNode::Kind::kName:
      if (node.ref == ExprNode::Ref::kSignal) return Y(node.slot);
      if (node.ref == ExprNode::Ref::kConstant) return Constant(node.value);
      throw std::invalid_argument("name '" + node.symbol + "' is not resolved");
    case ExprNode::Kind::kUnary: {
      std::string a = Expression(*node.args[0]);
      return node.symbol == "-" ? "(-" + a + ")" : Truth(a + " == 0.0");
    }
    case ExprNode::Kind::kBinary: {
      const ExprNode& b = *node.args[1];
      const std::string& s = node.symbol;
      std::string a = Expression(*node.args[0]);
      if (s == "^" && IsConstantNode(b)) {
        const double e = EvaluateTree(b, nullptr);
        if (e == 2.0) return "kernels::Square(" + a + ")";
        if (e == 0.5) return "std::sqrt(" + a + ")";
        if (e == 0.25) return "kernels::Quarter(" + a + ")";
        if (e == 3.0) return "kernels::Cube(" + a + ")";
        if (e == -1.0) return "(1.0 / " + a + ")";
      }
      if ((s == "+" || s == "-" || s == "*" || s == "/") && IsConstantNode(b)) {
        double v = EvaluateTree(b, nullptr);
        if (s == "-") return "(" + a + " + " + Constant(-v) + ")";
        return "(" + a + " " + s + " " + Constant(v) + ")";
      }
      std::string c = Expression(b);
      if (s == "^") return "std::pow(" + a + ", " + c + ")";
      if (s == "+" || s == "-" || s == "*" || s == "/") return "(" + a + " " + s + " " + c + ")";
      if (s == "&&" || s == "||")
        return Truth("(" + a + " != 0.0) " + s + " (" + c + " != 0.0)");
      return Truth(a + " " + s + " " + c);  // < <= > >= == !=
    }
    case ExprNode::Kind::kConditional:
      return "(" + Expression(*node.args[0]) + " != 0.0 ? " + Expression(*node.args[1]) + " : " +
             Expression(*node.args[2]) + ")";
    case ExprNode::Kind::kCall: {
      const FunctionInfo* f = FindFunction(node.symbol);
      if (f->id == FunctionId::kIf)
        return "(" + Expression(*node.args[0]) + " != 0.0 ? " + Expression(*node.args[1]) +
               " : " + Expression(*node.args[2]) + ")";
      if (f->id == FunctionId::kClamp)
        return "kernels::Clamp(" + Expression(*node.args[0]) + ", " + Expression(*node.args[1]) +
               ", " + Expression(*node.args[2]) + ")";
      std::string out = Expression(*node.args[0]);
      if (f->max_args == 1) return std::string(UnaryFunction(f->id)) + "(" + out + ")";
      for (std::size_t i = 1; i < node.args.size(); ++i)
        out = std::string(BinaryFunction(f->id)) + "(" + out + ", " + Expression(*node.args[i]) + ")";
      return out;
    }
  }
  throw std::logic_error("unknown expression node");
}

}  // namespace skidflow
