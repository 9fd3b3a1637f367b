#pragma once
/// The kernels by name, and the one place a scene's kernel name becomes a type.
#include <sph/kernels/cubic_spline.hpp>
#include <sph/kernels/wendland_c2.hpp>
#include <stdexcept>
#include <string>

namespace sph {

/// grad_factor of kernel W with its smoothing length scaled by s (evolving h: s = h_ij / h):
/// F(r; s h) = F(r / s; h) / s^(D + 2), exact for every kernel of the form h^-D f(r / h).
template <int D, template <int> class K>
inline SPH_INLINE Real scaled_grad_factor(const K<D>& W, Real r, Real s) noexcept {
  const Real inv = 1 / s, inv2 = inv * inv;
  Real f = W.grad_factor(r * inv) * inv2;
  for (int d = 0; d < D; ++d) f *= inv;
  return f;
}

/// Calls f(kernel) with the kernel type named `name`, constructed with smoothing length h.
template <int D, class F>
decltype(auto) with_kernel(const std::string& name, Real h, F&& f) {
  if (name == "wendland_c2") return f(WendlandC2<D>(h));
  if (name == "cubic_spline") return f(CubicSpline<D>(h));
  throw std::invalid_argument("unknown kernel '" + name + "' (allowed: wendland_c2, cubic_spline)");
}

}  // namespace sph
