#pragma once
/// The resolved physical and numerical model of a scene, as the passes see it: per-phase
/// equations of state and viscosities, gravity, and the stabilisation options as enums
/// (converted once from the scene's method names).
#include <sph/core/types.hpp>
#include <sph/eos/tait.hpp>
#include <vector>

namespace sph {

enum class DensityDiffusion { none, molteni_colagrossi, fourtakas };
enum class ViscosityOperator { strain_rate, morris };
enum class BoundaryMethod { adami, dynamic };

/// What limited the last time step.
enum class DtLimit { fixed, cfl, force, viscous };
inline const char* to_string(DtLimit l) noexcept {
  switch (l) {
    case DtLimit::fixed:
      return "fixed";
    case DtLimit::cfl:
      return "cfl";
    case DtLimit::force:
      return "force";
    case DtLimit::viscous:
      return "viscous";
  }
  return "?";
}

template <int D>
struct Model {
  std::vector<Tait> eos;            ///< per phase
  std::vector<Real> mu;             ///< dynamic viscosity per phase [Pa s]
  Vec<D> gravity = Vec<D>::Zero();  ///< [m/s^2]
  Real h = 0;                       ///< smoothing length [m]
  Real dx = 0;                      ///< initial particle spacing [m]
  DensityDiffusion diffusion = DensityDiffusion::fourtakas;
  Real delta = 0.1;   ///< density-diffusion coefficient [-]
  Real alpha_av = 0;  ///< Monaghan artificial viscosity alpha [-]; 0 = off
  ViscosityOperator viscosity = ViscosityOperator::strain_rate;
  BoundaryMethod boundary = BoundaryMethod::adami;

  Real eta2() const noexcept { return Real(0.01) * h * h; }  ///< regularisation of 1/r^2 [m^2]
  bool viscous() const noexcept {
    for (Real m : mu)
      if (m > 0) return true;
    return false;
  }
};

}  // namespace sph
