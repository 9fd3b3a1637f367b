// Start-up of plane Poiseuille flow (Morris, Fox & Zhu 1997): nu = 1e-6 m^2/s, L = 1 mm,
// F = 1e-4 m/s^2, periodic in x, no-slip walls. The velocity profile is compared with the
// analytic series during start-up and at steady state (peak 1.25e-5 m/s).
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

constexpr Real nu = 1e-6, L = 1e-3, F = 1e-4;

/// u(z, t) of plane Poiseuille start-up between plates at z = 0 and z = L.
Real poiseuille(Real z, Real t) {
  Real u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const Real k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * z / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

SceneConfig channel(const std::string& op) {
  // 30 particles across the channel, 12 along the period.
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
dx = {}
h_over_dx = 1.3
kernel = "cubic_spline"
[numerics]
density_diffusion = "none"
viscosity_operator = "{}"
[phases.water]
rho0 = 1000.0
c0 = 0.002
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
                                        L / 30, op),
                            "Poiseuille test scene");
}

/// L2 error of the SPH velocity against the series, relative to the L2 norm of the series.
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

void check_channel(const std::string& op) {
  const auto cfg = channel(op);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto& p = sim.particles();
  for (Real t_check : {0.05, 0.2, 1.0}) {
    while (sim.time() < t_check) sim.step(t_check);
    const Real err = profile_error(p, sim.time());
    fmt::print("Poiseuille ({}): t = {:.2f} s, relative L2 error {:.4f}\n", op, sim.time(), err);
    INFO("t = " << sim.time() << " s, relative L2 error " << err);
    CHECK(err < 0.05);
  }
  Real umax = 0, vy = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) {
      umax = std::max(umax, p.v[i][0]);
      vy = std::max(vy, std::abs(p.v[i][1]));
    }
  CHECK(umax == Approx(1.25e-5).epsilon(0.05));
  // The flow stays parallel. The nested strain-rate operator does not damp the odd-even (2 dx)
  // mode, which leaves transverse noise of ~1% of the peak (docs/theory.md); Morris's does.
  if (op == "morris") CHECK(vy < 0.001 * umax);
}

}  // namespace

TEST_CASE("Poiseuille start-up with the strain-rate viscous stress (seed eqs. 9-11)",
          "[validation][poiseuille]") {
  check_channel("strain_rate");
}

TEST_CASE("Poiseuille start-up with the Morris et al. (1997) laminar operator",
          "[validation][poiseuille]") {
  check_channel("morris");
}
