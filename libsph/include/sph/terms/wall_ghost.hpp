#pragma once
/// What a wall neighbour shows to the pair terms (Adami, Hu & Adams 2012, J. Comput. Phys. 231:
/// the dummy particles' state, terms in boundary/dummy_particles.hpp). A wall particle j takes the
/// fluid particle i's phase for the pair tables, and its ghost velocity vw_j (the no-slip
/// extrapolation 2 v_wall - <v_fluid>) in the viscous terms; its pair viscosity is 2 mu_i, the
/// harmonic pair viscosity of two particles of viscosity mu_i. Blends by f_j in {0, 1} (1: a fluid
/// neighbour), exact, so the pair loop has no branch.
#include <sph/core/types.hpp>

namespace sph {

/// The neighbour's velocity component in the viscous terms: v_j for a fluid neighbour, the wall's
/// ghost velocity for a wall.
inline SPH_INLINE Real viscous_neighbor_velocity(Real f_j, Real v_j, Real vw_j) noexcept {
  return f_j * v_j + (1 - f_j) * vw_j;
}

/// The pair viscosity a wall neighbour has with a particle of viscosity mu_i [Pa s].
inline SPH_INLINE Real wall_pair_viscosity(Real mu_i) noexcept { return 2 * mu_i; }

}  // namespace sph
