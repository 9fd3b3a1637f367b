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

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

constexpr Real nu = 1e-6, L = 1e-3, F = 1e-4;

Real poiseuille(Real z, Real t) {
  Real u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const Real k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * z / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

SceneConfig channel(Real dt, Real c0, const std::string& integration) {
  return parse_scene_config(fmt::format(R"(
[domain]
min = [0.0, -0.0002]
max = [0.0004, 0.0012]
periodic_x = true
[time]
end = 1.0
[gravity]
g = [1.0e-4, 0.0]
[discretisation]
dx = {dx}
h_over_dx = 1.3
kernel = "cubic_spline"
[numerics]
density_diffusion = "none"
time_step = "fixed"
dt = {dt}
viscous_integration = "{integration}"
[phases.water]
rho0 = 1000.0
c0 = {c0}
dynamic_viscosity = 1.0e-3
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.0004, 0.001]
hydrostatic = false
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [0.0004, 0.001]
open_top = false
)",
                                        fmt::arg("dx", L / 30), fmt::arg("dt", dt),
                                        fmt::arg("c0", c0), fmt::arg("integration", integration)),
                            "implicit Poiseuille scene");
}

Real profile_error(const Particles<2>& p, Real t) {
  Real num = 0, den = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real ue = poiseuille(p.x[i][1], t);
    num += (p.v[i][0] - ue) * (p.v[i][0] - ue);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST_CASE("implicit viscosity: Poiseuille start-up at 10x and 100x the explicit viscous step",
          "[validation][implicit]") {
  const Real h = 1.3 * L / 30, dt_visc = 0.125 * h * h / nu;
  for (Real factor : {10.0, 100.0}) {
    // c0 such that the acoustic step 0.2 h / c0 stays above dt (Mach 2e-3 at 100x).
    const Real dt = factor * dt_visc, c0 = std::min(0.002, 0.2 * h / (2 * dt));
    const auto cfg = channel(dt, c0, "implicit");
    Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
    REQUIRE(sim.model().implicit());
    const auto& p = sim.particles();
    for (Real t_check : {0.05, 0.2, 1.0}) {
      while (sim.time() < t_check - 1e-12) sim.step(t_check);
      const Real err = profile_error(p, sim.time());
      fmt::print(
          "implicit Poiseuille, dt = {:.0f} x explicit ({:.3g} s): t = {:.2f} s, relative L2 "
          "error {:.4f}, {} CG iterations in the last step\n",
          factor, dt, sim.time(), err, sim.viscous_solve().iterations);
      if (factor == 10 && t_check == 1.0) CHECK(err < 0.02);
    }
    Real umax = 0;
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i)) umax = std::max(umax, p.v[i][0]);
    const Real u_c = F * L * L / (8 * nu);
    fmt::print("implicit Poiseuille, {:.0f}x: centreline {:.5e} m/s (analytic {:.5e}, {:+.2f}%)\n",
               factor, umax, u_c, 100 * (umax / u_c - 1));
    if (factor == 10) CHECK(umax == Approx(u_c).epsilon(0.01));
  }
}

