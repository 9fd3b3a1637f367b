#pragma once
/// Symplectic position-Verlet scheme (Leimkuhler & Reich 2004; as in DualSPHysics, Dominguez et
/// al. 2022), two rate evaluations per step:
///   predictor: x* = x + dt/2 v,  v* = v + dt/2 a(n),   rho* = rho + dt/2 drho(n)
///   corrector: v' = v + dt a(*), x' = x + dt/2 (v + v'), rho' = rho + dt drho(*)
/// Fluid particles move; walls translate at their prescribed velocity; with dynamic boundary
/// particles walls also carry a density. With implicit viscosity (docs/theory.md section 13) the
/// implicitly integrated particles take a(n) + a_visc in the predictor and their corrector velocity
/// from the backward-Euler viscous solve.
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>

namespace sph {

template <int D>
void save_state(Particles<D>& p) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    p.x0[i] = p.x[i];
    p.v0[i] = p.v[i];
    p.rho0[i] = p.rho[i];
  }
}

template <int D>
void predict(Particles<D>& p, Real half_dt, bool wall_density) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    p.x[i] = p.x0[i] + half_dt * p.v0[i];
    if (p.is_fluid(i)) {
      p.v[i] = p.v0[i] + half_dt * p.a[i];
      p.rho[i] = p.rho0[i] + half_dt * p.drho[i];
    } else if (wall_density) {
      p.rho[i] = p.rho0[i] + half_dt * p.drho[i];
    }
  }
}

/// No particle's new velocity comes from elsewhere (the plain scheme).
struct NoSolvedVelocity {
  constexpr bool operator()(Index) const noexcept { return false; }
};

/// The corrector. `solved(i)` is true for the particles whose new velocity v' is already in p.v
/// (the implicit viscous solve, terms/implicit_viscosity.hpp); their positions use it.
template <int D, class Solved = NoSolvedVelocity>
void correct(Particles<D>& p, Real dt, bool wall_density, Solved solved = {}) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (p.is_fluid(i)) {
      if (!solved(i)) p.v[i] = p.v0[i] + dt * p.a[i];
      p.x[i] = p.x0[i] + (Real(0.5) * dt) * (p.v0[i] + p.v[i]);
      p.rho[i] = p.rho0[i] + dt * p.drho[i];
    } else {
      p.x[i] = p.x0[i] + dt * p.v0[i];
      if (wall_density) p.rho[i] = p.rho0[i] + dt * p.drho[i];
    }
  }
}

/// Wraps positions into [lo, lo + period) along a periodic x.
template <int D>
void wrap_periodic_x(Particles<D>& p, Real lo, Real period) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Real& x = p.x[i][0];
    if (x < lo)
      x += period;
    else if (x >= lo + period)
      x -= period;
  }
}

}  // namespace sph
