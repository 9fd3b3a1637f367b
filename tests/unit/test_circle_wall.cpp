// Circular walls ([[walls]] shape = "circle", a pipe): the rings of wall particles (count against
// the annulus area, the outer ring at radius - dx/2, spacing dx along each ring, radial normals),
// the hole they cut into fluid blocks (no fluid within radius + dx/2, the rest of the lattice
// intact) and the scene-file errors (radius, the disc outside the domain, missing keys, keys of
// another shape, a disc overlapping another wall).
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/scene/builder.hpp>
#include <sph/scene/lattice.hpp>

#include "config_test_helpers.hpp"

using namespace sph;
using sph::test::error_of;
using sph::test::parse;
using sph::test::require_contains;

namespace {

const Real kPi = std::acos(Real(-1));

/// kMinimal with its water block over [0, 2] x [0, 0.4] and a circle wall with `circle_keys`.
std::string pipe_scene(const std::string& circle_keys) {
  return sph::test::with("max = [0.5, 0.4]", "max = [2.0, 0.4]") +
         "[[walls]]\nshape = \"circle\"\n" + circle_keys;
}

/// A one-phase model (water, c0 = 20 m/s) at spacing dx, h = 1.3 dx.
Model<2> model_at(Real dx) {
  Model<2> m;
  m.eos.emplace_back(1000.0, 20.0);
  m.dx = dx;
  m.h = 1.3 * dx;
  return m;
}

}  // namespace

TEST_CASE("a circle wall is rings at radius - (k + 1/2) dx, dx apart, covering the annulus",
          "[circle]") {
  const Model<2> m = model_at(0.01);
  const Vec2 c(0.3, -0.2);
  const Real R = 0.05;
  Particles<2> p;
  p.enable_wall_velocity();
  add_wall_circle(p, m, c, R, 0, Vec2::Zero(), 4);
  const int layers = tank_layers(m.h, m.dx, 0);  // 3: cover 2h = 2.6 dx
  REQUIRE(layers == 3);
  // Annulus R - 3 dx ... R; each ring rounds its count to the nearest integer.
  const Real area = kPi * (R * R - std::pow(R - layers * m.dx, 2));
  CHECK(std::abs(p.size() * m.dx * m.dx - area) <= layers * m.dx * m.dx);
  Real r_max = 0;
  for (Index i = 0; i < p.size(); ++i) {
    CHECK(!p.is_fluid(i));
    CHECK(p.group[i] == 4);
    CHECK(p.m[i] == Approx(1000 * m.dx * m.dx));
    const Vec2 d = p.x[i] - c;
    const Real r = d.norm();
    r_max = std::max(r_max, r);
    // On a ring k: r = R - (k + 1/2) dx, normal radial outwards, depth R - r.
    const Real k = (R - r) / m.dx - 0.5;
    CHECK(std::abs(k - std::round(k)) < 1e-9);
    CHECK(p.wall_normal[i].isApprox(d / r, 1e-12));
    CHECK(p.wall_depth[i] == Approx(R - r).margin(1e-15));
  }
  CHECK(r_max == Approx(R - m.dx / 2).epsilon(1e-12));
  // Along the outer ring: round(2 pi r / dx) particles, so neighbours are dx apart within 5%.
  const Real r0 = R - m.dx / 2;
  const long n0 = std::lround(2 * kPi * r0 / m.dx);
  CHECK(2 * r0 * std::sin(kPi / n0) == Approx(m.dx).epsilon(0.05));
}

TEST_CASE("a circle wall thicker than its radius fills the disc, ending in a centre particle",
          "[circle]") {
  const Model<2> m = model_at(0.01);
  const Real R = 0.025;  // rings at 2 and 1 cm, then the centre
  Particles<2> p;
  add_wall_circle(p, m, Vec2::Zero(), R, 20, Vec2::Zero(), 1);
  const long ring2 = std::lround(2 * kPi * 0.02 / m.dx), ring1 = std::lround(2 * kPi * 0.01 / m.dx);
  CHECK(p.size() == ring2 + ring1 + 1);
  CHECK(p.x[p.size() - 1].norm() == 0);
  CHECK(p.size() * m.dx * m.dx == Approx(kPi * R * R).epsilon(0.05));
}

