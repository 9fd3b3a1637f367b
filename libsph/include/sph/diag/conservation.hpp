#pragma once
/// Global budgets of the fluid particles: mass per phase, momentum, kinetic and potential energy,
/// speed and density extremes. Sums in index order (serial), so they are reproducible bit for bit.
/// In 2D every extensive quantity is per metre of width.
#include <algorithm>
#include <limits>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph {

template <int D>
struct Budget {
  Index fluid = 0;                                                    ///< fluid particle count
  std::vector<Real> mass;                                             ///< per phase [kg (/m in 2D)]
  Vec<D> momentum = Vec<D>::Zero();                                   ///< [kg m/s (/m)]
  Real kinetic = 0;                                                   ///< [J (/m)]
  Real potential = 0;                                                 ///< -sum m g.x [J (/m)]
  Real max_speed = 0;                                                 ///< [m/s]
  Real rho_min = std::numeric_limits<Real>::infinity(), rho_max = 0;  ///< [kg/m^3]
};

template <int D>
Budget<D> fluid_budget(const Particles<D>& p, std::size_t phases, const Vec<D>& gravity) {
  Budget<D> b;
  b.mass.assign(phases, 0);
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    ++b.fluid;
    b.mass[p.phase[i]] += p.m[i];
    b.momentum += p.m[i] * p.v[i];
    const Real v2 = p.v[i].squaredNorm();
    b.kinetic += Real(0.5) * p.m[i] * v2;
    b.potential -= p.m[i] * gravity.dot(p.x[i]);
    b.max_speed = std::max(b.max_speed, v2);
    b.rho_min = std::min(b.rho_min, p.rho[i]);
    b.rho_max = std::max(b.rho_max, p.rho[i]);
  }
  b.max_speed = std::sqrt(b.max_speed);
  return b;
}

/// Mass of the fluid particles of one phase [kg (/m in 2D)], summed over the sorted particle
/// masses: independent of the particle order (which sorting and removal change), so bit-identical
/// while no particle is lost or changed. `scratch` keeps the phase's masses, sorted (its size is
/// the phase's particle count; no allocation once sized).
template <int D>
Real phase_mass(const Particles<D>& p, int phase, std::vector<Real>& scratch) {
  scratch.clear();
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == phase) scratch.push_back(p.m[i]);
  std::sort(scratch.begin(), scratch.end());
  Real m = 0;
  for (Real x : scratch) m += x;
  return m;
}

}  // namespace sph