namespace {

struct BinghamResult {
  Real u_plug, edge, l2, u_plug_exact, y0;
  long steps;
  double iterations_per_step;
  DtLimit limit;
};

/// The Bingham channel of test_bingham.cpp (n = 1, tau_y = 0.4 G H, 20 particles across) with
/// Papanastasiou's m [s] and the viscosity cap `cap_over_mu` x mu_p, run to 0.6 s.
BinghamResult bingham(Real m, Real cap_over_mu, const std::string& integration) {
  const Real Lc = 1e-3, H = Lc / 2, rho = 1000, Fb = 1e-4, mu_p = 1e-3, G = rho * Fb;
  const Real eta0 = 0.4, tau_y = eta0 * G * H, dx = Lc / 20;
  const Real U = G * H * H / (2 * mu_p);
  const auto cfg = parse_scene_config(
      fmt::format(R"(
[domain]
min = [0.0, -0.0002]
max = [0.0004, 0.0012]
periodic_x = true
[time]
end = 0.6
[gravity]
g = [{F}, 0.0]
[discretisation]
dx = {dx}
[numerics]
density_diffusion = "none"
viscous_integration = "{integration}"
[phases.mud]
rho0 = {rho}
c0 = 0.002
rheology = "hbp"
dynamic_viscosity = {mu_p}
yield_criterion = "constant"
yield_stress = {tau_y}
papanastasiou_m = {m}
viscosity_cap = {cap}
[[blocks]]
phase = "mud"
min = [0.0, 0.0]
max = [0.0004, 0.001]
hydrostatic = false
[[walls]]
min = [0.0, 0.0]
max = [0.0004, 0.001]
open_top = false
)",
                  fmt::arg("F", Fb), fmt::arg("dx", dx), fmt::arg("rho", rho),
                  fmt::arg("mu_p", mu_p), fmt::arg("tau_y", tau_y),
                  fmt::arg("cap", cap_over_mu * mu_p), fmt::arg("m", m),
                  fmt::arg("integration", integration)),
      "implicit Bingham scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto& p = sim.particles();
  Real umax = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) umax = std::max(umax, p.v[i][0]);
  const Real u_plug = U * (1 - eta0) * (1 - eta0);
  Real edge = 0, num = 0, den = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real y = p.x[i][1], e = std::abs(y - H) / H;
    if (p.v[i][0] >= 0.98 * umax) edge = std::max(edge, std::abs(y - H));
    const Real ue = e <= eta0 ? u_plug : U * ((1 - e * e) - 2 * eta0 * (1 - e));
    num += (p.v[i][0] - ue) * (p.v[i][0] - ue);
    den += ue * ue;
  }
  const auto& t = sim.viscous_totals();
  return {umax,
          edge,
          std::sqrt(num / den),
          u_plug,
          eta0 * H,
          sim.steps(),
          t.solves ? static_cast<double>(t.iterations) / t.solves : 0.0,
          sim.last_limit()};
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
      const auto r = bingham(m, cap, "implicit");
      fmt::print(
          "implicit Bingham, m = {:.0e} s, cap {:.0e} mu_p: plug velocity {:.4e} m/s ({:+.2f}% "
          "against the analytic), plug edge {:+.2f} dx from the analytic, L2 {:.4f}; {} steps "
          "(limit {}), {:.1f} CG iterations per step\n",
          m, cap, r.u_plug, 100 * (r.u_plug / r.u_plug_exact - 1), (r.edge - r.y0) / dx, r.l2,
          r.steps, to_string(r.limit), r.iterations_per_step);
      CHECK(r.u_plug == Approx(r.u_plug_exact).epsilon(0.05));
      CHECK(std::abs(r.edge - r.y0) <= 2 * dx);
      CHECK(r.limit != DtLimit::viscous);  // the cap no longer sets the step
      lo = std::min(lo, r.u_plug);
      hi = std::max(hi, r.u_plug);
    }
    fmt::print("implicit Bingham, m = {:.0e} s: plug velocity spread over caps 1e2 ... 1e5 mu_p: "
               "{:.2f}%\n",
               m, 100 * (hi / lo - 1));
    CHECK(hi / lo - 1 < 0.02);
  }
}

TEST_CASE("implicit viscosity: saturated bed at rest with a stiff cap at the acoustic step",
          "[validation][implicit][sediment]") {
  // configs/bed_at_rest.toml with the cap at 1e5 Pa s (explicit viscous step 4e-7 s, 375x below
  // the acoustic one), 2 s: the bed stays at rest and the step is the acoustic one throughout.
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/bed_at_rest.toml",
                                     {"numerics.viscous_integration=\"implicit_excess\"",
                                      "phases.sand.viscosity_cap=1e5"});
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
      "H)), surface moved {:.3f} dx; {} steps, {:.1f} CG iterations per step (max {})\n",
      sim.time(), vmax, vmax / std::sqrt(9.81 * H), disp / dx, sim.steps(),
      static_cast<double>(t.iterations) / t.solves, t.max_iterations);
  CHECK(vmax < 1e-3 * std::sqrt(9.81 * H));
  CHECK(disp < 0.1 * dx);
  CHECK_FALSE(viscous_limited);
}
