#pragma once
/// Newtonian viscous stress from the SPH strain rate (seed eqs. 9-11):
///   grad v_i = sum_j (m_j / rho_j) (u_j - u_i) (x) grad_i W_ij,
///   e_i = sym(grad v_i) - (1/3) tr(grad v_i) I   (plane strain: the out-of-plane component is 0),
///   tau_i = 2 mu_i e_i   [Pa].
/// u is the particle velocity, and for dummy wall particles the no-slip ghost velocity.
#include <sph/core/model.hpp>
#include <sph/neighbors/cell_grid.hpp>

namespace sph {

/// The velocity a particle shows to the viscous terms.
template <int D>
inline const Vec<D>& viscous_velocity(const Particles<D>& p, Index j) noexcept {
  return (!p.is_fluid(j) && p.has_wall_velocity()) ? p.vw[j] : p.v[j];
}

/// Deviatoric strain rate e_i [1/s] at particle i.
template <int D, class K>
Mat<D> strain_rate(const CellGrid<D>& grid, const Particles<D>& p, const K& W, Index i) {
  Mat<D> gv = Mat<D>::Zero();  // gv(a, b) = d u^b / d x^a
  const Vec<D> ui = viscous_velocity(p, i);
  grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) SPH_INLINE {
    const Real vj = p.m[j] / p.rho[j];
    gv.noalias() += (vj * W.grad_factor(r)) * xij * (viscous_velocity(p, j) - ui).transpose();
  });
  Mat<D> e = Real(0.5) * (gv + gv.transpose());
  e.diagonal().array() -= gv.trace() / 3;
  return e;
}

template <int D, class K>
void newtonian_stress(const CellGrid<D>& grid, Particles<D>& p, const K& W, const Model<D>& model) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) p.tau[i] = (2 * model.mu[p.phase[i]]) * strain_rate(grid, p, W, i);
}

}  // namespace sph
