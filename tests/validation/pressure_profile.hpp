#pragma once
// Test helper: compare the fluid pressure of a resting tank with an exact profile p_exact(y),
// as means over horizontal layers 2 dx thick, for particles deeper than 5 dx below the surface H.
#include <algorithm>
#include <cmath>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph::test {

/// Worst |mean p / mean p_exact - 1| over the layers (the pressure "along the depth").
template <class Exact>
Real worst_layer_error(const Particles<2>& p, Real H, Real dx, Exact&& p_exact) {
  const int layers = static_cast<int>(H / (2 * dx));
  std::vector<Real> sum_p(layers, 0), sum_exact(layers, 0);
  for (Index i = 0; i < p.size(); ++i) {
    const Real y = p.x[i][1];
    if (!p.is_fluid(i) || H - y < 5 * dx) continue;  // away from the free surface
    const int k = std::clamp(static_cast<int>(y / (2 * dx)), 0, layers - 1);
    sum_p[k] += p.p[i];
    sum_exact[k] += p_exact(y);
  }
  Real worst = 0;
  for (int k = 0; k < layers; ++k)
    if (sum_exact[k] > 0) worst = std::max(worst, std::abs(sum_p[k] / sum_exact[k] - 1));
  return worst;
}

}  // namespace sph::test
