#pragma once
/// Vand (1948) viscosity of a suspension of spheres at volumetric solids concentration c, as
/// Fourtakas & Rogers (2016) use it for yielded, entrained sediment:
///   mu_s = mu_f exp(2.5 c / (1 - (39/64) c)),
/// which tends to Einstein's mu_f (1 + 2.5 c) for dilute suspensions. docs/theory.md section 11.
#include <cmath>
#include <sph/core/types.hpp>

namespace sph {

struct VandSuspension {
  Real mu_fluid = 1e-3;  ///< viscosity of the carrier fluid [Pa s]

  /// Suspension viscosity [Pa s] at concentration c in [0, 1).
  Real viscosity(Real c) const noexcept {
    return mu_fluid * std::exp(Real(2.5) * c / (1 - Real(39.0 / 64.0) * c));
  }
};

}  // namespace sph
