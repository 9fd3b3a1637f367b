#pragma once
/// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h:
/// W(q) = alpha_d (1 - q/2)^4 (2q + 1), q = r / h <= 2, alpha_2 = 7/(4 pi h^2), alpha_3 = 21/(16 pi
/// h^3).
#include <algorithm>
#include <numbers>
#include <sph/core/types.hpp>

namespace sph {

template <int D>
struct WendlandC2 {
  static_assert(D == 2 || D == 3, "Wendland C2 is defined here for 2D and 3D");
  static constexpr const char* name = "wendland_c2";
  static constexpr Real support_factor = 2.0;

  Real h, alpha, inv_h;

  explicit WendlandC2(Real h_) : h(h_), alpha(norm(h_)), inv_h(1 / h_) {}

  static constexpr Real norm(Real h) {
    constexpr Real pi = std::numbers::pi_v<Real>;
    if constexpr (D == 2)
      return 7 / (4 * pi * h * h);
    else
      return 21 / (16 * pi * h * h * h);
  }
  Real support() const noexcept { return support_factor * h; }

  // Branch-free (1 - q/2 clipped at 0), so pair loops that call these if-convert and vectorise.
  Real w(Real r) const noexcept {
    const Real q = r * inv_h;
    const Real s = std::max(1 - Real(0.5) * q, Real(0)), s2 = s * s;
    return alpha * s2 * s2 * (2 * q + 1);
  }
  /// (dW/dr) / r = -5 alpha (1 - q/2)^3 / h^2: finite at r = 0.
  Real grad_factor(Real r) const noexcept {
    const Real q = r * inv_h;
    const Real s = std::max(1 - Real(0.5) * q, Real(0));
    return Real(-5) * alpha * inv_h * inv_h * s * s * s;
  }
  Vec<D> grad(const Vec<D>& xij, Real r) const noexcept { return grad_factor(r) * xij; }
};

}  // namespace sph
