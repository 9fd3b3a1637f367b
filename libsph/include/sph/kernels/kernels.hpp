#pragma once
/// The kernels by name, and the one place a scene's kernel name becomes a type.
#include <sph/kernels/cubic_spline.hpp>
#include <sph/kernels/wendland_c2.hpp>
#include <stdexcept>
#include <string>

namespace sph {

/// Calls f(kernel) with the kernel type named `name`, constructed with smoothing length h.
template <int D, class F>
decltype(auto) with_kernel(const std::string& name, Real h, F&& f) {
  if (name == "wendland_c2") return f(WendlandC2<D>(h));
  if (name == "cubic_spline") return f(CubicSpline<D>(h));
  throw std::invalid_argument("unknown kernel '" + name + "' (allowed: wendland_c2, cubic_spline)");
}

}  // namespace sph
