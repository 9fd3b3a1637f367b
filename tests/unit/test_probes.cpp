// Probes (diag/probes.hpp): the Shepard-normalised kernel interpolation over fluid particles, on
// a lattice with known fields: constants exactly, a linear field exactly at a point of the
// lattice's symmetry and to second order elsewhere, half the kernel sum at a wall, nothing in air;
// the linear (moving least squares) interpolation exact for a linear field everywhere, a wall
// included; and the [[probes]] keys of a scene file.
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/diag/probes.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/config.hpp>

#include "config_test_helpers.hpp"

using namespace sph;

namespace {

/// Fluid on the lattice (i + 1/2) dx, j dx for y >= 0 up to 1 m x 1 m, walls below y < 0 (two
/// rows); p = 1000 + 200 x - 500 y [Pa], v = (1 + 2 y, -3 x) [m/s], rho = 1000, m = rho dx^2.
struct Lattice {
  Particles<2> p;
  Real dx = 0.02;
  Lattice() {
    const int n = static_cast<int>(std::lround(1 / dx));
    for (int j = -2; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec2 x((i + 0.5) * dx, (j + 0.5) * dx);
        p.push_back(x, Vec2(1 + 2 * x[1], -3 * x[0]), 1000, 1000 * dx * dx, 0,
                    j < 0 ? Kind::wall : Kind::fluid, 0);
        p.p.back() = 1000 + 200 * x[0] - 500 * x[1];
      }
  }
};

}  // namespace

TEST_CASE("a probe interpolates the fluid's fields with the kernel, Shepard-normalised",
          "[probes]") {
  const Lattice L;
  const CubicSpline<2> W(1.3 * L.dx);
  const std::vector<Vec2> points = {Vec2(0.513, 0.487), Vec2(0.5, 0.5), Vec2(0.5, 0.0),
                                    Vec2(0.5, 1.5)};
  const ProbeBins bins(L.p, points, W.support());
  const auto exact_p = [](const Vec2& x) { return 1000 + 200 * x[0] - 500 * x[1]; };

  // A point where the lattice is symmetric (a cell corner): the linear field exactly.
  const ProbeValue c = probe_value(L.p, W, bins, Vec2(0.5, 0.5));
  CHECK(c.p == Approx(exact_p(Vec2(0.5, 0.5))).epsilon(1e-12));
  CHECK(c.v[0] == Approx(2.0).epsilon(1e-12));
  CHECK(c.v[1] == Approx(-1.5).epsilon(1e-12));
  // A generic interior point: Shepard's error for a linear field is a small fraction of the
  // change over one spacing (measured 1e-4 of it); the kernel sum of a full lattice is ~1.
  const ProbeValue g = probe_value(L.p, W, bins, points[0]);
  const Real per_dx = std::hypot(200, 500) * L.dx;
  CHECK(std::abs(g.p - exact_p(points[0])) < 0.02 * per_dx);
  CHECK(g.kernel_sum == Approx(1).margin(0.01));
  CHECK(g.neighbours > 10);

  // On the wall surface y = 0: fluid above only, half the kernel sum, and the fluid's mean
  // pressure of its first layers (about half a support above the wall).
  const ProbeValue w = probe_value(L.p, W, bins, points[2]);
  CHECK(w.kernel_sum == Approx(0.5).margin(0.03));
  CHECK(w.p < exact_p(points[2]));
  CHECK(w.p > exact_p(Vec2(0.5, W.support())));

  // In air: no neighbours, no value.
  const ProbeValue a = probe_value(L.p, W, bins, points[3]);
  CHECK(a.neighbours == 0);
  CHECK(a.kernel_sum == 0);
  CHECK(std::isnan(a.p));
}

