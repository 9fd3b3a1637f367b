#pragma once
/// Backward-Euler Morris viscosity for the implicitly treated phases (docs/theory.md section 13).
/// For the fluid particles S of those phases the corrector solves
///
///   m_i v_i - dt sum_{j in S} c_ij (v_j - v_i) - dt sum_{j wall} c_ij (u_j - v_i) = m_i v~_i
///   c_ij = m_i m_j mu_ij |F_ij| r_ij^2 / (rho_i rho_j (r_ij^2 + eta^2))
///
/// (M + dt L) v = M v~ + dt (wall terms), the Morris et al. (1997) operator of the explicit pair
/// pass with its pair viscosity mu_ij = pair_viscosity(eta_i, eta_j) (a wall takes eta_i), c_ij =
/// c_ji, so the matrix is symmetric positive definite. v~ = v(n) + dt a(*) holds the explicit
/// forces (pressure, gravity, the viscous pairs with particles of explicit phases); eta, rho and
/// the positions are those of the midpoint evaluation (eta lagged by half a step).
///
/// Walls are Dirichlet with a ghost velocity per pair, u_j = v_w - beta_ij (v_i - v_w), beta_ij =
/// d_j / d_i the wall particle's depth over the fluid particle's distance from the wall surface
/// (Morris et al. 1997). The explicit pass uses the Shepard average of the fluid velocities around
/// the wall particle instead (Adami et al. 2012); lagged from the midpoint into an implicit solve,
/// that ghost velocity feeds back on the near-wall velocities with a gain above 1 at large dt (the
/// deeper wall layers extrapolate by beta up to 5), and the Poiseuille start-up at 100x the
/// explicit step diverged. The per-pair ghost makes the wall term diagonal: stable at any dt.
///
/// The pair coefficients are assembled once per solve into fixed-width rows (memory for speed: a
/// conjugate-gradient iteration is then one sparse product, not a kernel pass). Conjugate
/// gradients with a Jacobi preconditioner, warm-started from v~ + dt a_visc with a_visc the
/// viscous acceleration of the last solve; both velocity components are one system of 2|S|
/// unknowns. Every dot product is a fixed-order sum (sph/core/fixed_order_sum.hpp): the solution
/// does not depend on the thread count. Converged when the mass-weighted residual
/// sqrt(sum r_i^2 / m_i) is at most `tolerance` times that of the right-hand side.
#include <algorithm>
#include <cmath>
#include <sph/boundary/dummy_particles.hpp>
#include <sph/core/fixed_order_sum.hpp>
#include <sph/core/model.hpp>
#include <sph/integrate/viscous_solve_stats.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <vector>

namespace sph {

/// True if particle i takes part in the implicit solve (a fluid particle of an implicit phase).
template <int D>
inline bool implicitly_viscous(const Particles<D>& p, const Model<D>& model, Index i) noexcept {
  return p.kind[i] == Kind::fluid && model.is_implicit(p.phase[i]);
}

/// The no-slip ratio beta of a fluid particle and wall particle j (x_ij = x_i - x_j): the one of
/// dummy_wall_state with the pair's own distance from the wall surface; 1 for a wall particle
/// without a normal, 0 for dynamic boundary particles (their own velocity is the Dirichlet value).
template <int D>
inline Real pair_no_slip_ratio(const Particles<D>& p, const Model<D>& model, Index j, Real dx,
                               Real dy) noexcept {
  if (model.boundary == BoundaryMethod::dynamic || !p.has_wall_velocity()) return 0;
  const Vec<D>& n = p.wall_normal[j];
  if (n.squaredNorm() == 0) return 1;
  return no_slip_ratio(p.wall_depth[j], dx * n[0] + dy * n[1] - p.wall_depth[j], model.dx);
}

/// The solver and its scratch: rows, pair coefficients and CG vectors, kept between steps so
/// that a step allocates only when the system grows.
template <int D>
class ImplicitViscosity {
 public:
  /// Solves for the new velocities of S and writes them to p.v; p.a_visc gets (v - v~) / dt. On
  /// entry p.v0 is v(n) and p.a the explicit acceleration at the midpoint; p.x, p.rho, p.eta and
  /// the wall velocities are those of the midpoint evaluation.
  template <class K>
  ViscousSolveStats solve(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                          const Model<D>& model, Real dt, const ImplicitViscosityControl& c,
                          Real mu_carry = 0);

 private:
  template <class K>
  /// The rows and the right-hand side (from vtilde_); false if a row overflowed width_.
  bool assemble(const CellGrid<D>& grid, const Particles<D>& p, const K& W, const Model<D>& model,
                Real dt, Real mu_carry);
  void apply(const std::vector<Real>& x, std::vector<Real>& y) const;

