// Bed surface and scour depth (sph/diag/bed_profile.hpp) on synthetic lattice beds: a flat bed,
// a trapezoidal scour hole, suspended sediment over a flat bed, columns without a bed, a jittered
// lattice, independence of the window, and reuse of the workspace.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sph/diag/bed_profile.hpp>

using namespace sph;

namespace {

constexpr Real dx = 0.01;           // lattice spacing [m]
constexpr int water = 0, sand = 1;  // phase ids
constexpr Real rho_sand = 1892;     // saturated sand [kg/m^3]
constexpr Real rho_water = 1000;    // [kg/m^3]

void add(Particles<2>& p, Real x, Real y, int phase, Kind kind = Kind::fluid) {
  const Real rho = phase == sand ? rho_sand : rho_water;
  p.push_back(Vec2(x, y), Vec2::Zero(), rho, rho * dx * dx, phase, kind, 0);
}

/// Sand on the lattice ((i + 1/2) dx, y_floor + (j + 1/2) dx), i < nx, j < ny, where keep(x, y).
template <class Keep>
void lattice_bed(Particles<2>& p, int nx, int ny, Real y_floor, Keep keep) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Real x = (i + 0.5) * dx, y = y_floor + (j + 0.5) * dx;
      if (keep(x, y)) add(p, x, y, sand);
    }
}
void flat_bed(Particles<2>& p, int nx, int ny, Real y_floor) {
  lattice_bed(p, nx, ny, y_floor, [](Real, Real) { return true; });
}

/// Trapezoidal scour hole in a bed whose surface is y = 0: depth 5 dx, bottom [a, a + 10 dx],
/// side slopes 1:1 (so 20 dx wide at the top).
Real trapezoid_surface(Real x, Real a) {
  const Real depth = 5 * dx;
  if (x < a) return -std::clamp(depth - (a - x), Real(0), depth);
  if (x > a + 10 * dx) return -std::clamp(depth - (x - a - 10 * dx), Real(0), depth);
  return -depth;
}

}  // namespace

TEST_CASE("flat bed: the top row centre + dx/2 in every column, exactly", "[bed_profile]") {
  Particles<2> p;
  const Real y_floor = 0.05;
  flat_bed(p, 40, 8, y_floor);
  const Real top = y_floor + 7.5 * dx;  // the top row's centre, as the lattice computes it
  SECTION("columns of 2 dx on the lattice lines") {
    const auto b = bed_profile(p, sand, 0, 40 * dx, dx);
    REQUIRE(b.size() == 20);
    CHECK(b.width == Approx(2 * dx));
    for (std::size_t k = 0; k < b.size(); ++k) {
      CHECK(b.x[k] == Approx((2 * k + 1) * dx));
      CHECK(b.y_bed[k] == top + dx / 2);
      CHECK(b.n_bed[k] == 16);
      CHECK(b.n_suspended[k] == 0);
    }
  }
  SECTION("columns across the lattice lines, and a width that does not divide the range") {
    BedProfileOptions opt;
    opt.width_dx = 3;  // 37 dx / 3 dx: 12 columns of 37/12 dx
    const auto b = bed_profile(p, sand, 1.5 * dx, 38.5 * dx, dx, opt);
    REQUIRE(b.size() == 12);
    CHECK(b.width == Approx(37 * dx / 12));
    for (std::size_t k = 0; k < b.size(); ++k) CHECK(b.y_bed[k] == top + dx / 2);
  }
}

TEST_CASE("trapezoidal hole: scour within dx/2 of the analytic one, max_scour at its bottom",
          "[bed_profile]") {
  // A particle belongs to the bed iff its centre is below the analytic surface, so in each
  // lattice column the particles' own top (a staircase) is within dx/2 of the analytic surface:
  // dx/2 is the resolution of the particle bed itself. The extraction interpolates between those
  // tops and adds no error on the straight pieces (the column maximum alone would add
  // (w - dx)/2 = dx/2 on the 1:1 slopes). Several placements of the hole on the lattice and of
  // the columns on the hole are tried; the worst, dx/2, is reached where the slopes pass exactly
  // through particle centres.
  for (const Real a_over_dx : {20.0, 20.25, 20.5, 20.8})
    for (const Real shift_over_dx : {0.0, 0.5, 1.0}) {
      CAPTURE(a_over_dx, shift_over_dx);
      const Real a = a_over_dx * dx, x0 = (2 + shift_over_dx) * dx;
      Particles<2> p;
      lattice_bed(p, 60, 10, -10 * dx, [a](Real x, Real y) { return y < trapezoid_surface(x, a); });
      const auto b = bed_profile(p, sand, x0, x0 + 56 * dx, dx);
      REQUIRE(b.size() == 28);
      const auto s = scour_depth(b, 0);  // paper coordinates: y0 = 0, the initial surface
      for (std::size_t k = 0; k < b.size(); ++k) {
        CAPTURE(k, b.x[k]);
        CHECK(std::abs(s[k] - (-trapezoid_surface(b.x[k], a))) <= dx / 2 + 1e-12);
      }
      const auto m = max_scour(b, 0, 0, 1);
      CHECK(m.columns == 28);
      CHECK(m.no_bed == 0);
      CHECK(std::abs(m.depth - 5 * dx) <= dx / 2);
      CHECK(m.x >= a);
      CHECK(m.x <= a + 10 * dx);
    }
}

