#pragma once
/// The pressure part of the momentum equation (seed eq. 6 with sigma = -p I; Monaghan 1992, the
/// symmetric form that conserves linear momentum pairwise):
///   dv_i/dt += -sum_j m_j (p_i + p_j) / (rho_i rho_j) grad_i W_ij.
/// The pair pass scales a coefficient by m_j / (rho_i rho_j) F x_ij (grad_i W_ij = F x_ij); this
/// is the pressure's coefficient.
#include <sph/core/types.hpp>

namespace sph {

inline SPH_INLINE Real pressure_pair_coefficient(Real p_i, Real p_j) noexcept {
  return -(p_i + p_j);
}

}  // namespace sph
