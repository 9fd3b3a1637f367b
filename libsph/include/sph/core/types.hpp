#pragma once
/// Basic scalar, index and vector types of libsph. SI units throughout (m, s, kg, Pa).
#include <Eigen/Core>
#include <cstdint>

/// Forces inlining of the pair lambdas into the neighbour loops (the only macro besides asserts).
#if defined(__GNUC__)
#define SPH_INLINE __attribute__((always_inline))
#else
#define SPH_INLINE
#endif

namespace sph {

using Real = double;         ///< all physics in double precision
using Index = std::int32_t;  ///< particle index (2^31 particles is far beyond a shared-memory run)
template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;  ///< a point or vector in D dimensions [m, m/s, ...]
template <int D>
using Mat = Eigen::Matrix<Real, D, D>;  ///< a D x D tensor (strain rate [1/s], stress [Pa])
using Vec2 = Vec<2>;

/// What a particle is: a fluid particle that moves; a wall particle that does not; a buffer
/// particle of an open boundary (boundary/open_boundary.hpp), outside the domain with a
/// prescribed state, which its fluid neighbours see as fluid.
enum class Kind : std::int32_t { fluid = 0, wall = 1, buffer = 2 };

}  // namespace sph
