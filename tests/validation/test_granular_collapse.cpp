// Dry granular column collapse on a rough floor (configs/granular_collapse.toml at L0/25, the
// resolution at which the explicit runs fall inside the laws), Drucker-Prager (plane strain) + HBP
// with the viscosity cap 2000 Pa s, integrated with the implicit viscous solve
// (implicit_excess) at cfl = 0.05, where its runouts are within 0.75 dx of the explicit scheme's
// (docs/validation.md, "Implicit viscosity"): the explicit viscous step at that cap is 2.5e-6 s and
// would take 40 min. Asserted: each column comes to rest, mass is exact, the runout grows with the
// aspect ratio a, and the runout (L_inf - L0)/L0 lies inside the 2D laws of Lube et al. (2005)
// and Lajeunesse et al. (2005), between 1.2 a (short columns) and 1.9 a^(2/3) (tall ones), to
// within one particle spacing (the resolution of the leading-particle runout).
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

TEST_CASE("granular collapse at L0/25 (implicit viscosity): at rest, runouts inside the laws",
          "[validation][granular][implicit]") {
  Real last_runout = 0;
  const Real L0 = 0.1, dx = L0 / 25, end = 1.2;
  for (Real a : {0.5, 1.0, 2.0}) {
    // The tank and domain of `validate granular_collapse`: 1.5x the larger law past the column.
    const Real lo = std::min(1.2 * a, 1.9 * std::pow(a, 2.0 / 3)),
               hi = std::max(1.2 * a, 1.9 * std::pow(a, 2.0 / 3));
    const Real tank_x = std::ceil(L0 * (1 + 1.5 * hi) / 0.05) * 0.05, tank_y = a * L0 + 0.02;
    const auto cfg = load_scene_config(
        std::string(SPH_SOURCE_DIR) + "/configs/granular_collapse.toml",
        {fmt::format("discretisation.dx={}", dx), fmt::format("blocks[0].max=[{}, {}]", L0, a * L0),
         fmt::format("walls[0].max=[{}, {}]", tank_x, tank_y), "domain.min=[-0.1, -0.1]",
         fmt::format("domain.max=[{}, {}]", tank_x + 0.1, tank_y + 0.1),
         "phases.sand.viscosity_cap=2000.0", fmt::format("time.end={}", end),
         "numerics.viscous_integration=\"implicit_excess\"", "numerics.cfl=0.05"});
    Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
    REQUIRE(sim.model().implicit());
    const auto b0 = fluid_budget(sim.particles(), 1, sim.model().gravity);
    // At rest once the rms speed has stayed below 0.25% of sqrt(g H0) for three samples 0.05 s
    // apart (as validate does).
    const Real rest_speed = 0.0025 * std::sqrt(9.81 * a * L0);
    Real rms_speed = 0;
    int quiet = 0;
    for (int k = 1; k * 0.05 <= end + 1e-12 && quiet < 3; ++k) {
      while (sim.time() < k * 0.05) sim.step(k * 0.05);
      const auto b = fluid_budget(sim.particles(), 1, sim.model().gravity);
      rms_speed = std::sqrt(2 * b.kinetic / b.mass[0]);
      quiet = rms_speed < rest_speed ? quiet + 1 : 0;
    }
    const auto& p = sim.particles();
    const Real L_inf = leading_particle_x(p, 2 * dx) + dx / 2;
    Real H_inf = 0;
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i) && p.x[i][0] < dx) H_inf = std::max(H_inf, p.x[i][1] + dx / 2);
    const auto b = fluid_budget(p, 1, sim.model().gravity);
    const Real runout = (L_inf - L0) / L0;
    fmt::print(
        "granular collapse L0/25, a = {}: runout (L_inf - L0)/L0 = {:.3f} (laws {:.3f} ... "
        "{:.3f}), "
        "H_inf/L0 = {:.3f}, rms speed {:.2e} m/s at {:.2f} s, {} steps\n",
        a, runout, lo, hi, H_inf / L0, rms_speed, sim.time(), sim.steps());
    INFO("a = " << a << ", runout " << runout << " (laws " << lo << " ... " << hi << ")");
    CHECK(quiet >= 3);           // at rest before the end time
    CHECK(b.fluid == b0.fluid);  // no particle lost
    CHECK(b.mass[0] == Approx(b0.mass[0]).epsilon(1e-14));
    CHECK(runout > lo - dx / L0);
    CHECK(runout < hi + dx / L0);
    CHECK(runout > last_runout + dx / L0);  // longer runout for taller columns
    CHECK(H_inf < a * L0 + dx);             // the column has collapsed, not grown
    last_runout = runout;
  }
}
