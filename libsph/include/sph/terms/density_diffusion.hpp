#pragma once
/// Density diffusion (delta-SPH) in the continuity equation, within one fluid phase:
///   D_i = 2 delta h c0 sum_j V_j [(rho_i - rho_j) - (rho^H_i - rho^H_j)] x_ij . grad_i W_ij
///         / (r^2 + eta^2),
/// Molteni & Colagrossi (2009, Comput. Phys. Commun. 180) without the hydrostatic part, Fourtakas,
/// Dominguez, Vacondio & Rogers (2019, Comput. Fluids 190) with it:
///   rho^H_i - rho^H_j = rho_ij g . x_ij / c^2(rho_ij),  c^2 = c0^2 (rho_ij / rho0)^6 (Tait, gamma
///   7),
/// which removes the diffusion that a hydrostatic column would otherwise feel.
#include <sph/core/types.hpp>

namespace sph {

/// 2 delta h c0 [m^2/s].
inline SPH_INLINE Real density_diffusion_coefficient(Real delta, Real h, Real c0) noexcept {
  return 2 * delta * h * c0;
}

/// The pair's density difference less its hydrostatic part [kg/m^3]: `hyd` is 1 / c0^2 with the
/// hydrostatic part (Fourtakas), 0 without (Molteni & Colagrossi); `rbar` and `inv_rbar` the
/// pair's mean density and its inverse, (gx, gy) gravity, (dx, dy) = x_i - x_j.
inline SPH_INLINE Real density_diffusion_difference(Real rho_i, Real rho_j, Real rbar,
                                                    Real inv_rbar, Real rho0_i, Real hyd, Real gx,
                                                    Real gy, Real dx, Real dy) noexcept {
  const Real s = rho0_i * inv_rbar, s2 = s * s, inv_s6 = s2 * s2 * s2;
  return rho_i - rho_j - hyd * rbar * (gx * dx + gy * dy) * inv_s6;
}

}  // namespace sph
