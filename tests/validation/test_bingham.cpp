// Bingham plane Poiseuille flow: a Herschel-Bulkley-Papanastasiou phase (n = 1, constant yield
// stress, m = 1e4 s, viscosity capped at 100 mu_p) driven by a body force between no-slip
// plates, 20 particles across, run to steady state (0.6 s, about 6 viscous times L^2/(pi^2 nu)).
// Analytic (half-width H, gradient G = rho F, plastic viscosity mu_p, plug half-width y0 = tau_y /
// G, eta = |y - H|/H):
//   u / (G H^2 / (2 mu_p)) = (1 - eta^2) - 2 eta0 (1 - eta)  outside the plug, (1 - eta0)^2 inside.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

TEST_CASE("Bingham channel flow: plug velocity and plug width", "[validation][bingham]") {
  const Real L = 1e-3, H = L / 2, rho = 1000, F = 1e-4, mu_p = 1e-3, G = rho * F;
  const Real eta0 = 0.4, tau_y = eta0 * G * H, dx = L / 20;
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
[phases.mud]
rho0 = {rho}
c0 = 0.002
rheology = "hbp"
dynamic_viscosity = {mu_p}
yield_criterion = "constant"
yield_stress = {tau_y}
papanastasiou_m = 1.0e4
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
                  fmt::arg("F", F), fmt::arg("dx", dx), fmt::arg("rho", rho),
                  fmt::arg("mu_p", mu_p), fmt::arg("tau_y", tau_y), fmt::arg("cap", 100 * mu_p)),
      "Bingham test scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto& p = sim.particles();
  Real umax = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) umax = std::max(umax, p.v[i][0]);
  const Real u_plug = U * (1 - eta0) * (1 - eta0);
  // The plug: particles within 2% of the peak velocity; its edge is their largest |y - H|. (The
  // capped viscosity 100 mu_p lets the plug itself bend by 0.45% of its velocity; the analytic
  // profile falls 2.8% below the plug one particle spacing outside it.)
  Real edge = 0, num = 0, den = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real y = p.x[i][1], e = std::abs(y - H) / H;
    if (p.v[i][0] >= 0.98 * umax) edge = std::max(edge, std::abs(y - H));
    const Real ue = e <= eta0 ? u_plug : U * ((1 - e * e) - 2 * eta0 * (1 - e));
    num += (p.v[i][0] - ue) * (p.v[i][0] - ue);
    den += ue * ue;
  }
  const Real l2 = std::sqrt(num / den);
  fmt::print(
      "Bingham channel: plug velocity {:.4e} m/s (analytic {:.4e}, {:+.2f}%), plug edge {:.3f} mm "
      "(analytic {:.3f} mm, {:+.2f} dx), profile L2 error {:.4f}\n",
      umax, u_plug, 100 * (umax / u_plug - 1), edge * 1e3, eta0 * H * 1e3, (edge - eta0 * H) / dx,
      l2);
  CHECK(umax == Approx(u_plug).epsilon(0.05));
  CHECK(std::abs(edge - eta0 * H) <= 2 * dx);
  CHECK(l2 < 0.1);
}
