// The prescribed history of an open boundary (boundary/open_boundary.hpp): a constant, a table
// interpolated linearly and held beyond its ends, or nothing (taken from the fluid).
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/boundary/open_boundary.hpp>

using namespace sph;

TEST_CASE("boundary history: constant, linear table held at its ends, extrapolated", "[open]") {
  const BoundaryHistory c = BoundaryHistory::constant(0.3);
  CHECK(c.given());
  CHECK(c.at(-5) == 0.3);
  CHECK(c.at(12) == 0.3);

  // depth [m] at t [s]: 0.5 m at 1 s rising to 1.0 m at 3 s, then falling to 0.2 m at 4 s.
  const BoundaryHistory h = BoundaryHistory::table({1, 3, 4}, {0.5, 1.0, 0.2});
  CHECK(h.at(0) == 0.5);  // held before the first time
  CHECK(h.at(1) == 0.5);
  CHECK(h.at(2) == Approx(0.75).epsilon(1e-15));  // halfway along the first segment
  CHECK(h.at(3) == 1.0);                          // a node, exactly
  CHECK(h.at(3.25) == Approx(0.8).epsilon(1e-15));
  CHECK(h.at(9) == 0.2);  // held after the last time

  const BoundaryHistory x;  // from the fluid
  CHECK(!x.given());
  CHECK(std::isnan(x.at(1)));

  CHECK_THROWS_AS(BoundaryHistory::table({0, 2, 1}, {1, 2, 3}), std::invalid_argument);
  CHECK_THROWS_AS(BoundaryHistory::table({0, 0}, {1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(BoundaryHistory::table({0, 1}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(BoundaryHistory::table({}, {}), std::invalid_argument);
}
