// Implicit (backward-Euler) viscosity, numerics.viscous_integration = "implicit"
// (sph/terms/implicit_viscosity.hpp, docs/theory.md section 13):
//  - Poiseuille start-up (Morris et al. 1997, the case of test_poiseuille.cpp) at a fixed dt of 10x
//    and 100x the explicit viscous limit: steady centreline velocity within 1% and profile L2
//    error within 2% at 10x; the start-up error at both printed;
//  - Bingham channel flow (the case of test_bingham.cpp) at the CFL-limited dt: plug velocity
//    within 5% and plug edge within 2 dx of the analytic solution, and the plug velocity changes
//    by less than 2% as the viscosity cap goes from 1e2 to 1e5 mu_p;
//  - a saturated bed at rest under still water with a cap of 1e5 Pa s stays at rest at the acoustic
//    step (the 20 s run and the creep against the cap are in docs/validation.md);
//  - the time step no longer carries the viscous limit of the implicit phases.
#include <fmt/core.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

#include "channel_flows.hpp"

using namespace sph;
using namespace sph::test;

TEST_CASE("implicit viscosity: Poiseuille start-up at 10x and 100x the explicit viscous step",
          "[validation][implicit]") {
  const Real h = 1.3 * kL / 30, dt_visc = 0.125 * h * h / kNu;
  // The symplectic scheme at 10x and 100x; the leapfrog (whose second kick is the solve) at 10x.
  for (const auto& [factor, integrator] :
       {std::pair{10.0, "symplectic"}, {100.0, "symplectic"}, {10.0, "leapfrog"}}) {
    // c0 such that the acoustic step 0.2 h / c0 stays above dt (Mach 2e-3 at 100x).
    const Real dt = factor * dt_visc, c0 = std::min(0.002, 0.2 * h / (2 * dt));
    const auto cfg = poiseuille_scene(
        fmt::format("time_step = \"fixed\"\ndt = {}\nviscous_integration = \"implicit\"\n"
                    "integrator = \"{}\"",
                    dt, integrator),
        c0);
    Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
    REQUIRE(sim.model().implicit());
    const auto& p = sim.particles();
    for (Real t_check : {0.05, 0.2, 1.0}) {
      while (sim.time() < t_check - 1e-12) sim.step(t_check);
      const Real err = poiseuille_error(p, sim.time());
      fmt::print(
          "implicit Poiseuille, {}, dt = {:.0f} x explicit ({:.3g} s): t = {:.2f} s, relative L2 "
          "error {:.4f}, {} BiCGStab iterations in the last step\n",
          integrator, factor, dt, sim.time(), err, sim.viscous_solve().iterations);
      if (factor == 10 && t_check == 1.0) CHECK(err < 0.02);
    }
    Real umax = 0;
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i)) umax = std::max(umax, p.v[i][0]);
    const Real u_c = kF * kL * kL / (8 * kNu);
    fmt::print(
        "implicit Poiseuille, {}, {:.0f}x: centreline {:.5e} m/s (analytic {:.5e}, {:+.2f}%)\n",
        integrator, factor, umax, u_c, 100 * (umax / u_c - 1));
    if (factor == 10) CHECK(umax == Approx(u_c).epsilon(0.01));
  }
}

namespace {

struct BinghamRun {
  BinghamProfile profile;
  long steps;
  double iterations_per_step;
  DtLimit limit;
};

/// The Bingham channel (channel_flows.hpp) with Papanastasiou's m [s] and the cap cap_over_mu x
/// mu_p, the implicit solve and the CFL-limited step, to 0.6 s.
BinghamRun bingham(Real m, Real cap_over_mu) {
  const auto cfg = bingham_scene(m, cap_over_mu, "viscous_integration = \"implicit\"");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  while (sim.time() < 0.6) sim.step(0.6);
  const auto& t = sim.viscous_totals();
  return {bingham_profile(sim.particles()), sim.steps(),
          t.solves ? static_cast<double>(t.iterations) / t.solves : 0.0, sim.last_limit()};
}

}  // namespace

