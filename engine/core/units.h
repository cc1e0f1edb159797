// Units and dimensions.
//
// Inside the program every quantity is held in the report's system: inch, pound-force,
// second, radian (mass therefore in lbf*s^2/in), with degrees Rankine and amperes for the
// few temperatures and currents the report needs. A Unit is a scale factor to that system and
// a Dimension (exponents of in, lbf, s, degR, A). Angles are dimensionless (rad = 1), so a
// frequency in cps (1/s) is not silently turned into rad/s: write 2*pi where the physics needs it.
//
// Why a small table of our own rather than udunits2: udunits2 works from SI base units and
// would express lbf through kg*m/s^2, which makes every dimension message read in SI; we want
// messages in the report's own units ("adds 1/in to a dimensionless term"), rational
// exponents such as lbf^0.5 in valve coefficients, and no run-time dependency on a units XML
// database. The table covers the units the report and its F-111 data use.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace skidflow {

class Dimension {
 public:
  static constexpr int kBases = 5;  // in, lbf, s, degR, A

  Dimension() { exponents_.fill(0.0); }
  static Dimension Length() { return Base(0); }
  static Dimension Force() { return Base(1); }
  static Dimension Time() { return Base(2); }
  static Dimension Temperature() { return Base(3); }
  static Dimension Current() { return Base(4); }

  bool dimensionless() const;
  Dimension operator*(const Dimension& other) const;
  Dimension operator/(const Dimension& other) const;
  Dimension Pow(double exponent) const;
  bool operator==(const Dimension& other) const;
  bool operator!=(const Dimension& other) const { return !(*this == other); }

  // In the report's base units: "lbf*s^2/in", "1/in", "dimensionless".
  std::string ToString() const;

 private:
  static Dimension Base(int index) {
    Dimension d;
    d.exponents_[index] = 1.0;
    return d;
  }
  std::array<double, kBases> exponents_;
};

struct Unit {
  double factor = 1.0;  // value in internal units = value in this unit * factor
  Dimension dimension;
  std::string text;     // as written, for headers and messages

  double ToInternal(double value) const { return value * factor; }
  double FromInternal(double value) const { return value / factor; }
};

// Parses a unit expression: names from the table, '*', '/', '^' with a (possibly fractional
// or negative) number, parentheses, and "1" or "" or "-" for dimensionless.
// Throws std::invalid_argument with a message naming the position and the bad part.
Unit ParseUnit(const std::string& text);

// Every name of the table, sorted, each with its factor and dimension (its text is the name):
// docs/units.md, and the plot scripts' unit conversions, are written from it.
std::vector<Unit> UnitTable();

}  // namespace skidflow
