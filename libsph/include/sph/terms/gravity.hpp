#pragma once
/// The body force of the momentum equation (seed eq. 6): dv_i/dt = (sum of the pair terms) + g,
/// for fluid particles; walls get no acceleration.
#include <sph/core/types.hpp>

namespace sph {

inline SPH_INLINE Real with_gravity(Real pair_acceleration, Real g) noexcept {
  return pair_acceleration + g;
}

}  // namespace sph
