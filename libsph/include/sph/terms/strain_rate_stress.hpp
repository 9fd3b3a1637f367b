#pragma once
/// The divergence of the viscous stress in the momentum equation (seed eq. 6 with
/// sigma = -p I + tau, tau = 2 eta e from the strain rate; the strain-rate viscous operator):
///   dv_i/dt += sum_j m_j (tau_i + tau_j) / (rho_i rho_j) . grad_i W_ij.
/// With grad_i W_ij = F x_ij the pair adds m_j / (rho_i rho_j) F (tau_i + tau_j) x_ij; this is the
/// vector (tau_i + tau_j) x_ij [Pa m].
#include <sph/core/types.hpp>

namespace sph {

struct PairTraction {
  Real x = 0, y = 0;
};

inline SPH_INLINE PairTraction strain_rate_stress_pair(const Mat<2>& tau_i, const Mat<2>& tau_j,
                                                       Real dx, Real dy) noexcept {
  const Mat<2> ts = tau_i + tau_j;
  return {ts(0, 0) * dx + ts(0, 1) * dy, ts(1, 0) * dx + ts(1, 1) * dy};
}

}  // namespace sph