TEST_CASE("a circle wall cuts radius + dx/2 out of the blocks it overlaps, nothing more",
          "[circle][config]") {
  const auto cfg = parse(pipe_scene("center = [1.0, 0.2]\nradius = 0.1\n"));
  REQUIRE(cfg.walls.size() == 1);
  CHECK(cfg.walls[0].shape == WallShape::circle);
  CHECK(cfg.walls[0].radius == 0.1);
  const auto model = make_model(cfg);
  Particles<2> p;
  fill_particles(cfg, model, p);
  const Vec2 c(1.0, 0.2);
  const Real dx = 0.02, cut = 0.1 + dx / 2;
  // The lattice points of the block outside the cut: all of them, and only them.
  long expected = 0;
  for (int ky = 0; ky < 20; ++ky)
    for (int kx = 0; kx < 100; ++kx)
      if ((Vec2((kx + 0.5) * dx, (ky + 0.5) * dx) - c).norm() >= cut) ++expected;
  long fluid = 0, wall = 0;
  for (Index i = 0; i < p.size(); ++i) {
    const Real r = (p.x[i] - c).norm();
    if (p.is_fluid(i)) {
      ++fluid;
      CHECK(r >= cut);
    } else {
      ++wall;
      CHECK(r <= 0.1 - dx / 2 + 1e-12);
      CHECK(p.group[i] == wall_group(cfg, 0));
    }
  }
  CHECK(fluid == expected);
  CHECK(fluid < 20 * 100);
  CHECK(wall > 0);
  // The resolved configuration records the circle's keys.
  CHECK(cfg.resolved_json.find("\"radius\": 0.1") != std::string::npos);
}

TEST_CASE(
    "circle walls: radius > 0, the disc inside the domain, centre and radius required, no stray "
    "keys",
    "[circle][config]") {
  SECTION("radius <= 0") {
    const auto e = error_of(pipe_scene("center = [1.0, 0.2]\nradius = 0.0\n"));
    CHECK(e.file() == "scene.toml");
    CHECK(e.key() == "walls[0].radius");
    require_contains(e.what(), {"walls[0].radius = 0 m is out of range", "> 0 m"});
  }
  SECTION("the disc leaves the domain") {
    const auto e = error_of(pipe_scene("center = [1.0, 0.05]\nradius = 0.1\n"));
    CHECK(e.key() == "walls[0].radius");
    require_contains(
        e.what(), {"not inside the domain", "the radius must be <= 0.05 m", "center = [1, 0.05]"});
  }
  SECTION("radius missing") {
    const auto e = error_of(pipe_scene("center = [1.0, 0.2]\n"));
    CHECK(e.key() == "walls[0].radius");
    require_contains(e.what(), {"required key 'radius' is missing"});
  }
  SECTION("center missing") {
    const auto e = error_of(pipe_scene("radius = 0.1\n"));
    CHECK(e.key() == "walls[0].center");
  }
  SECTION("a rectangle still needs min and max") {
    const auto e =
        error_of(sph::test::kMinimal + "[[walls]]\nshape = \"rectangle\"\nmax = [2.0, 0.0]\n");
    CHECK(e.key() == "walls[0].min");
    require_contains(e.what(), {"required key 'min' is missing"});
  }
  SECTION("a key of the other shape is refused, not ignored") {
    const auto e = error_of(pipe_scene("center = [1.0, 0.2]\nradius = 0.1\nmin = [0.9, 0.1]\n"));
    CHECK(e.key() == "walls[0].min");
    require_contains(e.what(), {"walls[0].min is not a key of a circle wall", "center and radius"});
    const auto r = error_of(sph::test::kMinimal +
                            "[[walls]]\nshape = \"rectangle\"\nmin = [0.0, -0.1]\n"
                            "max = [2.0, 0.0]\nradius = 0.1\n");
    CHECK(r.key() == "walls[0].radius");
    require_contains(r.what(), {"walls[0].radius is not a key of a rectangle wall"});
  }
  SECTION("a circle overlapping another wall is refused; touching is allowed") {
    const std::string lid =
        "[[walls]]\nshape = \"rectangle\"\nmin = [0.0, 0.5]\nmax = [2.0, 0.6]\n";
    const auto e = error_of(pipe_scene("center = [1.0, 0.42]\nradius = 0.1\n") + lid);
    CHECK(e.key() == "walls[0].radius");
    require_contains(e.what(),
                     {"the circle walls[0]", "overlaps walls[1] (rectangle", "by 0.02 m"});
    CHECK_NOTHROW(parse(pipe_scene("center = [1.0, 0.4]\nradius = 0.1\n") + lid));
    const auto two =
        error_of(pipe_scene("center = [1.0, 0.2]\nradius = 0.1\n") +
                 "[[walls]]\nshape = \"circle\"\ncenter = [1.15, 0.2]\nradius = 0.1\n");
    require_contains(two.what(),
                     {"overlaps walls[1] (circle center = [1.15, 0.2], radius = 0.1", "by 0.05 m"});
  }
  SECTION("a rectangle overlapping a block is still refused") {
    const auto e =
        error_of(pipe_scene("center = [1.0, 0.2]\nradius = 0.1\n") +
                 "[[walls]]\nshape = \"rectangle\"\nmin = [0.5, 0.3]\nmax = [0.6, 0.5]\n");
    require_contains(e.what(), {"overlaps walls[1]"});
  }
}