  std::vector<Index> rows_;                  ///< particle of each unknown, ascending
  std::vector<Index> local_;                 ///< unknown of each particle, or -1
  int width_ = 0;                            ///< entries per row
  std::vector<int> count_;                   ///< entries in each row
  std::vector<Index> col_;                   ///< unknown of each entry (width_ per row)
  std::vector<Real> coef_;                   ///< dt c_ij of each entry [kg]
  std::vector<Real> diag_;                   ///< m_i + dt sum_j c_ij over S and walls [kg]
  std::vector<Real> inv_m_;                  ///< 1 / m_i
  std::vector<Real> b_, x_, r_, z_, d_, q_;  ///< CG vectors, 2 per unknown (x, y interleaved)
  std::vector<Real> vtilde_;                 ///< v~ = v(n) + dt a(*) [m/s]
  std::vector<Real> partial_;
};

template <int D>
template <class K>
bool ImplicitViscosity<D>::assemble(const CellGrid<D>& grid, const Particles<D>& p, const K& W,
                                    const Model<D>& model, Real dt, Real mu_carry) {
  static_assert(D == 2, "the implicit viscous solve is 2D");
  const Index ns = static_cast<Index>(rows_.size());
  const Real eta2 = model.eta2();
  const bool evolving = model.evolving_h;
  const Real inv_2h = Real(0.5) / model.h;
  const Real* const eta = p.has_apparent_viscosity() ? p.eta.data() : nullptr;
  bool fits = true;
#pragma omp parallel
  {
    NeighborBatch<D> nb;
#pragma omp for schedule(dynamic, 256) reduction(&& : fits)
    for (Index r = 0; r < ns; ++r) {
      const Index i = rows_[r];
      const Real mi = p.m[i], rhoi = p.rho[i];
      const Real mui = eta ? eta[i] : model.mu[p.phase[i]];
      const Real hi = evolving ? p.h[i] : model.h;
      Real diag = 0, bx = 0, by = 0;
      int n = 0;
      Index* const col = col_.data() + static_cast<std::size_t>(r) * width_;
      Real* const cf = coef_.data() + static_cast<std::size_t>(r) * width_;
      grid.for_each_neighbor_batch(p.x, i, nb, [&](const NeighborBatch<D>& b, int cnt) {
        for (int k = 0; k < cnt; ++k) {
          const Index j = b.j[k];
          const bool wall = p.kind[j] != Kind::fluid;
          const Index lj = wall ? -1 : local_[j];
          if (!wall && lj < 0) continue;  // a neighbour of an explicit phase: in a(*)
          const Real r2 = b.r2[k], rr = std::sqrt(r2);
          const Real F =
              evolving ? scaled_grad_factor(W, rr, (hi + p.h[j]) * inv_2h) : W.grad_factor(rr);
          const Real muj = wall ? mui : (eta ? eta[j] : model.mu[p.phase[j]]);
          // Written symmetric in i and j, so that c_ij == c_ji to the last bit.
          // The part of the pair viscosity above what the explicit pass carries.
          const Real mu_ij = std::max(pair_viscosity(mui, muj) - mu_carry, Real(0));
          const Real cij = (mi * p.m[j]) * mu_ij * (-F) * (r2 / (r2 + eta2)) / (rhoi * p.rho[j]);
          const Real a = dt * cij;
          diag += a;
          if (wall) {
            // No-slip through the pair's own ghost velocity u_j = v_w - beta (v_i - v_w) (Morris
            // et al. 1997): c_ij (v_i - u_j) = (1 + beta) c_ij (v_i - v_w), so the wall adds to
            // the diagonal only and the system stays symmetric (see the file comment).
            const Real beta = pair_no_slip_ratio(p, model, j, b.dx[0][k], b.dx[1][k]);
            const Real aw = (1 + beta) * a;
            diag += aw - a;
            bx += aw * p.v[j][0];
            by += aw * p.v[j][1];
          } else if (n < width_) {
            col[n] = lj;
            cf[n] = a;
            ++n;
          } else {
            fits = false;
          }
        }
      });
      count_[r] = n;
      diag_[r] = mi + diag;
      inv_m_[r] = 1 / mi;
      // Right-hand side: m_i v~_i plus the Dirichlet wall terms.
      b_[2 * r] = mi * vtilde_[2 * r] + bx;
      b_[2 * r + 1] = mi * vtilde_[2 * r + 1] + by;
    }
  }
  return fits;
}

template <int D>
void ImplicitViscosity<D>::apply(const std::vector<Real>& x, std::vector<Real>& y) const {
  const Index ns = static_cast<Index>(rows_.size());
  const Real* const xs = x.data();
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < ns; ++r) {
    const Index* const col = col_.data() + static_cast<std::size_t>(r) * width_;
    const Real* const cf = coef_.data() + static_cast<std::size_t>(r) * width_;
    Real sx = 0, sy = 0;
    for (int k = 0; k < count_[r]; ++k) {
      sx += cf[k] * xs[2 * col[k]];
      sy += cf[k] * xs[2 * col[k] + 1];
    }
    y[2 * r] = diag_[r] * xs[2 * r] - sx;
    y[2 * r + 1] = diag_[r] * xs[2 * r + 1] - sy;
  }
}

