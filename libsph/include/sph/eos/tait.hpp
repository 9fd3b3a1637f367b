#pragma once
/// Tait equation of state (Batchelor 1967; Monaghan 1994), seed eq. 8:
/// p = B ((rho / rho0)^gamma - 1), B = c0^2 rho0 / gamma, gamma = 7.
#include <cmath>
#include <sph/core/types.hpp>

namespace sph {

struct Tait {
  Real rho0;  ///< reference density [kg/m^3]
  Real c0;    ///< speed of sound at rho0 [m/s]
  Real gamma = 7;
  Real B = c0 * c0 * rho0 / gamma;  ///< stiffness [Pa]

  Tait(Real rho0_, Real c0_, Real gamma_ = 7)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(c0_ * c0_ * rho0_ / gamma_) {}

  /// p(rho) [Pa]
  Real pressure(Real rho) const noexcept {
    const Real s = rho / rho0;
    if (gamma == 7) {
      const Real s2 = s * s, s3 = s2 * s;
      return B * (s3 * s3 * s - 1);
    }
    return B * (std::pow(s, gamma) - 1);
  }
  /// rho(p) [kg/m^3], the inverse; p must exceed -B.
  Real density(Real p) const noexcept { return rho0 * std::pow(1 + p / B, 1 / gamma); }
  /// c(rho) = c0 (rho/rho0)^((gamma-1)/2) [m/s]
  Real sound_speed(Real rho) const noexcept { return c0 * std::pow(rho / rho0, (gamma - 1) / 2); }
};

}  // namespace sph
