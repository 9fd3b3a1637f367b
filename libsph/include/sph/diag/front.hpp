#pragma once
/// Surge-front position of a flow advancing along +x. Fluid particles are binned in x (bins of
/// `bin` m starting at x_start, the back wall); the front is the right edge of the contiguous run
/// of occupied bins that starts at x_start. A droplet separated from the body by an empty bin
/// is ignored. Returns x_start if the first bin is empty.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph {

template <int D>
Real front_position(const Particles<D>& p, Real x_start, Real bin, int phase = -1) {
  std::vector<char> occupied;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) || (phase >= 0 && p.phase[i] != phase)) continue;
    const Real s = (p.x[i][0] - x_start) / bin;
    if (!(s >= 0) || s > 1e7) continue;
    const std::size_t k = static_cast<std::size_t>(s);
    if (k >= occupied.size()) occupied.resize(k + 1, 0);
    occupied[k] = 1;
  }
  std::size_t k = 0;
  while (k < occupied.size() && occupied[k]) ++k;
  return x_start + static_cast<Real>(k) * bin;
}

/// Leading edge of a deposit or flow along +x, exactly: the fluid particles (of `phase`, or all)
/// sorted by x, followed from the leftmost while consecutive particles are less than `max_gap`
/// apart in x; returns the x of the last one reached (a particle centre) or -inf if none.
template <int D>
Real leading_particle_x(const Particles<D>& p, Real max_gap, int phase = -1) {
  std::vector<Real> xs;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && (phase < 0 || p.phase[i] == phase)) xs.push_back(p.x[i][0]);
  if (xs.empty()) return -std::numeric_limits<Real>::infinity();
  std::sort(xs.begin(), xs.end());
  std::size_t k = 0;
  while (k + 1 < xs.size() && xs[k + 1] - xs[k] < max_gap) ++k;
  return xs[k];
}

}  // namespace sph
