#pragma once
/// Backward-Euler Morris viscosity for the implicitly treated phases (docs/theory.md section 13).
/// For the fluid particles S of those phases the corrector solves
///
///   m_i v_i - dt sum_{j in S} c_ij (v_j - v_i) - dt sum_{w wall} c_iw (u_w - v_i) = m_i v~_i
///   c_ij = m_i m_j mu_ij |F_ij| r_ij^2 / (rho_i rho_j (r_ij^2 + eta^2))
///
/// the Morris et al. (1997) operator of the explicit pair pass with its pair viscosity mu_ij =
/// pair_viscosity(eta_i, eta_j) (a wall takes eta_i), c_ij = c_ji. v~ = v(n) + dt a(*) holds the
/// explicit forces (pressure, gravity, the viscous pairs with particles of explicit phases); eta,
/// rho and the positions are those of the midpoint evaluation (eta lagged by half a step).
///
/// Walls: the ghost velocity of the explicit pass (boundary/dummy_particles.hpp), taken at the new
/// velocities, u_w = v_w - beta_w (v~_w - v_w) with v~_w = sum_f omega_wf v_f the Shepard average
/// of the fluid velocities around the wall particle (omega_wf = W_wf / sum_f W_wf) and beta_w its
/// no-slip ratio (Particles::wall_ratio). The velocities of S in v~_w are unknowns, those of
/// other fluid particles known (the midpoint's). So the implicit operator is the explicit one, and
/// a step that could be taken explicitly gives the explicit result; but the wall rows couple i to
/// the fluid neighbours of its wall neighbours with the opposite sign, and the matrix is not
/// symmetric. Lagging u_w from the midpoint instead diverges at large dt (the near-wall velocity
/// then follows -beta v~ of the last step, a gain above 1); a per-pair ghost v_w - beta (v_i - v_w)
/// keeps the matrix symmetric but is a stronger wall friction than the explicit pass's for a
/// sliding layer, and moved the runout of the tall granular collapse by 8 dx.
///
/// The pair coefficients are assembled once per solve into fixed-width rows, the Shepard weights
/// of the walls next to S into fixed-width wall rows (memory for speed: an iteration is then two
/// sparse products, not a kernel pass). BiCGStab (van der Vorst 1992) with a Jacobi
/// preconditioner, warm-started from v~ + dt a_visc with a_visc the viscous acceleration of the
/// last solve; both velocity components are one system of 2|S| unknowns. Every dot product is a
/// fixed-order sum (sph/core/fixed_order_sum.hpp): the solution does not depend on the thread
/// count. Converged when the mass-weighted residual sqrt(sum r_i^2 / m_i) is at most `tolerance`
/// times that of the right-hand side.
#include <algorithm>
#include <cmath>
#include <sph/boundary/dummy_particles.hpp>
#include <sph/core/fixed_order_sum.hpp>
#include <sph/integrate/viscous_solve_stats.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <vector>

namespace sph {

/// True if particle i takes part in the implicit solve (a fluid particle of an implicit phase).
template <int D>
inline bool implicitly_viscous(const Particles<D>& p, const Model<D>& model, Index i) noexcept {
  return p.kind[i] == Kind::fluid && model.is_implicit(p.phase[i]);
}

/// The no-slip ratio beta of wall particle j: the one the wall pass used for its ghost velocity
/// (Particles::wall_ratio, d_w / d~ with d~ the kernel-averaged distance of its fluid neighbours
/// from the wall surface), 0 for dynamic boundary particles (their own velocity is the Dirichlet
/// value).
template <int D>
inline Real pair_no_slip_ratio(const Particles<D>& p, const Model<D>& model, Index j) noexcept {
  if (model.boundary == BoundaryMethod::dynamic || !p.has_wall_velocity()) return 0;
  return p.wall_ratio[j];
}

/// The solver and its scratch: rows, pair coefficients and BiCGStab vectors, kept between steps so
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
  /// The wall rows: the Shepard weights of the fluid around every wall particle next to S.
  void assemble_walls(const CellGrid<D>& grid, const Particles<D>& p, const K& W);
  template <class K>
  /// The rows and the right-hand side (from vtilde_); false if a row overflowed width_.
  bool assemble(const CellGrid<D>& grid, const Particles<D>& p, const K& W, const Model<D>& model,
                Real dt, Real mu_carry);
  /// y = A x.
  void apply(const Real* x, Real* y);