template <int D>
template <class K>
ViscousSolveStats ImplicitViscosity<D>::solve(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                                              const Model<D>& model, Real dt,
                                              const ImplicitViscosityControl& c, Real mu_carry) {
  const Index n = p.size();
  rows_.clear();
  local_.assign(n, -1);
  for (Index i = 0; i < n; ++i)
    if (implicitly_viscous(p, model, i)) {
      local_[i] = static_cast<Index>(rows_.size());
      rows_.push_back(i);
    }
  const Index ns = static_cast<Index>(rows_.size());
  ViscousSolveStats s;
  s.unknowns = ns;
  if (ns == 0) return s;
  const auto m2 = static_cast<std::size_t>(2 * ns);
  for (auto* v : {&b_, &x_, &r_, &z_, &d_, &q_, &vtilde_}) v->resize(m2);
  count_.resize(ns);
  diag_.resize(ns);
  inv_m_.resize(ns);
  // v~ = v(n) + dt a(*), and the warm start v~ + dt a_visc: the new velocity if the viscous
  // acceleration of the last solve still holds.
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < ns; ++r) {
    const Index i = rows_[r];
    for (int d = 0; d < 2; ++d) {
      vtilde_[2 * r + d] = p.v0[i][d] + dt * p.a[i][d];
      x_[2 * r + d] = vtilde_[2 * r + d] + dt * p.a_visc[i][d];
    }
  }
  // Rows as wide as a full support holds at the initial spacing, with room for compression;
  // widened (and assembled again) if a row overflows.
  if (width_ == 0) {
    const Real support = grid.support() / model.dx;
    width_ = 8 * (static_cast<int>(M_PI * support * support) / 8 + 2);
  }
  for (;;) {
    col_.resize(static_cast<std::size_t>(ns) * width_);
    coef_.resize(static_cast<std::size_t>(ns) * width_);
    if (assemble(grid, p, W, model, dt, mu_carry)) break;
    width_ *= 2;
  }

  // The reference norm: the right-hand side, mass-weighted.
  Real bb[1];
  fixed_order_sum<1>(ns, partial_, bb, [&](Index r, Real(&acc)[1]) {
    acc[0] += (b_[2 * r] * b_[2 * r] + b_[2 * r + 1] * b_[2 * r + 1]) * inv_m_[r];
  });
  const Real bnorm = std::sqrt(bb[0]);

  if (!(bnorm > 0)) {
    // A zero right-hand side (a bed at rest between still walls): the solution is zero.
    std::fill(x_.begin(), x_.begin() + static_cast<std::ptrdiff_t>(m2), Real(0));
    s.residual = 0;
  } else {
    apply(x_, q_);
    Real rz[2];
    fixed_order_sum<2>(ns, partial_, rz, [&](Index r, Real(&acc)[2]) {
      for (int d = 0; d < 2; ++d) {
        const std::size_t k = 2 * r + d;
        r_[k] = b_[k] - q_[k];
        z_[k] = r_[k] / diag_[r];
        d_[k] = z_[k];
        acc[0] += r_[k] * z_[k];
        acc[1] += r_[k] * r_[k] * inv_m_[r];
      }
    });
    Real rho_cg = rz[0];
    s.residual = std::sqrt(rz[1]) / bnorm;
    while (s.residual > c.tolerance && s.iterations < c.max_iterations) {
      apply(d_, q_);
      Real dq[1];
      fixed_order_sum<1>(ns, partial_, dq, [&](Index r, Real(&acc)[1]) {
        acc[0] += d_[2 * r] * q_[2 * r] + d_[2 * r + 1] * q_[2 * r + 1];
      });
      if (!(dq[0] > 0)) break;  // exact solution reached (or a breakdown, reported below)
      const Real alpha = rho_cg / dq[0];
      Real nz[2];
      fixed_order_sum<2>(ns, partial_, nz, [&](Index r, Real(&acc)[2]) {
        for (int d = 0; d < 2; ++d) {
          const std::size_t k = 2 * r + d;
          x_[k] += alpha * d_[k];
          r_[k] -= alpha * q_[k];
          z_[k] = r_[k] / diag_[r];
          acc[0] += r_[k] * z_[k];
          acc[1] += r_[k] * r_[k] * inv_m_[r];
        }
      });
      ++s.iterations;
      s.residual = std::sqrt(nz[1]) / bnorm;
      const Real beta = nz[0] / rho_cg;
      rho_cg = nz[0];
#pragma omp parallel for schedule(static)
      for (Index k = 0; k < 2 * ns; ++k) d_[k] = z_[k] + beta * d_[k];
    }
    s.converged = s.residual <= c.tolerance;
    if (!s.converged) {
      Real worst = -1;
      for (Index r = 0; r < ns; ++r) {
        const Real e = (r_[2 * r] * r_[2 * r] + r_[2 * r + 1] * r_[2 * r + 1]) * inv_m_[r];
        if (e > worst) {
          worst = e;
          s.worst = rows_[r];
        }
      }
    }
  }
  const Real inv_dt = 1 / dt;
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < ns; ++r) {
    const Index i = rows_[r];
    for (int d = 0; d < 2; ++d) {
      p.v[i][d] = x_[2 * r + d];
      p.a_visc[i][d] = (x_[2 * r + d] - vtilde_[2 * r + d]) * inv_dt;
    }
  }
  return s;
}

}  // namespace sph
