#pragma once
/// Eddy viscosities of a turbulent Newtonian fluid, nu_t = l^2 |S| [m^2/s], with |S| = sqrt(2 S:S)
/// the shear rate of the resolved flow and l a length [m] (docs/theory.md section 15):
///  - Smagorinsky's sub-particle-scale closure as WCSPH carries it (Dalrymple & Rogers 2006,
///    Coastal Eng. 53:141, eq. 12; DualSPHysics' "Laminar+SPS"): l = C_s Delta with the filter
///    width Delta = dx, C_s = 0.12. The isotropic part of their SPS stress, (2/3) rho C_I Delta^2
///    |S|^2, is a pressure: with the weakly compressible equation of state it is absorbed into p
///    (as in LES of incompressible flow), so only the deviatoric part is carried.
///  - Prandtl's mixing length with the distance d to the nearest wall or bed, l = min(kappa d,
///    l_max), kappa = 0.41 (Prandtl 1925; the cap l_max = 0.09 delta of a boundary layer of
///    thickness delta after Escudier 1966). In steady uniform open-channel flow it gives the log
///    law near the bed, du/dz = u* / (kappa z), which the Smagorinsky length, set by dx, cannot:
///    a 2D SPH flow at dx of centimetres resolves no turbulent eddies, so nothing else carries
///    their stress (Shi et al. 2019, Math. Probl. Eng. 1573049, found the same on rough beds).
#include <algorithm>
#include <sph/core/types.hpp>

namespace sph {

/// Smagorinsky's sub-particle-scale eddy viscosity (Dalrymple & Rogers 2006).
struct Smagorinsky {
  Real cs = 0.12;  ///< [-] Smagorinsky constant
  Real delta = 0;  ///< [m] filter width, the particle spacing dx
  /// [m^2/s] at shear rate `gdot` [1/s] (the wall distance plays no part).
  Real nu_t(Real gdot, Real /*wall_distance*/ = 0) const noexcept {
    const Real l = cs * delta;
    return l * l * gdot;
  }
};

/// Prandtl's mixing length with the distance to the nearest wall or bed, capped (Escudier 1966).
struct MixingLength {
  static constexpr Real kVonKarman = 0.41;
  Real length_max = 0;  ///< [m] the cap of kappa d
  /// [m^2/s] at shear rate `gdot` [1/s] and distance `d` [m] from the nearest wall or bed surface.
  Real nu_t(Real gdot, Real d) const noexcept {
    const Real l = std::min(kVonKarman * std::max(d, Real(0)), length_max);
    return l * l * gdot;
  }
  /// [m^2/s] in the log layer of a wall of friction velocity `u_star` [m/s], at distance `d` [m]:
  /// l u*, which l^2 |S| is where |S| = u* / (kappa d).
  Real log_layer_nu_t(Real u_star, Real d) const noexcept {
    return std::min(kVonKarman * std::max(d, Real(0)), length_max) * u_star;
  }
};

}  // namespace sph
