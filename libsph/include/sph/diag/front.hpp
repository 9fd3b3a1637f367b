#pragma once
/// Surge-front position of a flow advancing along +x. Fluid particles are binned in x (bins of
/// `bin` m starting at x_start, the back wall); the front is the right edge of the contiguous run
/// of occupied bins that starts at x_start. A droplet separated from the body by an empty bin
/// is ignored. Returns x_start if the first bin is empty.
#include <cmath>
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

}  // namespace sph
