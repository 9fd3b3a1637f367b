#pragma once
// Test helpers: the two channel flows of the viscous validation, periodic in x between no-slip
// plates 1 mm apart, driven by a body force F = 1e-4 m/s^2 (test_poiseuille.cpp,
// test_bingham.cpp, test_implicit_viscosity.cpp):
//  - Newtonian start-up (Morris, Fox & Zhu 1997): nu = 1e-6 m^2/s, 30 particles across, the
//    analytic series u(z, t) (steady peak F L^2 / (8 nu) = 1.25e-5 m/s);
//  - Bingham flow: an HBP phase with n = 1 and a constant yield stress tau_y = 0.4 G H (G = rho F,
//    H = L/2), mu_p = 1e-3 Pa s, 20 particles across; analytic (eta = |y - H| / H, eta0 = 0.4):
//    u / (G H^2 / (2 mu_p)) = (1 - eta^2) - 2 eta0 (1 - eta) outside the plug, (1 - eta0)^2 in it.
// `numerics` is extra TOML lines for the scene's [numerics] table.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <sph/scene/config.hpp>
#include <sph/scene/simulation.hpp>
#include <string>

namespace sph::test {

inline constexpr Real kNu = 1e-6, kL = 1e-3, kF = 1e-4;

/// u(z, t) of plane Poiseuille start-up between plates at z = 0 and z = kL [m/s].
inline Real poiseuille(Real z, Real t) {
  Real u = kF / (2 * kNu) * z * (kL - z);
  for (int n = 0; n < 200; ++n) {
    const Real k = 2 * n + 1;
    u -= 4 * kF * kL * kL / (kNu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * z / kL) *
         std::exp(-k * k * M_PI * M_PI * kNu * t / (kL * kL));
  }
  return u;
}

/// The channel scene of one phase `phase` (its TOML body), `across` particles between the plates.
inline SceneConfig channel_scene(int across, const std::string& numerics, const std::string& phase,
                                 const std::string& title) {
  return parse_scene_config(fmt::format(R"(
[domain]
min = [0.0, -0.0002]
max = [0.0004, 0.0012]
periodic_x = true
[time]
end = 1.0
[gravity]
g = [{F}, 0.0]
[discretisation]
dx = {dx}
h_over_dx = 1.3
kernel = "cubic_spline"
[numerics]
density_diffusion = "none"
{numerics}
[phases.fluid]
{phase}
[[blocks]]
phase = "fluid"
min = [0.0, 0.0]
max = [0.0004, 0.001]
hydrostatic = false
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [0.0004, 0.001]
open_top = false
)",
                                        fmt::arg("F", kF), fmt::arg("dx", kL / across),
                                        fmt::arg("numerics", numerics), fmt::arg("phase", phase)),
                            title);
}

/// The Newtonian start-up scene (water, sound speed c0 [m/s]).
inline SceneConfig poiseuille_scene(const std::string& numerics, Real c0 = 0.002) {
  return channel_scene(30, numerics,
                       fmt::format("rho0 = 1000.0\nc0 = {}\ndynamic_viscosity = 1.0e-3", c0),
                       "Poiseuille test scene");
}

/// L2 error of the SPH velocity against the series, relative to the L2 norm of the series.
inline Real poiseuille_error(const Particles<2>& p, Real t) {
  Real num = 0, den = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real ue = poiseuille(p.x[i][1], t);
    num += (p.v[i][0] - ue) * (p.v[i][0] - ue);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

inline constexpr Real kMuP = 1e-3, kRho = 1000, kEta0 = 0.4;

/// The Bingham scene: Papanastasiou's m [s], the viscosity cap cap_over_mu x mu_p.
inline SceneConfig bingham_scene(Real m, Real cap_over_mu, const std::string& numerics) {
  const Real tau_y = kEta0 * kRho * kF * kL / 2;
  return channel_scene(20, numerics,
                       fmt::format(R"(rho0 = {}
c0 = 0.002
rheology = "hbp"
dynamic_viscosity = {}
yield_criterion = "constant"
yield_stress = {}
papanastasiou_m = {}
viscosity_cap = {})",
                                   kRho, kMuP, tau_y, m, cap_over_mu * kMuP),
                       "Bingham test scene");
}

/// The Bingham profile against the analytic one.
struct BinghamProfile {
  Real u_plug;        ///< [m/s] peak velocity
  Real edge;          ///< [m] largest |y - H| of the particles within 2% of the peak
  Real l2;            ///< [-] relative L2 error of the profile
  Real u_plug_exact;  ///< [m/s] (1 - eta0)^2 G H^2 / (2 mu_p)
  Real y0;            ///< [m] analytic plug half-width eta0 H
};

inline BinghamProfile bingham_profile(const Particles<2>& p) {
  const Real H = kL / 2, G = kRho * kF, U = G * H * H / (2 * kMuP);
  Real umax = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) umax = std::max(umax, p.v[i][0]);
  const Real u_plug = U * (1 - kEta0) * (1 - kEta0);
  Real edge = 0, num = 0, den = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real y = p.x[i][1], e = std::abs(y - H) / H;
    if (p.v[i][0] >= 0.98 * umax) edge = std::max(edge, std::abs(y - H));
    const Real ue = e <= kEta0 ? u_plug : U * ((1 - e * e) - 2 * kEta0 * (1 - e));
    num += (p.v[i][0] - ue) * (p.v[i][0] - ue);
    den += ue * ue;
  }
  return {umax, edge, std::sqrt(num / den), u_plug, kEta0 * H};
}

}  // namespace sph::test
