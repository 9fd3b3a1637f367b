#pragma once
/// Monaghan's artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30; the linear
/// term only, for approaching pairs):
///   dv_i/dt += -sum_j m_j Pi_ij grad_i W_ij,
///   Pi_ij = -alpha h cbar_ij min(v_ij . x_ij, 0) / (rhobar_ij (r^2 + eta^2)),
/// with cbar_ij, rhobar_ij the pair's mean sound speed and density. In the pair pass's form
/// (a coefficient scaled by m_j / (rho_i rho_j) F x_ij) it adds -Pi_ij rho_i rho_j to the pressure
/// coefficient; `alpha_h` is alpha h, `inv_den` 1 / (r^2 + eta^2), `inv_rbar` 1 / rhobar_ij.
#include <algorithm>
#include <sph/core/types.hpp>

namespace sph {

inline SPH_INLINE Real artificial_viscosity_coefficient(Real alpha_h, Real cbar, Real v_dot_x,
                                                        Real inv_den, Real rho_i, Real rho_j,
                                                        Real inv_rbar) noexcept {
  return alpha_h * cbar * std::min(v_dot_x, Real(0)) * inv_den * rho_i * rho_j * inv_rbar;
}

}  // namespace sph
