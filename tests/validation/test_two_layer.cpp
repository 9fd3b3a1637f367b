// Two fluids at rest: a heavy layer (rho0 = 1800 kg/m^3, 0.15 m) under water (0.25 m) in a tank.
// The pressure is continuous across the interface and hydrostatic in each layer within 3% away
// from the free surface; the layers do not interpenetrate beyond a particle spacing; mass per
// phase is exact. Walls take the phase of the fluid that touches them.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

#include "pressure_profile.hpp"

using namespace sph;

TEST_CASE("two-layer hydrostatic tank: heavy fluid under water",
          "[validation][hydrostatic][multiphase]") {
  const auto cfg = parse_scene_config(R"(
[domain]
min = [-0.05, -0.05]
max = [0.35, 0.5]
[time]
end = 1.0
[discretisation]
dx = 0.01
[numerics]
artificial_viscosity = 0.1
[phases.water]
rho0 = 1000.0
c0 = 20.0
[phases.heavy]
rho0 = 1800.0
c0 = 20.0
dynamic_viscosity = 1.0e-3
[[blocks]]
phase = "heavy"
min = [0.0, 0.0]
max = [0.3, 0.15]
[[blocks]]
phase = "water"
min = [0.0, 0.15]
max = [0.3, 0.4]
[[walls]]
min = [0.0, 0.0]
max = [0.3, 0.45]
)",
                                      "two-layer test scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto& p = sim.particles();
  const auto b0 = fluid_budget(p, 2, sim.model().gravity);
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto b1 = fluid_budget(p, 2, sim.model().gravity);
  const Real g = 9.81, Hi = 0.15, Hw = 0.4, dx = 0.01;
  auto p_exact = [&](Real y) {
    return y >= Hi ? 1000 * g * (Hw - y) : 1000 * g * (Hw - Hi) + 1800 * g * (Hi - y);
  };
  Index mixed = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real y = p.x[i][1];
    if (p.phase[i] == 1 && y > Hi + dx) ++mixed;  // heavy above the interface
    if (p.phase[i] == 0 && y < Hi - dx) ++mixed;  // water below it
  }
  const Real worst = test::worst_layer_error(p, Hw, dx, p_exact);
  fmt::print(
      "two-layer tank at t = {} s: worst layer pressure error {:.4f}, {} particles across the "
      "interface, "
      "mass water {:.9g} -> {:.9g}, heavy {:.9g} -> {:.9g} kg/m\n",
      sim.time(), worst, mixed, b0.mass[0], b1.mass[0], b0.mass[1], b1.mass[1]);
  CHECK(worst < 0.03);
  CHECK(mixed == 0);
  CHECK(b1.fluid == b0.fluid);
  CHECK(b1.mass[0] == Approx(b0.mass[0]).epsilon(1e-14));
  CHECK(b1.mass[1] == Approx(b0.mass[1]).epsilon(1e-14));
}
