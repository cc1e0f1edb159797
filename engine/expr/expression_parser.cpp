// Parsing of expressions (expression.h); what is done with the tree is in expression_tree.cpp.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "engine/core/error.h"
#include "engine/expr/expression.h"
#include "engine/expr/expression_functions.h"

namespace skidflow {

ExpressionSyntaxError::ExpressionSyntaxError(const std::string& text, std::size_t position,
                                             const std::string& why)
    : std::invalid_argument("syntax error in '" +
                            (text.size() > 200 ? text.substr(0, 100) + "..." : text) + "' at position " +
                            std::to_string(position) + ": " + why),
      position_(position) {}

namespace {

using NodePtr = std::unique_ptr<ExprNode>;

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

class Parser {
 public:
  // Counts one level of nesting while it lives; refuses past kMaxExpressionNesting.
  class Nest {
   public:
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.nesting_ > kMaxExpressionNesting)
        p_.Fail("the expression nests deeper than " + std::to_string(kMaxExpressionNesting) +
                " levels (parentheses, unary operators, powers, conditionals, arguments)");
    }
    ~Nest() { --p_.nesting_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser& p_;
  };

  explicit Parser(const std::string& text) : text_(text) {}

  NodePtr Parse() {
    NodePtr node = Conditional();
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected '" + text_.substr(pos_, 1) + "'");
    return node;
  }

 private:
  NodePtr Conditional() {
    Nest nest(*this);
    NodePtr condition = Or();
    SkipSpace();
    if (!Accept("?")) return condition;
    NodePtr yes = Conditional();
    SkipSpace();
    if (!Accept(":")) Fail("expected ':' of the conditional");
    NodePtr no = Conditional();
    NodePtr node = MakeNode(ExprNode::Kind::kConditional, "?", condition->OuterBegin());
    node->args.push_back(std::move(condition));
    node->args.push_back(std::move(yes));
    node->args.push_back(std::move(no));
    node->end = node->args.back()->OuterEnd();
    return node;
  }

  NodePtr Or() {
    NodePtr left = And();
    for (;;) {
      SkipSpace();
      if (Accept("||") || AcceptWord("or")) left = Binary("||", std::move(left), And());
      else return left;
    }
  }

  NodePtr And() {
    NodePtr left = Equality();
    for (;;) {
      SkipSpace();
      if (Accept("&&") || AcceptWord("and")) left = Binary("&&", std::move(left), Equality());
      else return left;
    }
  }

  NodePtr Equality() {
    NodePtr left = Comparison();
    for (;;) {
      SkipSpace();
      if (Accept("==")) left = Binary("==", std::move(left), Comparison());
      else if (Accept("!=")) left = Binary("!=", std::move(left), Comparison());
      else return left;
    }
  }

  NodePtr Comparison() {
    NodePtr left = Sum();
    for (;;) {
      SkipSpace();
      if (Accept("<=")) left = Binary("<=", std::move(left), Sum());
      else if (Accept(">=")) left = Binary(">=", std::move(left), Sum());
      else if (Accept("<")) left = Binary("<", std::move(left), Sum());
      else if (Accept(">")) left = Binary(">", std::move(left), Sum());
      else return left;
    }
  }

  NodePtr Sum() {
    NodePtr left = Product();
    for (;;) {
      SkipSpace();
      if (Accept("+")) left = Binary("+", std::move(left), Product());
      else if (Accept("-")) left = Binary("-", std::move(left), Product());
      else return left;
    }
  }

  NodePtr Product() {
    NodePtr left = Unary();
    for (;;) {
      SkipSpace();
      if (Accept("*")) left = Binary("*", std::move(left), Unary());
      else if (Accept("/")) left = Binary("/", std::move(left), Unary());
      else return left;
    }
  }

  NodePtr Unary() {
    SkipSpace();
    std::size_t start = pos_;
    std::string op;
    if (Accept("-")) op = "-";
    else if (Accept("+")) op = "+";
    else if (Accept("!") || AcceptWord("not")) op = "!";
    if (op.empty()) return Power();
    Nest nest(*this);
    NodePtr operand = Unary();
    if (op == "+") return operand;
    NodePtr node = MakeNode(ExprNode::Kind::kUnary, op, start);
    node->end = operand->OuterEnd();
    node->args.push_back(std::move(operand));
    return node;
  }

  NodePtr Power() {
    NodePtr base = Primary();
    SkipSpace();
    if (!Accept("^")) return base;
    Nest nest(*this);
    NodePtr exponent = Unary();  // right-associative: a^b^c = a^(b^c); a^-1 allowed
    return Binary("^", std::move(base), std::move(exponent));
  }

