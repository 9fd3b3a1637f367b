#pragma once
/// The numerical methods a scene chooses, as enums (converted once from the scene's method names),
/// and what limited a time step. No physics here: the model that uses them is sph/model/model.hpp.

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

}  // namespace sph
