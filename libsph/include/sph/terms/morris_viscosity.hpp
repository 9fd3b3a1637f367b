#pragma once
/// The laminar viscous term of Morris, Fox & Zhu (1997, J. Comput. Phys. 136), with the pair
/// viscosity mu_ij (pair_viscosity, terms/viscous_stress.hpp):
///   dv_i/dt += sum_j m_j mu_ij (x_ij . grad_i W_ij) / (rho_i rho_j (r^2 + eta^2)) v_ij.
/// With grad_i W_ij = F x_ij this is a factor times v_ij: `mrr` = m_j / (rho_i rho_j),
/// `reg` = r^2 / (r^2 + eta^2). A wall neighbour enters with its ghost velocity (wall_ghost.hpp).
#include <sph/core/types.hpp>

namespace sph {

inline SPH_INLINE Real morris_pair_factor(Real mrr, Real mu_ij, Real F, Real reg) noexcept {
  return mrr * mu_ij * F * reg;
}

}  // namespace sph