TEST_CASE("suspended sediment above a gap, water and walls leave the flat profile unchanged",
          "[bed_profile]") {
  Particles<2> p;
  flat_bed(p, 40, 8, 0);
  const auto clean = bed_profile(p, sand, 0, 40 * dx, dx);
  const Real surface = 8 * dx;
  // Water on the lattice, its first row touching the bed; sand-phase walls (a wall carries the
  // phase it stands in for) under the floor and at the sides.
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) add(p, (i + 0.5) * dx, surface + (j + 0.5) * dx, water);
  for (int i = -3; i < 43; ++i)
    for (int j = -3; j < 30; ++j)
      if (i < 0 || i >= 40 || j < 0) add(p, (i + 0.5) * dx, (j + 0.5) * dx, sand, Kind::wall);
  // Suspended sand among the water particles, with at least 3 dx of clear water under each.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<Real> ux(0, 40 * dx), uy(surface + 3.5 * dx, surface + 19 * dx);
  const int suspended = 80;
  for (int k = 0; k < suspended; ++k) add(p, ux(rng), uy(rng), sand);
  const auto b = bed_profile(p, sand, 0, 40 * dx, dx);
  REQUIRE(b.size() == clean.size());
  Index counted = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    CHECK(b.y_bed[k] == clean.y_bed[k]);
    CHECK(b.n_bed[k] == clean.n_bed[k]);
    counted += b.n_suspended[k];
  }
  CHECK(counted == suspended);
}

TEST_CASE("columns scoured to the floor or empty are reported as having no bed", "[bed_profile]") {
  Particles<2> p;
  // Columns 5, 6, 7 (x in [10, 16) dx) scoured out: 5 is empty, 6 keeps two particles lying on
  // the floor, 7 a 2 x 2 clump floating 3 dx above it.
  lattice_bed(p, 40, 8, 0, [](Real x, Real) { return x < 10 * dx || x > 16 * dx; });
  add(p, 12.5 * dx, 0.5 * dx, sand);
  add(p, 13.5 * dx, 0.5 * dx, sand);
  for (Real x : {14.5 * dx, 15.5 * dx})
    for (Real y : {3.5 * dx, 4.5 * dx}) add(p, x, y, sand);
  const Real surface = 8 * dx;
  SECTION("default options: the clump is taken for a bed") {
    const auto b = bed_profile(p, sand, 0, 40 * dx, dx);
    for (std::size_t k : {5, 6}) {
      CHECK_FALSE(b.has_bed(k));
      CHECK(b.n_bed[k] == 0);
      CHECK(std::isnan(b.y_bed[k]));
    }
    CHECK(b.n_suspended[5] == 0);
    CHECK(b.n_suspended[6] == 2);  // one layer on the floor is fewer than min_particles
    CHECK(b.has_bed(7));
    CHECK(b.y_bed[7] == 4.5 * dx + dx / 2);
  }
  SECTION("with the floor given, the floating clump is no bed") {
    BedProfileOptions opt;
    opt.y_floor = 0;
    const auto b = bed_profile(p, sand, 0, 40 * dx, dx, opt);
    for (std::size_t k = 0; k < b.size(); ++k) {
      CAPTURE(k);
      const bool scoured = k >= 5 && k <= 7;
      CHECK(b.has_bed(k) == !scoured);
      if (!scoured) CHECK(b.y_bed[k] == 7.5 * dx + dx / 2);
    }
    CHECK(b.n_suspended[7] == 4);
    const auto s = scour_depth(b, surface);
    for (std::size_t k : {5, 6, 7}) CHECK(std::isnan(s[k]));  // never a scour depth of 8 dx or 0
    // Over the whole bed the deepest scour with a bed is 0, and the window says three columns
    // had none: the true maximum may be deeper.
    const auto all = max_scour(b, surface, 0, 1);
    CHECK(all.columns == 20);
    CHECK(all.no_bed == 3);
    CHECK(std::abs(all.depth) < 1e-15);
    const auto hole = max_scour(b, surface, 10 * dx, 16 * dx);
    CHECK(hole.columns == 3);
    CHECK(hole.no_bed == 3);
    CHECK(std::isnan(hole.depth));
    CHECK(std::isnan(hole.x));
  }
}

