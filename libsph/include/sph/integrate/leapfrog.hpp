#pragma once
/// Kick-drift-kick leapfrog with a predicted state, one rate evaluation per step (velocity
/// Verlet; in SPH as in Springel 2005, MNRAS 364, 1105, section 4, with the density kicked like
/// the velocity). With a(n), drho(n) the rates of the previous step's evaluation:
///   kick-drift: v^h = v + dt/2 a(n),  rho^h = rho + dt/2 drho(n),  x' = x + dt v^h,
///               predicted for the evaluation: v~ = v^h + dt/2 a(n),  rho~ = rho^h + dt/2 drho(n)
///   evaluate:   a(n+1), drho(n+1) at (x', v~, rho~)
///   kick:       v' = v^h + dt/2 a(n+1),  rho' = rho^h + dt/2 drho(n+1)
/// Second order, time-reversible for the pressure part, half the force evaluations of the
/// symplectic scheme. Its stability interval for a viscous (diffusive) mode is half the
/// symplectic one (docs/theory.md section 6), so the viscous time-step limit is halved. v^h and
/// rho^h live in v0 and rho0, the rates in a and drho: all four persistent
/// (Particles::enable_carried_rates). Walls and buffer particles move at their velocity, as in
/// the symplectic scheme; dynamic walls kick their density. With implicit viscosity the
/// implicitly integrated particles take their new velocity from the solve (scene/simulation.hpp).
#include <sph/integrate/symplectic.hpp>
#include <sph/particles/particles.hpp>

namespace sph {

/// The first kick, the drift, and the predicted state of the evaluation.
template <int D>
void kick_drift(Particles<D>& p, Real dt, bool wall_density) {
  const Index n = p.size();
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const bool fluid = p.is_fluid(i);
    if (fluid) {
      p.v0[i] = p.v[i] + half * p.a[i];
      p.x[i] += dt * p.v0[i];
      p.v[i] = p.v0[i] + half * p.a[i];
    } else {
      p.x[i] += dt * p.v[i];
    }
    if (fluid || wall_density) {
      p.rho0[i] = p.rho[i] + half * p.drho[i];
      p.rho[i] = p.rho0[i] + half * p.drho[i];
    }
  }
}

/// The second kick, with the rates evaluated at the drifted, predicted state. `solved(i)` is
/// true for the particles whose new velocity is in p.v already (the implicit viscous solve).
template <int D, class Solved = NoSolvedVelocity>
void kick(Particles<D>& p, Real dt, bool wall_density, Solved solved = {}) {
  const Index n = p.size();
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const bool fluid = p.is_fluid(i);
    if (fluid && !solved(i)) p.v[i] = p.v0[i] + half * p.a[i];
    if (fluid || wall_density) p.rho[i] = p.rho0[i] + half * p.drho[i];
  }
}

}  // namespace sph
