// Uniform open-channel flow over a fixed rough bed (configs/rough_channel.toml, as
// `validate rough_channel` runs it, at H / dx = 10): from rest to steady state with the
// mixing-length eddy viscosity and the rough-wall log law. Against Keulegan's (1938) depth-mean
// velocity U = u* (6.25 + 5.75 log10(H / k_s)) and the momentum balance tau_b = rho g H S of a
// uniform flow. docs/validation.md, "Rough channel", gives the band and the measured errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/kernels/kernels.hpp>
#include <sph/rheology/log_law.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

TEST_CASE("rough channel at H/dx = 10: Keulegan's velocity, the bed carries rho g H S",
          "[validation][turbulence]") {
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/rough_channel.toml");
  Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
  const Real H = 0.1, ks = 0.002, gS = cfg.gravity[0], L = 0.2, dx = 0.01, rho = 1000;
  const Real u_star = std::sqrt(gS * H);
  const Real U_k = keulegan_velocity(u_star, H, ks);
  Real sU = 0, sT = 0;
  int n = 0;
  const auto& p = sim.particles();
  // Steady from about 45 s (the spin-up scale U / (g S) is 16 s): the means over 45-60 s.
  for (Real t = 0.5; t <= 60 + 1e-9; t += 0.5) {
    while (sim.time() < t - 1e-12) sim.step(t);
    if (t < 45 - 1e-9) continue;
    Real mu = 0, m = 0, tau = 0;
    for (Index i = 0; i < p.size(); ++i) {
      if (p.is_fluid(i)) {
        mu += p.m[i] * p.v[i][0];
        m += p.m[i];
      } else {
        tau += p.tau_b[i];
      }
    }
    sU += mu / m;
    sT += tau * dx / L;
    ++n;
  }
  const Real U = sU / n, tau_b = sT / n;
  INFO("U = " << U << " m/s, Keulegan " << U_k << " m/s; tau_b = " << tau_b << " Pa, rho g H S "
              << rho * gS * H << " Pa");
  // The physical band of the issue: within 10% of Keulegan. The regression bounds: measured
  // +0.3% and -0.6% (docs/validation.md, "Rough channel"), held at 1% and 1.5%.
  CHECK(std::abs(U / U_k - 1) < 0.10);
  CHECK(std::abs(U / U_k - 1) < 0.01);
  // Steady and uniform: the bed carries the driving force, within the unsteadiness left.
  CHECK(std::abs(tau_b / (rho * gS * H) - 1) < 0.015);
}
