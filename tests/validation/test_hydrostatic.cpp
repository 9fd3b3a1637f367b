// Hydrostatic tank: after settling, the pressure along the depth follows rho0 g (H - y) within
// 3% away from the free surface (layer means, and the rms of the particle values); no particle
// crosses a wall; mass is conserved exactly.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>
#include <vector>

#include "pressure_profile.hpp"

using namespace sph;

namespace {

SceneConfig hydrostatic_scene(const std::string& boundary, const std::string& kernel,
                              const std::string& extra = "") {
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
artificial_viscosity = 0.1   # damps the start-up acoustic waves; the equilibrium does not depend on it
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
{}
)",
                                        kernel, boundary, extra),
                            "hydrostatic test scene");
}

struct TankResult {
  Index crossed = 0;  ///< fluid particles inside or beyond a wall
  Real worst_layer =
      0;  ///< worst |mean p - rho0 g (H - y)| / (rho0 g (H - y)) over layers 2 dx thick
  Real rms_particle = 0;  ///< rms of the particle relative errors
  Real worst_particle = 0;
  Real rms_speed = 0;  ///< [m/s]
  bool mass_exact = false;
};

template <class K>
TankResult settle_tank(const SceneConfig& cfg, const K& W) {
  Simulation<2, K> sim(cfg, W);
  const auto& p = sim.particles();
  const auto masses = [&] {  // the multiset of fluid masses: conserved exactly, whatever the order
    std::vector<Real> m;
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i)) m.push_back(p.m[i]);
    std::sort(m.begin(), m.end());
    return m;
  };
  const auto m0 = masses();
  const Real H = 0.4, rho0 = 1000, g = 9.81, dx = cfg.discretisation.dx;
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto b1 = fluid_budget(p, 1, sim.model().gravity);
  TankResult r;
  r.mass_exact = masses() == m0;  // bit for bit
  Real sq = 0;
  int counted = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Vec2& x = p.x[i];
    if (x[0] < 0 || x[0] > 0.3 || x[1] < 0) ++r.crossed;
    const Real depth = H - x[1];
    if (depth < 5 * dx) continue;  // away from the free surface
    const Real p_exact = rho0 * g * depth;
    const Real e = (p.p[i] - p_exact) / p_exact;
    sq += e * e;
    ++counted;
    r.worst_particle = std::max(r.worst_particle, std::abs(e));
  }
  r.worst_layer = test::worst_layer_error(p, H, dx, [&](Real y) { return rho0 * g * (H - y); });
  r.rms_particle = std::sqrt(sq / counted);
  r.rms_speed = std::sqrt(2 * b1.kinetic / b1.mass[0]);
  fmt::print(
      "hydrostatic ({}, {}, {}) at t = {} s: worst layer error {:.4f}, particle errors rms {:.4f} "
      "worst {:.4f}, "
      "rms speed {:.2e} m/s, {} particles crossed a wall\n",
      to_string(cfg.numerics.boundary), W.name, to_string(cfg.numerics.integrator), sim.time(),
      r.worst_layer, r.rms_particle, r.worst_particle, r.rms_speed, r.crossed);
  return r;
}

}  // namespace

TEST_CASE("hydrostatic tank with dummy-particle walls (Adami et al. 2012), either integrator",
          "[validation][hydrostatic][leapfrog]") {
  // The leapfrog (one force evaluation per step) must meet the same criteria and agree with the
  // symplectic scheme's errors to 1e-3, a thirtieth of the criterion (measured: 7e-5 and 3e-5).
  for (const char* kernel : {"wendland_c2", "cubic_spline"}) {
    auto cfg = hydrostatic_scene("adami", kernel);
    std::vector<TankResult> r;
    for (const Integrator it : {Integrator::symplectic, Integrator::leapfrog}) {
      cfg.numerics.integrator = it;
      r.push_back(
          with_kernel<2>(kernel, cfg.h(), [&](const auto& W) { return settle_tank(cfg, W); }));
      INFO("kernel " << kernel << ", " << to_string(it));
      CHECK(r.back().mass_exact);
      CHECK(r.back().crossed == 0);
      CHECK(r.back().worst_layer < 0.03);
      CHECK(r.back().rms_particle < 0.03);
      CHECK(r.back().rms_speed < 0.01 * std::sqrt(9.81 * 0.4));  // settled: 1% of the wave speed
    }
    fmt::print("hydrostatic {}: leapfrog - symplectic: worst layer {:+.5f}, rms particle {:+.5f}\n",
               kernel, r[1].worst_layer - r[0].worst_layer, r[1].rms_particle - r[0].rms_particle);
    CHECK(std::abs(r[1].worst_layer - r[0].worst_layer) < 1e-3);
    CHECK(std::abs(r[1].rms_particle - r[0].rms_particle) < 1e-3);
  }
}

TEST_CASE("hydrostatic tank with dynamic boundary particles holds the water",
          "[validation][hydrostatic]") {
  // DBC keeps the water in and mass exact; its pressure is biased low near the walls
  // (docs/validation.md gives the figure), so only containment is asserted here.
  const auto cfg = hydrostatic_scene("dynamic", "wendland_c2");
  const auto r = settle_tank(cfg, WendlandC2<2>(cfg.h()));
  CHECK(r.mass_exact);
  CHECK(r.crossed == 0);
}

TEST_CASE("hydrostatic tank: the [neighbors] speed options leave the pressure as it is",
          "[validation][hydrostatic]") {
  // The cell grid without the default Verlet list, with cells of half a support (5x5 stencil)
  // and a re-sort every 10 steps, or a Verlet list of another skin, sum the same pairs in
  // another order: the pressure errors against rho0 g (H - y) agree with the
  // default to round-off grown over the ~1,700 steps of the settling (1e-6 of the 3% criterion
  // and below).
  const auto run = [](const std::string& extra) {
    const auto cfg = hydrostatic_scene("adami", "wendland_c2", extra);
    return settle_tank(cfg, WendlandC2<2>(cfg.h()));
  };
  const auto base = run("");
  for (const char* extra :
       {"[neighbors]\nskin = 0", "[neighbors]\nskin = 0\ncells_per_support = 2\nsort_interval = 10",
        "[neighbors]\nskin = 0.4\ncells_per_support = 2"}) {
    INFO(extra);
    const auto fast = run(extra);
    CHECK(fast.mass_exact);
    CHECK(fast.crossed == 0);
    CHECK(fast.worst_layer < 0.03);
    CHECK(std::abs(fast.worst_layer - base.worst_layer) < 1e-8);
    CHECK(std::abs(fast.rms_particle - base.rms_particle) < 1e-8);
  }
}