  NodePtr Primary() {
    SkipSpace();
    if (pos_ >= text_.size()) Fail("an operand is missing at the end");
    char c = text_[pos_];
    if (c == '(') {
      std::size_t start = pos_++;
      NodePtr inner = Conditional();
      SkipSpace();
      if (!Accept(")")) Fail("expected ')' to close the '(' at position " + std::to_string(start + 1));
      inner->outer_begin = start;  // for ((x)), the outermost pair
      inner->outer_end = pos_;
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return Number();
    if (IsNameStart(c)) return NameOrCall();
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  NodePtr Number() {
    std::size_t start = pos_;
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    double value = std::strtod(begin, &end);
    if (end == begin) Fail("bad number");
    pos_ += static_cast<std::size_t>(end - begin);
    NodePtr node = MakeNode(ExprNode::Kind::kNumber, "", start);
    node->value = value;
    node->dim.any = (value == 0.0);
    if (pos_ < text_.size() && text_[pos_] == '[') {
      std::size_t close = text_.find(']', pos_);
      if (close == std::string::npos) Fail("expected ']' to close the unit");
      std::string unit_text = text_.substr(pos_ + 1, close - pos_ - 1);
      try {
        Unit unit = ParseUnit(unit_text);
        node->value = unit.ToInternal(value);
        node->dim = DimensionInfo{unit.dimension, false};
      } catch (const std::invalid_argument& e) {
        ++pos_;
        Fail(e.what());
      }
      pos_ = close + 1;
    }
    node->end = pos_;
    return node;
  }

  NodePtr NameOrCall() {
    std::size_t start = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    std::string name = text_.substr(start, pos_ - start);
    if (name.back() == '.') {
      pos_ = start;
      Fail("a name may not end with '.'");
    }
    std::size_t after_name = pos_;
    SkipSpace();
    if (!Accept("(")) {
      pos_ = after_name;
      if (name == "pi") {
        NodePtr node = MakeNode(ExprNode::Kind::kNumber, "pi", start);
        node->value = std::numbers::pi;
        node->end = pos_;
        return node;
      }
      NodePtr node = MakeNode(ExprNode::Kind::kName, name, start);
      node->end = pos_;
      return node;
    }
    const FunctionInfo* function = FindFunction(name);
    if (function == nullptr) {
      pos_ = start;
      Fail("unknown function '" + name + "' (known: " + FunctionNames() + ")");
    }
    NodePtr node = MakeNode(ExprNode::Kind::kCall, name, start);
    SkipSpace();
    if (!Accept(")")) {
      for (;;) {
        node->args.push_back(Conditional());
        SkipSpace();
        if (Accept(")")) break;
        if (!Accept(",")) Fail("expected ',' or ')' in the arguments of " + name);
      }
    }
    node->end = pos_;
    int n = static_cast<int>(node->args.size());
    if (n < function->min_args || (function->max_args >= 0 && n > function->max_args)) {
      pos_ = start;
      std::string wanted = function->min_args == function->max_args
                               ? std::to_string(function->min_args)
                               : "at least " + std::to_string(function->min_args);
      Fail(name + " takes " + wanted + " argument(s), got " + std::to_string(n));
    }
    return node;
  }

  NodePtr Binary(const std::string& op, NodePtr left, NodePtr right) {
    NodePtr node = MakeNode(ExprNode::Kind::kBinary, op, left->OuterBegin());
    node->end = right->OuterEnd();
    node->args.push_back(std::move(left));
    node->args.push_back(std::move(right));
    return node;
  }

  NodePtr MakeNode(ExprNode::Kind kind, const std::string& symbol, std::size_t begin) {
    NodePtr node = std::make_unique<ExprNode>();
    node->kind = kind;
    node->symbol = symbol;
    node->begin = begin;
    node->end = pos_;
    return node;
  }

  bool Accept(const char* token) {
    std::size_t n = std::char_traits<char>::length(token);
    if (text_.compare(pos_, n, token) != 0) return false;
    // "<" must not eat the first half of "<=" etc.: callers try longer tokens first.
    pos_ += n;
    return true;
  }

  bool AcceptWord(const char* word) {
    std::size_t n = std::char_traits<char>::length(word);
    if (text_.compare(pos_, n, word) != 0) return false;
    if (pos_ + n < text_.size() && IsNameChar(text_[pos_ + n])) return false;
    pos_ += n;
    return true;
  }

  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  [[noreturn]] void Fail(const std::string& why) const {
    throw ExpressionSyntaxError(text_, pos_ + 1, why);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
};

// The depth of the tree, found without recursion (the walkers that follow recurse).
int TreeDepth(const ExprNode& root) {
  int deepest = 0;
  std::vector<std::pair<const ExprNode*, int>> pending{{&root, 1}};
  while (!pending.empty()) {
    auto [node, depth] = pending.back();
    pending.pop_back();
    deepest = std::max(deepest, depth);
    for (const auto& arg : node->args) pending.emplace_back(arg.get(), depth + 1);
  }
  return deepest;
}

}  // namespace

Expression::Expression(std::string text) : text_(std::move(text)) {
  bool blank = true;
  for (char c : text_)
    if (!std::isspace(static_cast<unsigned char>(c))) blank = false;
  if (blank) throw ExpressionSyntaxError(text_, 1, "the expression is empty");
  if (text_.size() > kMaxExpressionLength)
    throw ExpressionSyntaxError(text_, 1,
                                "the expression has " + std::to_string(text_.size()) +
                                    " characters; at most " + std::to_string(kMaxExpressionLength) +
                                    " are allowed");
  root_ = Parser(text_).Parse();
  if (int depth = TreeDepth(*root_); depth > kMaxExpressionTreeDepth)
    throw ExpressionSyntaxError(text_, 1,
                                "the expression's tree is " + std::to_string(depth) +
                                    " operations deep; at most " +
                                    std::to_string(kMaxExpressionTreeDepth) +
                                    " are allowed (a sum of n terms is n deep: split it into blocks)");
}

std::string Expression::Source(const ExprNode& node) const {
  return text_.substr(node.begin, node.end - node.begin);
}

}  // namespace skidflow
