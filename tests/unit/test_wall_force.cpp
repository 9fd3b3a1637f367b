// Force of the fluid on a wall object (sph/diag/wall_force.hpp): a plate submerged in still water
// feels its buoyancy, rho g times its volume, upward, and no drag (Archimedes).
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <sph/diag/wall_force.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

/// Still water 0.6 m deep in a 1 m tank around a plate [x0, x1] x [0.2, 0.3] (wall rectangle).
std::string tank_with_plate(Real x0, Real x1) {
  return fmt::format(R"(
[domain]
min = [-0.1, -0.1]
max = [1.1, 0.8]
[time]
end = 0.3
[discretisation]
dx = 0.01
[numerics]
artificial_viscosity = 0.02
[phases.water]
c0 = 20.0
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [1.0, 0.2]
[[blocks]]
phase = "water"
min = [0.0, 0.3]
max = [1.0, 0.6]
[[blocks]]
phase = "water"
min = [0.0, 0.2]
max = [{0}, 0.3]
[[blocks]]
phase = "water"
min = [{1}, 0.2]
max = [1.0, 0.3]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [1.0, 0.7]
[[walls]]
shape = "rectangle"
min = [{0}, 0.2]
max = [{1}, 0.3]
)",
                     x0, x1);
}

/// Force [N/m] on the plate in the hydrostatic state: every particle at the density of the 0.6 m
/// column (the stacked-block start would put the water under the plate 0.1 m of head short: it
/// does not know the plate is not water). Stepping adds acoustic ringing of +-15% at alpha = 0.02,
/// which says nothing about the diagnostic.
Vec2 plate_force(Real x0, Real x1) {
  const auto cfg = parse_scene_config(tank_with_plate(x0, x1), "plate", {});
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  auto& p = sim.particles();
  const Tait& eos = sim.model().eos[0];
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) {
      p.rho[i] = eos.density(1000 * 9.81 * (0.6 - p.x[i][1]));
      p.m[i] = p.rho[i] * 0.01 * 0.01;
    }
  sim.compute_rates();
  return wall_force(sim.grid(), sim.particles(), sim.kernel(), sim.model(), wall_group(cfg, 1));
}

}  // namespace

TEST_CASE("a submerged plate feels its buoyancy and no drag", "[diag]") {
  const Real rho_g_t = 1000 * 9.81 * 0.1;  // buoyancy per metre of plate length
  const Vec2 f4 = plate_force(0.3, 0.7), f6 = plate_force(0.2, 0.8);
  fmt::print(
      "submerged plate: lift {:.1f} N/m (L = 0.4 m, buoyancy {:.1f}), {:.1f} N/m (L = 0.6 m, "
      "{:.1f}), drag {:.2e} / {:.2e} N/m; lift difference {:.1f} N/m against {:.1f}\n",
      f4[1], rho_g_t * 0.4, f6[1], rho_g_t * 0.6, f4[0], f6[0], f6[1] - f4[1], rho_g_t * 0.2);
  // Pressure near walls is within ~1-2% of hydrostatic (tests/validation/test_hydrostatic.cpp):
  // Archimedes within 2% for each length and for their difference (which cancels the ends).
  CHECK(f4[1] == Approx(rho_g_t * 0.4).epsilon(0.02));
  CHECK(f6[1] == Approx(rho_g_t * 0.6).epsilon(0.02));
  CHECK(f6[1] - f4[1] == Approx(rho_g_t * 0.2).epsilon(0.02));
  CHECK(std::abs(f4[0]) < 1e-3 * rho_g_t * 0.4);  // symmetric: no drag
  CHECK(std::abs(f6[0]) < 1e-3 * rho_g_t * 0.6);
}
