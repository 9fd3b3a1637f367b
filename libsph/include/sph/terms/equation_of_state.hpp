#pragma once
/// Pressure from density through each phase's Tait equation (seed eq. 8), for fluid particles
/// and, with dynamic boundary particles, for walls too.
#include <sph/core/model.hpp>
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

}  // namespace sph
