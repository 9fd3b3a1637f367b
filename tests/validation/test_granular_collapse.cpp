// Dry granular column collapse on a rough floor (configs/granular_collapse.toml at L0/10),
// Drucker-Prager (plane strain) + HBP. Asserted: the deposit comes to rest, mass is exact, and the
// runout grows with the aspect ratio a. Printed, not yet asserted (the open part of the sediment
// issue, docs/validation.md): the runout (L_inf - L0)/L0 against the 2D laws of Lube et al.
// (2005) and Lajeunesse et al. (2005), 1.2 a (short columns) and 1.9 a^(2/3) (tall columns); at
// this resolution a = 1 matches, a = 0.5 and 2 fall about 20% short.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

TEST_CASE("granular collapse: the deposit comes to rest, runout grows with a",
          "[validation][granular]") {
  Real last_runout = 0;
  const Real L0 = 0.1, dx = 0.01;
  for (Real a : {0.5, 1.0, 2.0}) {
    const auto cfg = load_scene_config(
        std::string(SPH_SOURCE_DIR) + "/configs/granular_collapse.toml",
        {fmt::format("discretisation.dx={}", dx), fmt::format("blocks[0].max=[{}, {}]", L0, a * L0),
         "phases.sand.viscosity_cap=2000.0", "time.end=1.2"});
    Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
    const Real m0 = fluid_budget(sim.particles(), 1, sim.model().gravity).mass[0];
    while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
    const auto& p = sim.particles();
    const Real L_inf = leading_particle_x(p, 2 * dx) + dx / 2;
    Real H_inf = 0;
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i) && p.x[i][0] < dx) H_inf = std::max(H_inf, p.x[i][1] + dx / 2);
    const auto b = fluid_budget(p, 1, sim.model().gravity);
    const Real rms_speed = std::sqrt(2 * b.kinetic / b.mass[0]);
    const Real runout = (L_inf - L0) / L0;
    const Real lo = std::min(1.2 * a, 1.9 * std::pow(a, 2.0 / 3)),
               hi = std::max(1.2 * a, 1.9 * std::pow(a, 2.0 / 3));
    fmt::print(
        "granular collapse a = {}: runout (L_inf - L0)/L0 = {:.3f} (laws: 1.2 a = {:.3f}, 1.9 "
        "a^(2/3) = {:.3f}), "
        "H_inf/L0 = {:.3f}, H_inf/H0 = {:.3f}, rms speed at {} s = {:.2e} m/s\n",
        a, runout, 1.2 * a, 1.9 * std::pow(a, 2.0 / 3), H_inf / L0, H_inf / (a * L0), sim.time(),
        rms_speed);
    INFO("a = " << a << ", runout " << runout << " (laws " << lo << " ... " << hi << ")");
    CHECK(rms_speed < 1e-2 * std::sqrt(9.81 * a * L0));          // at rest: 1% of the fall speed
    CHECK(b.fluid == static_cast<Index>(std::lround(a * 100)));  // no particle lost
    CHECK(b.mass[0] == Approx(m0).epsilon(1e-14));
    CHECK(runout > last_runout + dx / L0);  // longer runout for taller columns
    CHECK(H_inf < a * L0 + dx);             // the column has collapsed, not grown
    last_runout = runout;
  }
}
