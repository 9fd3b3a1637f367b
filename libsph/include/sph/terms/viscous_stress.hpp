#pragma once
/// Newtonian viscous stress from the SPH strain rate (seed eqs. 9-11):
///   grad v_i = sum_j (m_j / rho_j) (u_j - u_i) (x) grad_i W_ij,
///   e_i = sym(grad v_i) - (1/3) tr(grad v_i) I   (plane strain: the out-of-plane component is 0),
///   tau_i = 2 mu_i e_i   [Pa].
/// u is the particle velocity, and for dummy wall particles the no-slip ghost velocity.
#include <algorithm>
#include <sph/kernels/kernels.hpp>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>

namespace sph {

/// Pair viscosity of the Morris operator [Pa s]: 4 mu_i mu_j / (mu_i + mu_j), twice the harmonic
/// mean. Equal to mu_i + mu_j when mu_i = mu_j (one phase of constant viscosity, or a wall pair,
/// which takes mu_j = mu_i); across a viscosity contrast the stress passes through the softer side
/// (docs/theory.md section 9). 0 for two inviscid particles.
inline Real pair_viscosity(Real mu_i, Real mu_j) noexcept {
  return 4 * mu_i * mu_j / std::max(mu_i + mu_j, Real(1e-300));
}

/// The velocity a particle shows to the viscous terms.
template <int D>
inline const Vec<D>& viscous_velocity(const Particles<D>& p, Index j) noexcept {
  return (p.is_wall(j) && p.has_wall_velocity()) ? p.vw[j] : p.v[j];
}

/// The velocity gradient at a particle and, when asked, a kernel volume fraction around it.
template <int D>
struct GradientAndFraction {
  Mat<D> gv;      ///< gv(a, b) = d u^b / d x^a [1/s]
  Real fraction;  ///< sum of V_j W_ij over fluid j of the phase / over all fluid j (i included)
};

/// Velocity gradient gv(a, b) = d u^b / d x^a [1/s] at particle i (seed eq. 11) and, for
/// `phase` >= 0, the Shepard-form volume fraction of that phase among the fluid particles
/// around i (1 inside a bed, about 0.6 on its surface), in one pass over the neighbours.
template <int D, class K>
GradientAndFraction<D> velocity_gradient_and_fraction(const CellGrid<D>& grid,
                                                      const Particles<D>& p, const K& W, Index i,
                                                      int phase = -1) {
  const bool evolving = p.has_smoothing_length();
  const bool fraction = phase >= 0;
  const Real hi = evolving ? p.h[i] : W.h, inv_2h = Real(0.5) / W.h;
  const Vec<D>* const v = p.v.data();
  const Vec<D>* const vw = p.has_wall_velocity() ? p.vw.data() : v;
  const Vec<D> ui = viscous_velocity(p, i);
  const Real self = p.m[i] / p.rho[i] * W.w(0);
  Real g00 = 0, g01 = 0, g10 = 0, g11 = 0, same = self, all = self;
  NeighborBatch<D> b;
  grid.for_each_neighbor_batch(p.x, i, b, [&](const NeighborBatch<D>& nb, int count) SPH_INLINE {
    Real s00 = 0, s01 = 0, s10 = 0, s11 = 0, ss = 0, sa = 0;
#pragma omp simd reduction(+ : s00, s01, s10, s11, ss, sa)
    for (int k = 0; k < count; ++k) {
      const Index j = nb.j[k];
      const Real r = std::sqrt(nb.r2[k]), dx = nb.dx[0][k], dy = nb.dx[1][k];
      const Real Vj = p.m[j] / p.rho[j];
      const Real F = evolving ? scaled_grad_factor(W, r, (hi + p.h[j]) * inv_2h) : W.grad_factor(r);
      const bool fluid_j = p.kind[j] != Kind::wall;
      const Real dux = (fluid_j ? v[j][0] : vw[j][0]) - ui[0];
      const Real duy = (fluid_j ? v[j][1] : vw[j][1]) - ui[1];
      const Real c = Vj * F;
      s00 += c * dx * dux;
      s01 += c * dx * duy;
      s10 += c * dy * dux;
      s11 += c * dy * duy;
      if (fraction) {
        const Real w = fluid_j ? Vj * W.w(r) : Real(0);
        sa += w;
        ss += p.phase[j] == phase ? w : Real(0);
      }
    }
    g00 += s00;
    g01 += s01;
    g10 += s10;
    g11 += s11;
    same += ss;
    all += sa;
  });
  GradientAndFraction<D> out;
  out.gv << g00, g01, g10, g11;
  out.fraction = same / all;
  return out;
}

/// Velocity gradient gv(a, b) = d u^b / d x^a [1/s] at particle i (seed eq. 11).
template <int D, class K>
Mat<D> velocity_gradient(const CellGrid<D>& grid, const Particles<D>& p, const K& W, Index i) {
  return velocity_gradient_and_fraction(grid, p, W, i).gv;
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
