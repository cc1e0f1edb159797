#include <catch2/catch.hpp>

#include "engine/core/units.h"

using namespace skidflow;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("units convert to the report's inch-pound-second system", "[units]") {
  // 1 kt = 1852 m / 3600 s = 0.514444 m/s = 0.514444/0.0254 in/s = 20.25372 in/s.
  CHECK_THAT(ParseUnit("kt").factor, WithinRel(1852.0 / 3600.0 / 0.0254, 1e-12));
  CHECK(ParseUnit("kt").dimension == Dimension::Length() / Dimension::Time());
  CHECK_THAT(ParseUnit("ft/s").factor, WithinRel(12.0, 1e-15));
  // 1 lbm weighs 1 lbf under standard gravity: mass 1/386.0886 lbf*s^2/in.
  CHECK_THAT(ParseUnit("lbm").factor, WithinRel(1.0 / 386.08858, 1e-9));
  CHECK(ParseUnit("lbm").dimension == ParseUnit("lbf*s^2/in").dimension);
  // 1 slug = 1 lbf*s^2/ft = 1/12 lbf*s^2/in.
  CHECK_THAT(ParseUnit("slug").factor, WithinRel(1.0 / 12.0, 1e-15));
  CHECK_THAT(ParseUnit("rpm").factor, WithinRel(2.0 * 3.141592653589793 / 60.0, 1e-15));
  CHECK_THAT(ParseUnit("deg").factor, WithinRel(3.141592653589793 / 180.0, 1e-15));
  CHECK_THAT(ParseUnit("in^3").factor, WithinRel(1.0, 1e-15));
  CHECK_THAT(ParseUnit("ft^3").factor, WithinRel(1728.0, 1e-15));
  // 1 MPa = 145.0377 psi.
  CHECK_THAT(ParseUnit("MPa").factor, WithinRel(145.0377377, 1e-8));
  CHECK(ParseUnit("psi").dimension == Dimension::Force() / Dimension::Length().Pow(2));
}

TEST_CASE("dimensions print in the report's base units", "[units]") {
  CHECK(ParseUnit("lbf*s^2/in").dimension.ToString() == "lbf*s^2/in");
  CHECK(ParseUnit("1/in").dimension.ToString() == "1/in");
  CHECK(ParseUnit("").dimension.ToString() == "dimensionless");
  CHECK(ParseUnit("-").dimension.ToString() == "dimensionless");
  CHECK(ParseUnit("rad").dimension.ToString() == "dimensionless");
  CHECK(ParseUnit("psi").dimension.ToString() == "lbf/in^2");
  CHECK(ParseUnit("in^4/(s*lbf^0.5)").dimension.ToString() == "in^4/(lbf^0.5*s)");
  CHECK(ParseUnit("lbf*in").dimension.ToString() == "lbf*in");
}

TEST_CASE("bad unit strings are rejected with the position", "[units][bad-input]") {
  CHECK_THROWS_WITH(ParseUnit("lbf/furlong"), Contains("unknown unit 'furlong'") && Contains("position 5"));
  CHECK_THROWS_WITH(ParseUnit("lbf*"), Contains("a unit name is missing at the end"));
  CHECK_THROWS_WITH(ParseUnit("in^"), Contains("'^' needs a number"));
  CHECK_THROWS_WITH(ParseUnit("(in/s"), Contains("missing ')'"));
  CHECK_THROWS_WITH(ParseUnit("degF"), Contains("unknown unit 'degF'"));
}
