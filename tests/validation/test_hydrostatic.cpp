// Hydrostatic tank: after settling, p(y) = rho0 g (H - y) within 3% away from the free surface;
// no particle crosses a wall; mass is conserved exactly.
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

#include <catch2/catch.hpp>
#include <fmt/core.h>

using namespace sph;

namespace {

SceneConfig hydrostatic_scene(const std::string& boundary, const std::string& kernel) {
  return parse_scene_config(fmt::format(R"(
[domain]
min = [-0.05, -0.05]
max = [0.35, 0.5]
[time]
end = 1.0
[discretisation]
dx = 0.01
h_over_dx = 1.3
kernel = "{}"
[numerics]
boundary = "{}"
density_diffusion = "fourtakas"
delta = 0.1
[phases.water]
rho0 = 1000.0
c0 = 20.0
dynamic_viscosity = 1.0e-3
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.3, 0.4]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [0.3, 0.45]
)", kernel, boundary), "hydrostatic test scene");
}

template <class K>
void check_settled_tank(const SceneConfig& cfg, const K& W, Real tolerance) {
  Simulation<2, K> sim(cfg, W);
  const auto& p = sim.particles();
  const auto b0 = fluid_budget(p, 1, sim.model().gravity);
  const Real H = 0.4, rho0 = 1000, g = 9.81, dx = cfg.discretisation.dx;
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto b1 = fluid_budget(p, 1, sim.model().gravity);

  // Mass: exactly the same number, bit for bit.
  CHECK(b1.fluid == b0.fluid);
  CHECK(b1.mass[0] == b0.mass[0]);
  // No fluid particle inside or beyond a wall (walls occupy x < 0, x > 0.3, y < 0).
  Index crossed = 0;
  Real worst = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Vec2& x = p.x[i];
    if (x[0] < 0 || x[0] > 0.3 || x[1] < 0) ++crossed;
    const Real depth = H - x[1];
    if (depth < 5 * dx) continue;  // away from the free surface
    const Real p_exact = rho0 * g * depth;
    worst = std::max(worst, std::abs(p.p[i] - p_exact) / p_exact);
  }
  CHECK(crossed == 0);
  INFO("worst relative pressure error below 5 dx of depth: " << worst);
  CHECK(worst < tolerance);
  // Settled: no residual flow beyond 1% of sqrt(g H).
  CHECK(b1.max_speed < 0.01 * std::sqrt(g * H));
  fmt::print("hydrostatic ({}, {}): worst |p - rho0 g (H - y)| / (rho0 g (H - y)) = {:.4f}, max speed {:.2e} m/s\n",
             cfg.numerics.boundary, W.name, worst, b1.max_speed);
}

}  // namespace

TEST_CASE("hydrostatic tank with dummy-particle walls (Adami et al. 2012)", "[validation][hydrostatic]") {
  const auto cfg = hydrostatic_scene("adami", "wendland_c2");
  check_settled_tank(cfg, WendlandC2<2>(cfg.h()), 0.03);
}

TEST_CASE("hydrostatic tank with dynamic boundary particles, cubic spline", "[validation][hydrostatic]") {
  const auto cfg = hydrostatic_scene("dynamic", "cubic_spline");
  check_settled_tank(cfg, CubicSpline<2>(cfg.h()), 0.03);
}
