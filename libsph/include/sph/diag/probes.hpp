#pragma once
/// Probes: the fluid's pressure and velocity at points, interpolated with the kernel and
/// Shepard-normalised over fluid neighbours only,
///   q(x) = sum_j q_j V_j W(x - x_j) / sum_j V_j W(x - x_j),  V_j = m_j / rho_j,
/// so a probe on a wall or at a free surface reads the fluid beside it (a wall-pressure probe
/// for impact loads). The denominator, the kernel sum, is written with the values: 1 inside the
/// fluid, about 0.5 on a flat wall or a free surface, 0 in air (no fluid within the support:
/// the values are NaN).
///
/// Shepard's value is the fluid's mean over the support, centred on the neighbours' weighted mean
/// position: on a wall that centre lies about h inside the fluid, so a wall probe in hydrostatic
/// water reads about rho g h low. The `linear` interpolation (a first-order moving least squares,
/// e.g. Dilts 1999) fits q(x_j) ~ a + b . (x_j - x) with the same weights and returns a: exact for
/// linear fields also at a wall or the surface, where it extrapolates from one side.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/particles/particles.hpp>
#include <utility>
#include <vector>

namespace sph {

/// How a probe weighs its neighbours: the Shepard-normalised kernel sum (a weighted mean) or the
/// first-order moving least squares fit (exact for linear fields, also one-sided).
enum class ProbeInterpolation { shepard, linear };

/// One probe sample: pressure [Pa], velocity [m/s], kernel sum [-], fluid neighbours [-].
struct ProbeValue {
  Real p = std::numeric_limits<Real>::quiet_NaN();
  Vec2 v = Vec2::Constant(std::numeric_limits<Real>::quiet_NaN());
  Real kernel_sum = 0;
  int neighbours = 0;
};

/// The fluid particles near a set of points, binned once per sample in square cells of the
/// kernel support over the points' bounding box: finding a point's neighbours scans 3 x 3 cells.
class ProbeBins {
 public:
  ProbeBins(const Particles<2>& p, const std::vector<Vec2>& points, Real support) : cell_(support) {
    if (points.empty()) return;
    lo_ = hi_ = points.front();
    for (const Vec2& x : points) {
      lo_ = lo_.cwiseMin(x);
      hi_ = hi_.cwiseMax(x);
    }
    lo_.array() -= support;
    hi_.array() += support;
    nx_ = static_cast<long>(std::floor((hi_[0] - lo_[0]) / cell_)) + 1;
    for (Index j = 0; j < p.size(); ++j) {
      if (!p.is_fluid(j)) continue;
      const Vec2& x = p.x[j];
      if ((x.array() < lo_.array()).any() || (x.array() > hi_.array()).any()) continue;
      keyed_.emplace_back(key(x), j);
    }
    std::sort(keyed_.begin(), keyed_.end());
  }
  /// f(j) for each binned particle in the 3 x 3 cells around x.
  template <class F>
  void for_near(const Vec2& x, F&& f) const {
    const long cx = cell_of(x[0] - lo_[0]), cy = cell_of(x[1] - lo_[1]);
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        if (cx + dx < 0 || cy + dy < 0 || cx + dx >= nx_) continue;
        const long k = (cy + dy) * nx_ + (cx + dx);
        auto it = std::lower_bound(keyed_.begin(), keyed_.end(), std::pair<long, Index>(k, 0));
        for (; it != keyed_.end() && it->first == k; ++it) f(it->second);
      }
  }

 private:
  long cell_of(Real d) const { return static_cast<long>(std::floor(d / cell_)); }
  long key(const Vec2& x) const { return cell_of(x[1] - lo_[1]) * nx_ + cell_of(x[0] - lo_[0]); }
  Real cell_;
  Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();
  long nx_ = 1;
  std::vector<std::pair<long, Index>> keyed_;  // (cell, particle), sorted
};

/// The probe value at x from the fluid particles the bins hold, with kernel W. `linear` falls
/// back to Shepard where the neighbours do not span the plane (fewer than 6, or the scaled moment
/// matrix's smallest eigenvalue below 1e-3 of its largest: e.g. a point that a single row of
/// particles reaches; a corner of the fluid still has neighbours on two sides and is fitted).
template <class K>
ProbeValue probe_value(const Particles<2>& p, const K& W, const ProbeBins& bins, const Vec2& x,
                       ProbeInterpolation method = ProbeInterpolation::shepard) {
  const Real support2 = W.support() * W.support();
  const Real inv_s = 1 / W.support();
  // Moments of the weights in the offsets d = (x_j - x) / support, and of the fields: row 0 of rhs
  // is sum w q, rows 1-2 sum w q d, for q = p, vx, vy (columns).
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero(), rhs = Eigen::Matrix3d::Zero();
  int n = 0;
  bins.for_near(x, [&](Index j) {
    const Vec2 d = p.x[j] - x;
    const Real r2 = d.squaredNorm();
    if (r2 >= support2) return;
    const Real w = p.m[j] / p.rho[j] * W.w(std::sqrt(r2));
    const Eigen::Vector3d b(1, d[0] * inv_s, d[1] * inv_s);
    const Eigen::Vector3d q(p.p[j], p.v[j][0], p.v[j][1]);
    M.noalias() += w * b * b.transpose();
    rhs.noalias() += w * b * q.transpose();
    ++n;
  });
  ProbeValue out;
  out.kernel_sum = M(0, 0);
  out.neighbours = n;
  if (!(M(0, 0) > 0)) return out;
  if (method == ProbeInterpolation::linear && n >= 6) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M / M(0, 0), Eigen::EigenvaluesOnly);
    const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
    if (ev[0] > 1e-3 * ev[2]) {
      const Eigen::Matrix3d coef = M.ldlt().solve(rhs);  // row 0: the values at x
      out.p = coef(0, 0);
      out.v = Vec2(coef(0, 1), coef(0, 2));
      return out;
    }
  }
  out.p = rhs(0, 0) / M(0, 0);
  out.v = Vec2(rhs(0, 1), rhs(0, 2)) / M(0, 0);
  return out;
}

}  // namespace sph