TEST_CASE("a linear probe is exact for linear fields, inside the fluid and on a wall", "[probes]") {
  const Lattice L;
  const CubicSpline<2> W(1.3 * L.dx);
  const std::vector<Vec2> points = {Vec2(0.513, 0.487), Vec2(0.5, 0.0), Vec2(0.0071, 0.0033),
                                    Vec2(0.5, 1.5)};
  const ProbeBins bins(L.p, points, W.support());
  const auto exact_p = [](const Vec2& x) { return 1000 + 200 * x[0] - 500 * x[1]; };
  for (const Vec2& x : {points[0], points[1]}) {
    const ProbeValue q = probe_value(L.p, W, bins, x, ProbeInterpolation::linear);
    CAPTURE(x.transpose());
    // Exact up to round-off of the fit (1e-12 of the 1000 Pa level).
    CHECK(q.p == Approx(exact_p(x)).epsilon(1e-12));
    CHECK(q.v[0] == Approx(1 + 2 * x[1]).epsilon(1e-12));
    CHECK(q.v[1] == Approx(-3 * x[0]).epsilon(1e-12));
    CHECK(q.kernel_sum == Approx(probe_value(L.p, W, bins, x).kernel_sum).epsilon(1e-15));
  }
  // On the wall the Shepard value is about rho g h low in hydrostatics; here the linear one is
  // exact where Shepard misses by a sizeable part of the change over a support.
  const ProbeValue s = probe_value(L.p, W, bins, points[1]);
  CHECK(exact_p(points[1]) - s.p > 0.1 * 500 * W.support());
  // In the corner between the wall and the lattice's left edge (x < dx/2) there are still enough
  // neighbours on two sides: the fit holds.
  const ProbeValue c = probe_value(L.p, W, bins, points[2], ProbeInterpolation::linear);
  CHECK(c.p == Approx(exact_p(points[2])).epsilon(1e-12));
  // In air: nothing to fit, no value.
  const ProbeValue a = probe_value(L.p, W, bins, points[3], ProbeInterpolation::linear);
  CHECK(a.neighbours == 0);
  CHECK(std::isnan(a.p));
}

TEST_CASE("a linear probe reached by a single row of fluid falls back to Shepard", "[probes]") {
  // One horizontal row of particles: the offsets do not span y, the fit is singular.
  Particles<2> p;
  const Real dx = 0.02;
  for (int i = 0; i < 20; ++i) {
    p.push_back(Vec2((i + 0.5) * dx, 0.1), Vec2(1, 0), 1000, 1000 * dx * dx, 0, Kind::fluid, 0);
    p.p.back() = 100.0 * i;
  }
  const CubicSpline<2> W(1.3 * dx);
  const std::vector<Vec2> points = {Vec2(0.2, 0.11)};
  const ProbeBins bins(p, points, W.support());
  const ProbeValue lin = probe_value(p, W, bins, points[0], ProbeInterpolation::linear);
  const ProbeValue she = probe_value(p, W, bins, points[0]);
  REQUIRE(she.neighbours >= 6);
  CHECK(lin.p == she.p);
  CHECK(lin.v == she.v);
}

TEST_CASE("[[probes]]: a point or a line of points, named, inside the domain", "[probes][config]") {
  const std::string base = test::kMinimal;  // domain [0, 2] x [0, 1] m
  const auto cfg = parse_scene_config(base + R"(
[[probes]]
start = [0.2, 0.2]
[[probes]]
name = "line"
start = [0.1, 0.3]
end = [0.5, 0.3]
count = 5
interval = 0.1
interpolation = "linear"
)",
                                      "probes");
  REQUIRE(cfg.probes.size() == 2);
  CHECK(cfg.probes[0].name == "probe_0");
  CHECK(cfg.probes[0].point(0) == Vec2(0.2, 0.2));
  CHECK(cfg.probes[0].interval == 0.01);
  CHECK(cfg.probes[0].interpolation == "shepard");
  CHECK(cfg.probes[1].interpolation == "linear");
  CHECK(cfg.probes[1].point(2).isApprox(Vec2(0.3, 0.3)));
  CHECK(cfg.probes[1].point(4) == Vec2(0.5, 0.3));
  const auto bad = [&](const std::string& t) { return parse_scene_config(base + t, "probes"); };
  CHECK_THROWS_WITH(bad("[[probes]]\nstart = [3, 0.5]\n"),
                    Catch::Contains("probes[0].start") && Catch::Contains("outside the domain"));
  CHECK_THROWS_WITH(bad("[[probes]]\nstart = [0.2, 0.2]\ncount = 3\n"),
                    Catch::Contains("probes[0].end"));
  CHECK_THROWS_WITH(bad("[[probes]]\nname = \"a b\"\nstart = [0.2, 0.2]\n"),
                    Catch::Contains("letters, digits"));
  CHECK_THROWS_WITH(
      bad("[[probes]]\nname = \"a\"\nstart = [0.2, 0.2]\n[[probes]]\nname = \"a\"\nstart = [0.3, "
          "0.3]\n"),
      Catch::Contains("unique"));
  CHECK_THROWS_WITH(bad("[[probes]]\nstart = [0.2, 0.2]\ninterval = 0\n"),
                    Catch::Contains("probes[0].interval"));
  CHECK_THROWS_WITH(bad("[[probes]]\nstart = [0.2, 0.2]\ninterpolation = \"mls\"\n"),
                    Catch::Contains("probes[0].interpolation") && Catch::Contains("linear"));
}
