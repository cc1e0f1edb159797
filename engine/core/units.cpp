#include "engine/core/units.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/core/did_you_mean.h"

namespace skidflow {

bool Dimension::dimensionless() const {
  for (double e : exponents_)
    if (std::abs(e) > 1e-12) return false;
  return true;
}

Dimension Dimension::operator*(const Dimension& other) const {
  Dimension d;
  for (int i = 0; i < kBases; ++i) d.exponents_[i] = exponents_[i] + other.exponents_[i];
  return d;
}

Dimension Dimension::operator/(const Dimension& other) const {
  Dimension d;
  for (int i = 0; i < kBases; ++i) d.exponents_[i] = exponents_[i] - other.exponents_[i];
  return d;
}

Dimension Dimension::Pow(double exponent) const {
  Dimension d;
  for (int i = 0; i < kBases; ++i) d.exponents_[i] = exponents_[i] * exponent;
  return d;
}

bool Dimension::operator==(const Dimension& other) const {
  for (int i = 0; i < kBases; ++i)
    if (std::abs(exponents_[i] - other.exponents_[i]) > 1e-9) return false;
  return true;
}

namespace {

const char* const kBaseNames[Dimension::kBases] = {"in", "lbf", "s", "degR", "A"};

std::string FormatExponent(double e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

}  // namespace

std::string Dimension::ToString() const {
  // Force first, as the report writes lbf*s^2/in and lbf/in^2.
  static const int kOrder[kBases] = {1, 0, 2, 3, 4};
  std::string numerator, denominator;
  int denominator_terms = 0;
  for (int index : kOrder) {
    double e = exponents_[index];
    if (std::abs(e) < 1e-12) continue;
    std::string& side = e > 0 ? numerator : denominator;
    if (!side.empty()) side += "*";
    side += kBaseNames[index];
    if (std::abs(std::abs(e) - 1.0) > 1e-12) side += "^" + FormatExponent(std::abs(e));
    if (e < 0) ++denominator_terms;
  }
  if (numerator.empty() && denominator.empty()) return "dimensionless";
  if (numerator.empty()) numerator = "1";
  if (denominator.empty()) return numerator;
  if (denominator_terms > 1) denominator = "(" + denominator + ")";
  return numerator + "/" + denominator;
}

namespace {

constexpr double kGravity = 386.08858;  // in/s^2, standard gravity 9.80665 m/s^2
constexpr double kInchPerMetre = 1.0 / 0.0254;
constexpr double kLbfPerNewton = 1.0 / 4.4482216152605;
constexpr double kPi = std::numbers::pi;

Unit Make(double factor, Dimension dimension) { return Unit{factor, dimension, ""}; }

const std::map<std::string, Unit>& Table() {
  static const std::map<std::string, Unit> table = [] {
    const Dimension L = Dimension::Length(), F = Dimension::Force(), T = Dimension::Time();
    const Dimension K = Dimension::Temperature(), I = Dimension::Current();
    const Dimension none;
    const Dimension mass = F * T.Pow(2) / L;
    std::map<std::string, Unit> t;
    // length
    t["in"] = Make(1.0, L);
    t["ft"] = Make(12.0, L);
    t["mi"] = Make(63360.0, L);
    t["nmi"] = Make(1852.0 * kInchPerMetre, L);
    t["m"] = Make(kInchPerMetre, L);
    t["cm"] = Make(kInchPerMetre / 100.0, L);
    t["mm"] = Make(kInchPerMetre / 1000.0, L);
    // force, mass
    t["lbf"] = Make(1.0, F);
    t["kip"] = Make(1000.0, F);
    t["N"] = Make(kLbfPerNewton, F);
    t["kN"] = Make(1000.0 * kLbfPerNewton, F);
    t["lbm"] = Make(1.0 / kGravity, mass);
    t["slug"] = Make(1.0 / 12.0, mass);
    t["kg"] = Make(kLbfPerNewton / kInchPerMetre, mass);
    t["g0"] = Make(kGravity, L / T.Pow(2));  // standard gravity as a unit: 1 g0
    // pressure
    t["psi"] = Make(1.0, F / L.Pow(2));
    t["ksi"] = Make(1000.0, F / L.Pow(2));
    t["Pa"] = Make(kLbfPerNewton / (kInchPerMetre * kInchPerMetre), F / L.Pow(2));
    t["kPa"] = Make(1000.0 * kLbfPerNewton / (kInchPerMetre * kInchPerMetre), F / L.Pow(2));
    t["MPa"] = Make(1e6 * kLbfPerNewton / (kInchPerMetre * kInchPerMetre), F / L.Pow(2));
    t["bar"] = Make(1e5 * kLbfPerNewton / (kInchPerMetre * kInchPerMetre), F / L.Pow(2));
    // time, frequency
    t["s"] = Make(1.0, T);
    t["ms"] = Make(1e-3, T);
    t["min"] = Make(60.0, T);
    t["h"] = Make(3600.0, T);
    t["Hz"] = Make(1.0, none / T);
    t["cps"] = Make(1.0, none / T);
    // angle (dimensionless)
    t["rad"] = Make(1.0, none);
    t["deg"] = Make(kPi / 180.0, none);
    t["rev"] = Make(2.0 * kPi, none);
    t["rpm"] = Make(2.0 * kPi / 60.0, none / T);
    // speed
    t["kt"] = Make(1852.0 * kInchPerMetre / 3600.0, L / T);
    t["mph"] = Make(63360.0 / 3600.0, L / T);
    // temperature (absolute scales only: an offset scale cannot be a factor)
    t["degR"] = Make(1.0, K);
    t["K"] = Make(1.8, K);
    // energy, power
    t["J"] = Make(kLbfPerNewton * kInchPerMetre, F * L);
    t["W"] = Make(kLbfPerNewton * kInchPerMetre, F * L / T);
    t["hp"] = Make(6600.0, F * L / T);  // 550 ft*lbf/s
    // electrical: volt = watt/ampere
    t["A"] = Make(1.0, I);
    t["mA"] = Make(1e-3, I);
    t["V"] = Make(kLbfPerNewton * kInchPerMetre, F * L / (T * I));
    t["mV"] = Make(1e-3 * kLbfPerNewton * kInchPerMetre, F * L / (T * I));
    t["ohm"] = Make(kLbfPerNewton * kInchPerMetre, F * L / (T * I * I));
    t["F"] = Make(1.0 / (kLbfPerNewton * kInchPerMetre), T * T * I * I / (F * L));
    t["uF"] = Make(1e-6 / (kLbfPerNewton * kInchPerMetre), T * T * I * I / (F * L));
    t["H"] = Make(kLbfPerNewton * kInchPerMetre, F * L / (I * I));
    // dimensionless
    t["1"] = Make(1.0, none);
    t["percent"] = Make(0.01, none);
    return t;
  }();
  return table;
}

// Recursive-descent parser over: expr := factor (('*'|'/') factor)*;
// factor := primary ('^' number)?; primary := name | '1' | '(' expr ')'.
class UnitParser {
 public:
  explicit UnitParser(const std::string& text) : text_(text) {}

