#pragma once
/// Pressure from density through each phase's Tait equation (seed eq. 8), for fluid particles
/// and, with dynamic boundary particles, for walls too.
#include <algorithm>
#include <cmath>
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>

namespace sph {

template <int D>
void update_pressure(Particles<D>& p, const Model<D>& model) {
  const bool walls_too = model.boundary == BoundaryMethod::dynamic;
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    if (p.is_fluid(i) || walls_too) p.p[i] = model.eos[p.phase[i]].pressure(p.rho[i]);
}

/// Evolving smoothing length: h_i = h (rho0_i / rho_i)^(1/D), the exact integral of
/// dh_i/dt = -(h_i / (D rho_i)) drho_i/dt (the consistent form of the seed's eq. 4), clamped to
/// [h / h_ratio_max, h h_ratio_max]; walls keep h.
template <int D>
void update_smoothing_length(Particles<D>& p, const Model<D>& model) {
  const Index n = p.size();
  const Real lo = model.h / Model<D>::h_ratio_max, hi = model.h * Model<D>::h_ratio_max;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!p.is_fluid(i)) {
      p.h[i] = model.h;
      continue;
    }
    const Real ratio = model.eos[p.phase[i]].rho0 / p.rho[i];
    const Real s = D == 2 ? std::sqrt(ratio) : std::pow(ratio, Real(1) / D);
    p.h[i] = std::clamp(model.h * s, lo, hi);
  }
}

}  // namespace sph