TEST_CASE("implicit viscosity: Bingham plug independent of the viscosity cap",
          "[validation][implicit][bingham]") {
  // m = 1e4 s (test_bingham.cpp): the HBP viscosity itself stays below K + m tau_y = 201 mu_p, so
  // only the 1e2 cap binds; m = 1e6 s: below 2e4 mu_p, so the caps 1e2, 1e3 and 1e4 bind.
  const Real dx = 1e-3 / 20;
  for (Real m : {1e4, 1e6}) {
    Real lo = 1e300, hi = 0;
    for (Real cap : {1e2, 1e3, 1e4, 1e5}) {
      const auto run = bingham(m, cap);
      const auto& r = run.profile;
      fmt::print(
          "implicit Bingham, m = {:.0e} s, cap {:.0e} mu_p: plug velocity {:.4e} m/s ({:+.2f}% "
          "against the analytic), plug edge {:+.2f} dx from the analytic, L2 {:.4f}; {} steps "
          "(limit {}), {:.1f} BiCGStab iterations per step\n",
          m, cap, r.u_plug, 100 * (r.u_plug / r.u_plug_exact - 1), (r.edge - r.y0) / dx, r.l2,
          run.steps, to_string(run.limit), run.iterations_per_step);
      CHECK(r.u_plug == Approx(r.u_plug_exact).epsilon(0.05));
      CHECK(std::abs(r.edge - r.y0) <= 2 * dx);
      CHECK(run.limit != DtLimit::viscous);  // the cap no longer sets the step
      lo = std::min(lo, r.u_plug);
      hi = std::max(hi, r.u_plug);
    }
    fmt::print(
        "implicit Bingham, m = {:.0e} s: plug velocity spread over caps 1e2 ... 1e5 mu_p: "
        "{:.2f}%\n",
        m, 100 * (hi / lo - 1));
    CHECK(hi / lo - 1 < 0.02);
  }
}

TEST_CASE("implicit viscosity: saturated bed at rest with a stiff cap at the acoustic step",
          "[validation][implicit][sediment]") {
  // configs/bed_at_rest.toml with the cap at 1e5 Pa s (explicit viscous step 4e-7 s, 375x below
  // the acoustic one), 2 s: the bed stays at rest and the step is the acoustic one throughout.
  const auto cfg = load_scene_config(
      std::string(SPH_SOURCE_DIR) + "/configs/bed_at_rest.toml",
      {"numerics.viscous_integration=\"implicit_excess\"", "phases.sand.viscosity_cap=1e5"});
  constexpr int kSand = 1;
  const Real dx = cfg.discretisation.dx, H = 0.3, L = 0.4;
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto top = [&](const Particles<2>& p) {
    std::vector<Real> t(static_cast<std::size_t>(std::lround(L / dx)), -1);
    for (Index i = 0; i < p.size(); ++i) {
      if (!p.is_fluid(i) || p.phase[i] != kSand) continue;
      const auto k = static_cast<std::size_t>(std::clamp(p.x[i][0] / dx, Real(0), L / dx - 1));
      t[k] = std::max(t[k], p.x[i][1]);
    }
    return t;
  };
  const auto top0 = top(sim.particles());
  bool viscous_limited = false, converged = true;
  while (sim.time() < cfg.time.end) {
    sim.step(cfg.time.end);
    viscous_limited = viscous_limited || sim.last_limit() == DtLimit::viscous;
    converged = converged && sim.viscous_solve().converged;
  }
  CHECK(converged);
  const auto& p = sim.particles();
  Real vmax = 0, disp = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == kSand) vmax = std::max(vmax, p.v[i].norm());
  const auto top1 = top(p);
  for (std::size_t k = 0; k < top0.size(); ++k) disp = std::max(disp, std::abs(top1[k] - top0[k]));
  const auto& t = sim.viscous_totals();
  fmt::print(
      "implicit bed at rest, cap 1e5 Pa s, {} s: fastest sand particle {:.3e} m/s ({:.2e} sqrt(g "
      "H)), surface moved {:.3f} dx; {} steps, {:.1f} BiCGStab iterations per step (max {})\n",
      sim.time(), vmax, vmax / std::sqrt(9.81 * H), disp / dx, sim.steps(),
      static_cast<double>(t.iterations) / t.solves, t.max_iterations);
  CHECK(vmax < 1e-3 * std::sqrt(9.81 * H));
  CHECK(disp < 0.1 * dx);
  CHECK_FALSE(viscous_limited);
}