TEST_CASE("jittered lattice: the flat surface within 0.25 dx", "[bed_profile]") {
  // Each particle moved by a random vector of length up to 0.2 dx. The surface particles are
  // then at most 0.2 dx off the nominal top row, and the line through them, evaluated inside
  // their x-span, is a weighted mean of their heights (weights in [0, 1] for two samples, nearly
  // so for more): 0.2 dx, and 0.05 dx of margin for the slightly negative weights of three or
  // more samples. Measured over 50 seeds and four column offsets: at most 0.199 dx.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(0, 1);
    Particles<2> p;
    for (int i = 0; i < 60; ++i)
      for (int j = 0; j < 10; ++j) {
        const Real r = 0.2 * dx * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);  // uniform in a disc
        add(p, (i + 0.5) * dx + r * std::cos(phi), (j + 0.5) * dx + r * std::sin(phi), sand);
      }
    for (const Real shift : {0.0, 0.3 * dx, 0.5 * dx}) {
      CAPTURE(seed, shift);
      const auto b = bed_profile(p, sand, 2 * dx + shift, 58 * dx + shift, dx);
      for (std::size_t k = 0; k < b.size(); ++k) {
        CAPTURE(k);
        REQUIRE(b.has_bed(k));
        CHECK(b.n_suspended[k] == 0);  // no gap opened inside the bed
        CHECK(std::abs(b.y_bed[k] - 10 * dx) <= 0.25 * dx);
      }
    }
  }
}

TEST_CASE("a column's bed height does not depend on the window it is extracted in",
          "[bed_profile]") {
  // The end columns of a window see the particles one column beyond it, as interior ones do.
  Particles<2> p;
  const Real a = 20.25 * dx;
  lattice_bed(p, 60, 10, -10 * dx, [a](Real x, Real y) { return y < trapezoid_surface(x, a); });
  const auto full = bed_profile(p, sand, 0, 60 * dx, dx);
  for (int first : {8, 10, 13}) {  // windows of 5 columns starting inside the hole's slopes
    CAPTURE(first);
    const auto part = bed_profile(p, sand, 2 * first * dx, 2 * (first + 5) * dx, dx);
    REQUIRE(part.size() == 5);
    for (std::size_t k = 0; k < 5; ++k)
      CHECK(part.y_bed[k] == Approx(full.y_bed[first + k]).margin(1e-12));  // round-off of x_c
  }
}

TEST_CASE("a reused workspace and profile allocate nothing after the first call", "[bed_profile]") {
  Particles<2> p;
  flat_bed(p, 40, 8, 0);
  BedProfile b;
  BedProfileWorkspace ws;
  bed_profile(p, sand, 0, 40 * dx, dx, b, ws);
  const void* data[] = {b.x.data(), b.y_bed.data(), b.n_bed.data(), b.n_suspended.data(),
                        ws.entries.data()};
  // Erode the bed a little: fewer particles, the same columns.
  p.erase_if([&](Index i) { return p.x[i][0] > 20 * dx && p.x[i][1] > 6 * dx; });
  bed_profile(p, sand, 0, 40 * dx, dx, b, ws);
  const void* again[] = {b.x.data(), b.y_bed.data(), b.n_bed.data(), b.n_suspended.data(),
                         ws.entries.data()};
  for (int f = 0; f < 5; ++f) CHECK(again[f] == data[f]);
  const auto fresh = bed_profile(p, sand, 0, 40 * dx, dx);
  for (std::size_t k = 0; k < b.size(); ++k) CHECK(b.y_bed[k] == fresh.y_bed[k]);
  CHECK(b.y_bed[15] == 5.5 * dx + dx / 2);
}

TEST_CASE("bed_profile rejects meaningless arguments", "[bed_profile]") {
  Particles<2> p;
  flat_bed(p, 4, 4, 0);
  BedProfileOptions narrow, wide_cover;
  narrow.width_dx = 0.5;
  wide_cover.cover_half_width_dx = 1;
  CHECK_THROWS_AS(bed_profile(p, sand, 0, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(bed_profile(p, sand, 1, 0, dx), std::invalid_argument);
  CHECK_THROWS_AS(bed_profile(p, sand, 0, 1, dx, narrow), std::invalid_argument);
  CHECK_THROWS_AS(bed_profile(p, sand, 0, 1, dx, wide_cover), std::invalid_argument);
}