  Unit Parse() {
    SkipSpace();
    if (pos_ == text_.size()) return Unit{1.0, Dimension(), text_};
    Unit u = Expr();
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected '" + text_.substr(pos_) + "'");
    u.text = text_;
    return u;
  }

 private:
  Unit Expr() {
    Unit u = Factor();
    for (;;) {
      SkipSpace();
      if (pos_ < text_.size() && (text_[pos_] == '*' || text_[pos_] == '/')) {
        char op = text_[pos_++];
        Unit v = Factor();
        if (op == '*') {
          u.factor *= v.factor;
          u.dimension = u.dimension * v.dimension;
        } else {
          u.factor /= v.factor;
          u.dimension = u.dimension / v.dimension;
        }
      } else {
        return u;
      }
    }
  }

  Unit Factor() {
    Unit u = Primary();
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == '^') {
      ++pos_;
      SkipSpace();
      bool parenthesized = pos_ < text_.size() && text_[pos_] == '(';
      if (parenthesized) ++pos_;
      const char* begin = text_.c_str() + pos_;
      char* end = nullptr;
      double e = std::strtod(begin, &end);
      if (end == begin) Fail("'^' needs a number");
      pos_ += static_cast<std::size_t>(end - begin);
      if (parenthesized) {
        SkipSpace();
        if (pos_ >= text_.size() || text_[pos_] != ')') Fail("missing ')' after exponent");
        ++pos_;
      }
      u.factor = std::pow(u.factor, e);
      u.dimension = u.dimension.Pow(e);
    }
    return u;
  }

  Unit Primary() {
    SkipSpace();
    if (pos_ >= text_.size()) Fail("a unit name is missing at the end");
    if (text_[pos_] == '(') {
      ++pos_;
      Unit u = Expr();
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != ')') Fail("missing ')'");
      ++pos_;
      return u;
    }
    std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   text_[pos_] == '_'))
      ++pos_;
    if (start == pos_) Fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    std::string name = text_.substr(start, pos_ - start);
    auto it = Table().find(name);
    if (it == Table().end()) {
      pos_ = start;
      std::vector<std::string> known;
      for (const auto& entry : Table()) known.push_back(entry.first);
      Fail("unknown unit '" + name + "'" + DidYouMean(name, known));
    }
    return it->second;
  }

  void SkipSpace() {
    while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
  }

  [[noreturn]] void Fail(const std::string& why) const {
    throw std::invalid_argument("bad unit '" + text_ + "' at position " +
                                std::to_string(pos_ + 1) + ": " + why);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace

Unit ParseUnit(const std::string& text) {
  if (text == "-") return Unit{1.0, Dimension(), text};
  return UnitParser(text).Parse();
}

std::vector<Unit> UnitTable() {
  std::vector<Unit> units;
  for (const auto& [name, unit] : Table()) units.push_back(Unit{unit.factor, unit.dimension, name});
  return units;
}

}  // namespace skidflow
