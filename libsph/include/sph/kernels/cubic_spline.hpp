#pragma once
/// Cubic B-spline (M4) kernel of Monaghan & Lattanzio (1985), as written in the seed paper's eq. 3:
/// W(q) = alpha_d { 2/3 - q^2 + q^3/2 (0 <= q < 1); (2 - q)^3 / 6 (1 <= q < 2); 0 }, q = r / h,
/// alpha_d = 1/h (1D), 15/(7 pi h^2) (2D), 3/(2 pi h^3) (3D). Support radius 2h.
#include <algorithm>
#include <numbers>
#include <sph/core/types.hpp>

namespace sph {

template <int D>
struct CubicSpline {
  static_assert(D >= 1 && D <= 3);
  static constexpr const char* name = "cubic_spline";
  static constexpr Real support_factor = 2.0;  ///< support radius / h

  Real h;      ///< smoothing length [m]
  Real alpha;  ///< normalisation [1/m^D]
  Real inv_h;

  explicit CubicSpline(Real h_) : h(h_), alpha(norm(h_)), inv_h(1 / h_) {}

  static constexpr Real norm(Real h) {
    constexpr Real pi = std::numbers::pi_v<Real>;
    if constexpr (D == 1)
      return 1 / h;
    else if constexpr (D == 2)
      return 15 / (7 * pi * h * h);
    else
      return 3 / (2 * pi * h * h * h);
  }
  Real support() const noexcept { return support_factor * h; }

  // Branch-free: both pieces are evaluated and one is selected, so pair loops that call these
  // if-convert and vectorise (a branch around a load of alpha or inv_h blocks that).

  /// W(r) [1/m^D]
  Real w(Real r) const noexcept {
    const Real q = r * inv_h;
    const Real inner = alpha * (Real(2) / 3 - q * q + Real(0.5) * q * q * q);
    const Real s = std::max(2 - q, Real(0));
    const Real outer = alpha * s * s * s / 6;
    return q < 1 ? inner : outer;
  }
  /// F(r) = (dW/dr) / r, so that grad_i W_ij = F(r) x_ij with x_ij = x_i - x_j. Finite at r = 0.
  Real grad_factor(Real r) const noexcept {
    const Real q = r * inv_h;
    const Real a = alpha * inv_h * inv_h;
    const Real inner = a * (Real(-2) + Real(1.5) * q);
    const Real s = std::max(2 - q, Real(0));
    const Real outer = -a * Real(0.5) * s * s / std::max(q, Real(1));
    return q < 1 ? inner : outer;
  }
  Vec<D> grad(const Vec<D>& xij, Real r) const noexcept { return grad_factor(r) * xij; }
};

}  // namespace sph