  std::vector<Index> rows_;      ///< particle of each unknown, ascending
  std::vector<Index> local_;     ///< unknown of each particle, or -1
  int width_ = 0;                ///< entries per row
  std::vector<int> count_;       ///< entries in each row
  std::vector<Index> col_;       ///< unknown of each entry (width_ per row)
  std::vector<Real> coef_;       ///< dt c_ij of each entry [kg]
  std::vector<Real> diag_;       ///< m_i + dt sum_j c_ij over S and walls [kg]
  std::vector<Real> inv_m_;      ///< 1 / m_i
  std::vector<int> wall_count_;  ///< wall entries in each row
  std::vector<Index> wall_col_;  ///< wall row of each wall entry (width_ per row)
  std::vector<Real> wall_coef_;  ///< dt c_iw beta_w of each wall entry [kg]

  std::vector<Index> walls_;       ///< wall particle of each wall row, ascending
  std::vector<Index> wall_local_;  ///< wall row of each particle, or -1
  int wall_width_ = 0;             ///< entries per wall row
  std::vector<int> wcount_;        ///< entries in each wall row
  std::vector<Index> wcol_;        ///< unknown of each entry
  std::vector<Real> wcoef_;        ///< omega_wf of each entry [-]
  std::vector<Real> wknown_;       ///< sum over fluid outside S of omega_wf v_f [m/s], 2 per row
  std::vector<Real> wavg_;         ///< sum over S of omega_wf x_f during apply, 2 per row

  std::vector<Real> b_, x_, r_, rhat_, pv_, v_, y_, s_, t_;  ///< BiCGStab vectors, 2 per unknown
  std::vector<Real> vtilde_;                                 ///< v~ = v(n) + dt a(*) [m/s]
  std::vector<Real> partial_;
};

template <int D>
template <class K>
void ImplicitViscosity<D>::assemble_walls(const CellGrid<D>& grid, const Particles<D>& p,
                                          const K& W) {
  const Index nw = static_cast<Index>(walls_.size());
  wcount_.resize(nw);
  wknown_.resize(2 * static_cast<std::size_t>(nw));
  wavg_.resize(2 * static_cast<std::size_t>(nw));
  for (;;) {
    wcol_.resize(static_cast<std::size_t>(nw) * wall_width_);
    wcoef_.resize(static_cast<std::size_t>(nw) * wall_width_);
    bool fits = true;
#pragma omp parallel
    {
      NeighborBatch<D> nb;
#pragma omp for schedule(dynamic, 256) reduction(&& : fits)
      for (Index w = 0; w < nw; ++w) {
        Index* const col = wcol_.data() + static_cast<std::size_t>(w) * wall_width_;
        Real* const cf = wcoef_.data() + static_cast<std::size_t>(w) * wall_width_;
        Real sw = 0, kx = 0, ky = 0;
        int n = 0;
        // The Shepard weights of dummy_wall_state: every fluid neighbour, in the same order.
        grid.for_each_neighbor_batch(p.x, walls_[w], nb, [&](const NeighborBatch<D>& b, int cnt) {
          for (int k = 0; k < cnt; ++k) {
            const Index f = b.j[k];
            if (p.kind[f] == Kind::wall) continue;
            const Real wf = W.w(std::sqrt(b.r2[k]));
            sw += wf;
            if (local_[f] < 0) {
              kx += wf * p.v[f][0];
              ky += wf * p.v[f][1];
            } else if (n < wall_width_) {
              col[n] = local_[f];
              cf[n] = wf;
              ++n;
            } else {
              fits = false;
            }
          }
        });
        const Real inv = sw > 0 ? 1 / sw : Real(0);
        for (int k = 0; k < n; ++k) cf[k] *= inv;
        wcount_[w] = n;
        wknown_[2 * w] = kx * inv;
        wknown_[2 * w + 1] = ky * inv;
      }
    }
    if (fits) return;
    wall_width_ *= 2;
  }
}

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
      int n = 0, nwall = 0;
      Index* const col = col_.data() + static_cast<std::size_t>(r) * width_;
      Real* const cf = coef_.data() + static_cast<std::size_t>(r) * width_;
      Index* const wcol = wall_col_.data() + static_cast<std::size_t>(r) * width_;
      Real* const wcf = wall_coef_.data() + static_cast<std::size_t>(r) * width_;
      grid.for_each_neighbor_batch(p.x, i, nb, [&](const NeighborBatch<D>& b, int cnt) {
        for (int k = 0; k < cnt; ++k) {
          const Index j = b.j[k];
          const bool wall = p.kind[j] == Kind::wall;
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
          if (n + nwall >= width_) {
            fits = false;
          } else if (wall) {
            // c_iw (v_i - u_w), u_w = (1 + beta) v_w - beta (v~_w known + v~_w over S): the
            // known part to the right-hand side, the part over S through the wall row.
            const Real beta = pair_no_slip_ratio(p, model, j);
            const Index lw = beta > 0 ? wall_local_[j] : -1;
            const Real kx = lw >= 0 ? wknown_[2 * lw] : Real(0);
            const Real ky = lw >= 0 ? wknown_[2 * lw + 1] : Real(0);
            bx += a * ((1 + beta) * p.v[j][0] - beta * kx);
            by += a * ((1 + beta) * p.v[j][1] - beta * ky);
            if (lw >= 0) {
              wcol[nwall] = lw;
              wcf[nwall] = a * beta;
              ++nwall;
            }
          } else {
            col[n] = lj;
            cf[n] = a;
            ++n;
          }
        }
      });
      count_[r] = n;
      wall_count_[r] = nwall;
      diag_[r] = mi + diag;
      inv_m_[r] = 1 / mi;
      // Right-hand side: m_i v~_i plus the known wall terms.
      b_[2 * r] = mi * vtilde_[2 * r] + bx;
      b_[2 * r + 1] = mi * vtilde_[2 * r + 1] + by;
    }
  }
  return fits;
}

