#pragma once
/// Newtonian viscous stress from the SPH strain rate (seed eqs. 9-11):
///   grad v_i = sum_j (m_j / rho_j) (u_j - u_i) (x) grad_i W_ij,
///   e_i = sym(grad v_i) - (1/3) tr(grad v_i) I   (plane strain: the out-of-plane component is 0),
///   tau_i = 2 mu_i e_i   [Pa].
/// u is the particle velocity, and for dummy wall particles the no-slip ghost velocity.
#include <sph/core/model.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/neighbors/cell_grid.hpp>

namespace sph {

/// The velocity a particle shows to the viscous terms.
template <int D>
inline const Vec<D>& viscous_velocity(const Particles<D>& p, Index j) noexcept {
  return (!p.is_fluid(j) && p.has_wall_velocity()) ? p.vw[j] : p.v[j];
}

/// Velocity gradient gv(a, b) = d u^b / d x^a [1/s] at particle i (seed eq. 11).
template <int D, class K>
Mat<D> velocity_gradient(const CellGrid<D>& grid, const Particles<D>& p, const K& W, Index i) {
  Mat<D> gv = Mat<D>::Zero();
  const Vec<D> ui = viscous_velocity(p, i);
  const bool evolving = p.has_smoothing_length();
  const Real hi = evolving ? p.h[i] : W.h, inv_2h = Real(0.5) / W.h;
  grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) SPH_INLINE {
    const Real vj = p.m[j] / p.rho[j];
    const Real F = evolving ? scaled_grad_factor(W, r, (hi + p.h[j]) * inv_2h) : W.grad_factor(r);
    gv.noalias() += (vj * F) * xij * (viscous_velocity(p, j) - ui).transpose();
  });
  return gv;
}

/// Deviatoric strain rate of a velocity gradient: sym(gv) - tr(gv)/3 I (plane strain).
template <int D>
Mat<D> deviatoric_strain_rate(const Mat<D>& gv) {
  Mat<D> e = Real(0.5) * (gv + gv.transpose());
  e.diagonal().array() -= gv.trace() / 3;
  return e;
}

/// Deviatoric strain rate e_i [1/s] at particle i.
template <int D, class K>
Mat<D> strain_rate(const CellGrid<D>& grid, const Particles<D>& p, const K& W, Index i) {
  return deviatoric_strain_rate(velocity_gradient(grid, p, W, i));
}

/// tau_i = 2 mu e_i [Pa] with the phase viscosity mu (walls: their reference phase's). In scenes
/// with a non-Newtonian phase, apparent_viscosity has already set tau of the fluid particles.
template <int D, class K>
void viscous_stress(const CellGrid<D>& grid, Particles<D>& p, const K& W, const Model<D>& model) {
  const Index n = p.size();
  const bool apparent = p.has_apparent_viscosity();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (apparent && p.is_fluid(i)) continue;  // done by apparent_viscosity from the same gradient
    p.tau[i] = (2 * model.mu[p.phase[i]]) * strain_rate(grid, p, W, i);
  }
}

}  // namespace sph
