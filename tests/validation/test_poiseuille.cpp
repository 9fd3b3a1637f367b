// Start-up of plane Poiseuille flow (Morris, Fox & Zhu 1997): nu = 1e-6 m^2/s, L = 1 mm,
// F = 1e-4 m/s^2, periodic in x, no-slip walls. The velocity profile is compared with the
// analytic series during start-up and at steady state (peak 1.25e-5 m/s).
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

#include "channel_flows.hpp"

using namespace sph;
using namespace sph::test;

namespace {

void check_channel(const std::string& op) {
  const auto cfg = poiseuille_scene("viscosity_operator = \"" + op + "\"");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto& p = sim.particles();
  for (Real t_check : {0.05, 0.2, 1.0}) {
    while (sim.time() < t_check) sim.step(t_check);
    const Real err = poiseuille_error(p, sim.time());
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