template <int D>
void ImplicitViscosity<D>::apply(const Real* x, Real* y) {
  const Index nw = static_cast<Index>(walls_.size());
  Real* const avg = wavg_.data();
#pragma omp parallel for schedule(static)
  for (Index w = 0; w < nw; ++w) {
    const Index* const col = wcol_.data() + static_cast<std::size_t>(w) * wall_width_;
    const Real* const cf = wcoef_.data() + static_cast<std::size_t>(w) * wall_width_;
    Real sx = 0, sy = 0;
    for (int k = 0; k < wcount_[w]; ++k) {
      sx += cf[k] * x[2 * col[k]];
      sy += cf[k] * x[2 * col[k] + 1];
    }
    avg[2 * w] = sx;
    avg[2 * w + 1] = sy;
  }
  const Index ns = static_cast<Index>(rows_.size());
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < ns; ++r) {
    const Index* const col = col_.data() + static_cast<std::size_t>(r) * width_;
    const Real* const cf = coef_.data() + static_cast<std::size_t>(r) * width_;
    const Index* const wcol = wall_col_.data() + static_cast<std::size_t>(r) * width_;
    const Real* const wcf = wall_coef_.data() + static_cast<std::size_t>(r) * width_;
    Real sx = 0, sy = 0;
    for (int k = 0; k < count_[r]; ++k) {
      sx += cf[k] * x[2 * col[k]];
      sy += cf[k] * x[2 * col[k] + 1];
    }
    for (int k = 0; k < wall_count_[r]; ++k) {
      sx -= wcf[k] * avg[2 * wcol[k]];
      sy -= wcf[k] * avg[2 * wcol[k] + 1];
    }
    y[2 * r] = diag_[r] * x[2 * r] - sx;
    y[2 * r + 1] = diag_[r] * x[2 * r + 1] - sy;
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
  walls_.clear();
  wall_local_.assign(n, -1);
  for (Index i = 0; i < n; ++i)
    if (implicitly_viscous(p, model, i)) {
      local_[i] = static_cast<Index>(rows_.size());
      rows_.push_back(i);
    } else if (p.kind[i] == Kind::wall && pair_no_slip_ratio(p, model, i) > 0) {
      wall_local_[i] = static_cast<Index>(walls_.size());
      walls_.push_back(i);
    }
  const Index ns = static_cast<Index>(rows_.size());
  ViscousSolveStats s;
  s.unknowns = ns;
  if (ns == 0) return s;
  const auto m2 = static_cast<std::size_t>(2 * ns);
  for (auto* v : {&b_, &x_, &r_, &rhat_, &pv_, &v_, &y_, &s_, &t_, &vtilde_}) v->resize(m2);
  count_.resize(ns);
  wall_count_.resize(ns);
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
    wall_width_ = width_;
  }
  assemble_walls(grid, p, W);
  for (;;) {
    for (auto* v : {&col_, &wall_col_}) v->resize(static_cast<std::size_t>(ns) * width_);
    for (auto* v : {&coef_, &wall_coef_}) v->resize(static_cast<std::size_t>(ns) * width_);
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
    // Jacobi-preconditioned BiCGStab (van der Vorst 1992), shadow residual r^ = r0.
    apply(x_.data(), v_.data());
    Real rr[2];
    fixed_order_sum<2>(ns, partial_, rr, [&](Index r, Real(&acc)[2]) {
      for (int d = 0; d < 2; ++d) {
        const std::size_t k = 2 * r + d;
        r_[k] = b_[k] - v_[k];
        rhat_[k] = r_[k];
        pv_[k] = 0;
        v_[k] = 0;
        acc[0] += r_[k] * r_[k];
        acc[1] += r_[k] * r_[k] * inv_m_[r];
      }
    });
    Real rho = rr[0], rho_old = 1, alpha = 1, omega = 1;
    s.residual = std::sqrt(rr[1]) / bnorm;
    while (s.residual > c.tolerance && s.iterations < c.max_iterations && rho != 0) {
      const Real beta = (rho / rho_old) * (alpha / omega);
#pragma omp parallel for schedule(static)
      for (Index r = 0; r < ns; ++r)
        for (int d = 0; d < 2; ++d) {
          const std::size_t k = 2 * r + d;
          pv_[k] = r_[k] + beta * (pv_[k] - omega * v_[k]);
          y_[k] = pv_[k] / diag_[r];
        }
      apply(y_.data(), v_.data());
      Real rv[1];
      fixed_order_sum<1>(ns, partial_, rv, [&](Index r, Real(&acc)[1]) {
        acc[0] += rhat_[2 * r] * v_[2 * r] + rhat_[2 * r + 1] * v_[2 * r + 1];
      });
      if (!(rv[0] != 0)) break;  // breakdown, reported below
      alpha = rho / rv[0];
      Real sn[1];
      fixed_order_sum<1>(ns, partial_, sn, [&](Index r, Real(&acc)[1]) {
        for (int d = 0; d < 2; ++d) {
          const std::size_t k = 2 * r + d;
          x_[k] += alpha * y_[k];
          s_[k] = r_[k] - alpha * v_[k];
          y_[k] = s_[k] / diag_[r];
          acc[0] += s_[k] * s_[k] * inv_m_[r];
        }
      });
      ++s.iterations;
      if (std::sqrt(sn[0]) / bnorm <= c.tolerance) {
        std::copy(s_.begin(), s_.begin() + static_cast<std::ptrdiff_t>(m2), r_.begin());
        s.residual = std::sqrt(sn[0]) / bnorm;
        break;
      }
      apply(y_.data(), t_.data());
      Real tt[2];
      fixed_order_sum<2>(ns, partial_, tt, [&](Index r, Real(&acc)[2]) {
        for (int d = 0; d < 2; ++d) {
          const std::size_t k = 2 * r + d;
          acc[0] += t_[k] * s_[k];
          acc[1] += t_[k] * t_[k];
        }
      });
      if (!(tt[1] > 0)) break;
      omega = tt[0] / tt[1];
      Real nr[2];
      fixed_order_sum<2>(ns, partial_, nr, [&](Index r, Real(&acc)[2]) {
        for (int d = 0; d < 2; ++d) {
          const std::size_t k = 2 * r + d;
          x_[k] += omega * y_[k];
          r_[k] = s_[k] - omega * t_[k];
          acc[0] += rhat_[k] * r_[k];
          acc[1] += r_[k] * r_[k] * inv_m_[r];
        }
      });
      s.residual = std::sqrt(nr[1]) / bnorm;
      rho_old = rho;
      rho = nr[0];
      if (omega == 0) break;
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
