#pragma once
/// Adaptive time step: the smallest of the acoustic CFL, force and viscous limits
/// (Monaghan 1992; Morris et al. 1997), and which one it was.
///   dt_cfl = C_cfl h / (c_max + |v|_max),  dt_f = C_f sqrt(h / |a|_max),  dt_v = s C_v h^2 /
///   nu_max
/// with nu_max the largest kinematic viscosity of any explicitly integrated phase (HBP phases:
/// their cap eta_max / rho0); the implicitly integrated phases (terms/implicit_viscosity.hpp) do
/// not limit it; s is the integrator's viscous stability share (1, or 1/2 for the leapfrog).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>

namespace sph {

struct TimeStepControl {
  bool fixed = false;
  Real dt_fixed = 1e-5;                           ///< [s]
  Real cfl = 0.2, force = 0.25, viscous = 0.125;  ///< [-]
  /// [-] the integrator's share of the viscous limit: 1 for the symplectic scheme, 1/2 for the
  /// leapfrog (its stability interval for a diffusive mode is half as long; integrate/leapfrog.hpp)
  Real viscous_stability = 1;
};

struct StepLimit {
  Real dt;
  DtLimit limit;
};

/// Maxima over fluid particles of |v|^2, |a|^2 and the sound speed: a max-reduction, so the same
/// for any thread count.
struct FluidMaxima {
  Real v2 = 0, a2 = 0, c = 0;  ///< [m^2/s^2], [m^2/s^4], [m/s]
};
template <int D>
FluidMaxima fluid_maxima(const Particles<D>& p, const Model<D>& model) {
  Real v2 = 0, a2 = 0, cmax = 0;
  const Index n = p.size();
#pragma omp parallel for schedule(static) reduction(max : v2, a2, cmax)
  for (Index i = 0; i < n; ++i) {
    if (!p.is_fluid(i)) continue;
    v2 = std::max(v2, p.v[i].squaredNorm());
    a2 = std::max(a2, p.a[i].squaredNorm());
    const Tait& e = model.eos[p.phase[i]];
    const Real s = std::max(p.rho[i] / e.rho0, Real(0));
    cmax = std::max(cmax, e.c0 * s * s * s);  // c = c0 (rho/rho0)^3 for gamma = 7
  }
  return {v2, a2, cmax};
}

/// The acoustic limit C_cfl h / (c_max + |v|_max) [s].
inline Real acoustic_limit(const FluidMaxima& m, Real h, const TimeStepControl& c) noexcept {
  return c.cfl * h / (m.c + std::sqrt(m.v2));
}

/// The largest kinematic viscosity eta_i / rho_i [m^2/s] of the explicitly integrated particles of
/// the turbulent phases (their eddy viscosity, terms/turbulent_viscosity.hpp); 0 in a laminar
/// scene.
template <int D>
Real turbulent_kinematic_viscosity(const Particles<D>& p, const Model<D>& model) {
  if (!model.turbulence.on() || !p.has_apparent_viscosity()) return 0;
  Real nu = 0;
  const Index n = p.size();
#pragma omp parallel for schedule(static) reduction(max : nu)
  for (Index i = 0; i < n; ++i)
    if (p.is_fluid(i) && model.is_turbulent(p.phase[i]) && !model.is_implicit(p.phase[i]))
      nu = std::max(nu, p.eta[i] / p.rho[i]);
  return nu;
}

template <int D>
StepLimit next_time_step(const Particles<D>& p, const Model<D>& model, const TimeStepControl& c) {
  if (c.fixed) return {c.dt_fixed, DtLimit::fixed};
  const FluidMaxima m = fluid_maxima(p, model);
  const Real a2 = m.a2;
  const Real inf = std::numeric_limits<Real>::infinity();
  // Implicit phases do not limit dt; an eddy viscosity does, as large as it is now.
  const Real nu =
      std::max(model.explicit_kinematic_viscosity(), turbulent_kinematic_viscosity(p, model));
  StepLimit s{acoustic_limit(m, model.h, c), DtLimit::cfl};
  const Real dtf = a2 > 0 ? c.force * std::sqrt(model.h / std::sqrt(a2)) : inf;
  if (dtf < s.dt) s = {dtf, DtLimit::force};
  const Real dtv = nu > 0 ? c.viscous_stability * c.viscous * model.h * model.h / nu : inf;
  if (dtv < s.dt) s = {dtv, DtLimit::viscous};
  return s;
}

}  // namespace sph
