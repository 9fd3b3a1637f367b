#pragma once
/// Probes: the fluid's pressure and velocity at points, interpolated with the kernel and
/// Shepard-normalised over fluid neighbours only,
///   q(x) = sum_j q_j V_j W(x - x_j) / sum_j V_j W(x - x_j),  V_j = m_j / rho_j,
/// so a probe on a wall or at a free surface reads the fluid beside it (a wall-pressure probe
/// for impact loads). The denominator, the kernel sum, is written with the values: 1 inside the
/// fluid, about 0.5 on a flat wall or a free surface, 0 in air (no fluid within the support:
/// the values are NaN).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/particles/particles.hpp>
#include <utility>
#include <vector>

namespace sph {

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

/// The probe value at x from the fluid particles the bins hold, with kernel W.
template <class K>
ProbeValue probe_value(const Particles<2>& p, const K& W, const ProbeBins& bins, const Vec2& x) {
  const Real support2 = W.support() * W.support();
  Real sum = 0, sp = 0;
  Vec2 sv = Vec2::Zero();
  int n = 0;
  bins.for_near(x, [&](Index j) {
    const Real r2 = (x - p.x[j]).squaredNorm();
    if (r2 >= support2) return;
    const Real w = p.m[j] / p.rho[j] * W.w(std::sqrt(r2));
    sum += w;
    sp += w * p.p[j];
    sv += w * p.v[j];
    ++n;
  });
  ProbeValue out;
  out.kernel_sum = sum;
  out.neighbours = n;
  if (sum > 0) {
    out.p = sp / sum;
    out.v = sv / sum;
  }
  return out;
}

}  // namespace sph
