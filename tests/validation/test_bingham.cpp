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

#include "channel_flows.hpp"

using namespace sph;
using namespace sph::test;

TEST_CASE("Bingham channel flow: plug velocity and plug width", "[validation][bingham]") {
  // m = 1e4 s, viscosity capped at 100 mu_p.
  const auto cfg = bingham_scene(1e4, 100, "");
  const Real dx = kL / 20;
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  while (sim.time() < 0.6) sim.step(0.6);
  // The plug: particles within 2% of the peak velocity; its edge is their largest |y - H|. (The
  // capped viscosity 100 mu_p lets the plug itself bend by 0.45% of its velocity; the analytic
  // profile falls 2.8% below the plug one particle spacing outside it.)
  const auto r = bingham_profile(sim.particles());
  fmt::print(
      "Bingham channel: plug velocity {:.4e} m/s (analytic {:.4e}, {:+.2f}%), plug edge {:.3f} mm "
      "(analytic {:.3f} mm, {:+.2f} dx), profile L2 error {:.4f}\n",
      r.u_plug, r.u_plug_exact, 100 * (r.u_plug / r.u_plug_exact - 1), r.edge * 1e3, r.y0 * 1e3,
      (r.edge - r.y0) / dx, r.l2);
  CHECK(r.u_plug == Approx(r.u_plug_exact).epsilon(0.05));
  CHECK(std::abs(r.edge - r.y0) <= 2 * dx);
  CHECK(r.l2 < 0.1);
}
