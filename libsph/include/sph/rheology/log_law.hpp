#pragma once
/// The rough-wall law of the wall (Nikuradse 1933; e.g. Schlichting, Boundary-Layer Theory, ch.
/// 17): in the log layer over a wall of equivalent sand roughness k_s, the speed parallel to the
/// wall at a height y above it is
///   u / u* = (1 / kappa) ln(30 y / k_s),   kappa = 0.41,
/// and the wall shear stress tau_w = rho u*^2 (docs/theory.md section 15). Fully rough regime
/// (k_s u* / nu > 70): the grains of a sand bed and the roughness of a flume at the speeds of our
/// scenes. Below y = e k_s / 30 (ln < 1) the law is held at ln = 1: the sample sits inside the
/// roughness layer, where no log law holds.
#include <algorithm>
#include <cmath>
#include <sph/core/types.hpp>

namespace sph {

struct RoughLogLaw {
  static constexpr Real kVonKarman = 0.41;
  Real ks = 0;  ///< [m] equivalent sand roughness (a sand bed: 2.5 d50)

  /// The friction velocity [m/s] of a flow at speed u [m/s] parallel to the wall, y [m] above it.
  Real friction_velocity(Real u, Real y) const noexcept {
    const Real l = std::log(std::max(30 * y / ks, Real(2.718281828459045)));
    return kVonKarman * u / l;
  }
  /// The wall shear stress [Pa] on a wall under water of density rho [kg/m^3] at speed u [m/s],
  /// y [m] above it.
  Real shear_stress(Real u, Real y, Real rho) const noexcept {
    const Real us = friction_velocity(u, y);
    return rho * us * us;
  }
  /// The speed at height y [m] of a flow of friction velocity u_star [m/s] (the inverse law).
  Real velocity(Real u_star, Real y) const noexcept {
    return u_star / kVonKarman * std::log(30 * y / ks);
  }
};

/// Keulegan's (1938) resistance law of a wide rough open channel: the depth-mean velocity [m/s] of
/// a uniform flow of depth H [m] and friction velocity u_star [m/s] over roughness k_s [m],
///   U / u* = 6.25 + 5.75 log10(H / k_s).
inline Real keulegan_velocity(Real u_star, Real H, Real ks) noexcept {
  return u_star * (Real(6.25) + Real(5.75) * std::log10(H / ks));
}

}  // namespace sph
