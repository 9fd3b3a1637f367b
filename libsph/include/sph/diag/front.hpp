#pragma once
/// Fronts of a flow advancing along +x: the one binned detector (scan_front) and the one exact,
/// particle-chained one (chain_end), with the wrappers the run folder, the apps and the tests use.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph {

/// The bins of a binned front: columns of width `bin` from x_start (a back wall, a gate).
struct FrontScan {
  Real x_start = 0;  ///< [m]
  Real bin = 0;      ///< [m]
  /// [m] the bins end here and the front is at most this; infinite: as far as particles go.
  Real x_end = std::numeric_limits<Real>::infinity();
  /// [m] a column counts when the top of its selected particles is above this (default: a column
  /// with any selected particle counts).
  Real min_top = -std::numeric_limits<Real>::infinity();
  Real top_offset = 0;  ///< [m] added to a particle's y for the column top (dx / 2: its upper edge)
};

/// The binned front [m]: the right edge of the run of columns, starting at x_start, that count
/// (FrontScan::min_top), over the fluid particles for which selected(i) holds. A droplet
/// separated from the body by an empty column is ignored; x_start if the first column does not
/// count. `top` is scratch (the column tops).
template <int D, class Selected>
Real scan_front(const Particles<D>& p, const FrontScan& f, Selected&& selected,
                std::vector<Real>& top) {
  constexpr Real none = -std::numeric_limits<Real>::infinity();
  const bool bounded = std::isfinite(f.x_end);
  const auto n =
      bounded ? static_cast<std::size_t>(std::ceil((f.x_end - f.x_start) / f.bin)) : std::size_t(0);
  top.assign(n, none);
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) || !selected(i)) continue;
    const Real s = (p.x[i][0] - f.x_start) / f.bin;
    if (bounded ? !(s >= 0 && s < static_cast<Real>(n)) : (!(s >= 0) || s > 1e7)) continue;
    const auto k = static_cast<std::size_t>(s);
    if (k >= top.size()) top.resize(k + 1, none);
    top[k] = std::max(top[k], p.x[i][1] + f.top_offset);
  }
  std::size_t k = 0;
  while (k < top.size() && top[k] > f.min_top) ++k;
  return std::min(f.x_start + static_cast<Real>(k) * f.bin, f.x_end);
}

/// Surge-front position [m]: scan_front over the fluid particles of `phase` (or all), bins of
/// `bin` m from x_start, a column counting if it holds any of them.
template <int D>
Real front_position(const Particles<D>& p, Real x_start, Real bin, int phase = -1) {
  std::vector<Real> top;
  return scan_front(
      p, FrontScan{x_start, bin}, [&](Index i) { return phase < 0 || p.phase[i] == phase; }, top);
}

/// The exact front of particles at `xs` (sorted ascending) advancing from `start`: they are
/// followed in x order while each lies less than `max_gap` beyond the last one reached (those
/// behind `start` are skipped). Returns the last one's x (a particle centre), or nothing if none
/// lies within max_gap of start. No bins: the value moves continuously with the particles.
inline std::optional<Real> chain_end(const std::vector<Real>& xs, Real start, Real max_gap) {
  Real cur = start;
  bool reached = false;
  for (Real x : xs) {
    if (x < cur) continue;
    if (x - cur >= max_gap) break;
    cur = x;
    reached = true;
  }
  if (!reached) return std::nullopt;
  return cur;
}

/// Leading edge of a deposit or flow along +x, exactly: chain_end from the leftmost fluid
/// particle (of `phase`, or all); the x of the last one reached, or -inf if there is none.
template <int D>
Real leading_particle_x(const Particles<D>& p, Real max_gap, int phase = -1) {
  std::vector<Real> xs;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && (phase < 0 || p.phase[i] == phase)) xs.push_back(p.x[i][0]);
  if (xs.empty()) return -std::numeric_limits<Real>::infinity();
  std::sort(xs.begin(), xs.end());
  return *chain_end(xs, xs.front(), max_gap);
}

}  // namespace sph
