#pragma once
/// The numerical methods a scene chooses, as enums (converted once from the scene's method names),
/// and what limited a time step. No physics here: the model that uses them is sph/model/model.hpp.

#include <array>
#include <string_view>
#include <utility>

namespace sph {

/// The time integrator: the symplectic position-Verlet scheme (two rate evaluations per step) or
/// the kick-drift-kick leapfrog with predicted state (one evaluation per step).
enum class Integrator { symplectic, leapfrog };
enum class TimeStepMode { adaptive, fixed };
enum class DensityDiffusion { none, molteni_colagrossi, fourtakas };
enum class ViscosityOperator { strain_rate, morris };
enum class BoundaryMethod { adami, dynamic };
/// The viscous term of the stiff phases: explicit, backward Euler, or explicit up to what the
/// step carries and backward Euler for the excess (docs/theory.md section 13).
enum class ViscousIntegration { explicit_, implicit, implicit_excess };
enum class WallShape { tank, rectangle, circle };
/// A fluid particle outside the domain: a numerical failure, or removed and counted.
enum class OutsideAction { stop, remove };
/// An open boundary lets water in (at a prescribed velocity and depth) or out.
enum class OpenBoundaryType { inflow, outflow };
/// The bed surface of the column pore-pressure model: the top of the contiguous bed (suspended
/// grains above a gap do not count), or the highest sediment particle of the column.
enum class PoreSurface { contiguous, highest };
/// The eddy viscosity of the Newtonian phases: none (laminar), the Smagorinsky sub-particle-scale
/// closure, or Prandtl's mixing length with the distance to the nearest wall or bed
/// (terms/eddy_viscosity.hpp).
enum class Turbulence { none, sps, mixing_length };
/// The shear stress the water exerts on a sediment bed: the pair viscosity across the interface
/// (laminar), or the rough-wall log law at the bed surface (terms/wall_function.hpp).
enum class BedShear { laminar, wall_function };

/// The scene-file name of each method, the default first: the one table both ways (the reader's
/// allowed values, to_string, the docs).
constexpr auto method_names(Integrator) {
  return std::array{std::pair{std::string_view("symplectic"), Integrator::symplectic},
                    std::pair{std::string_view("leapfrog"), Integrator::leapfrog}};
}
constexpr auto method_names(TimeStepMode) {
  return std::array{std::pair{std::string_view("adaptive"), TimeStepMode::adaptive},
                    std::pair{std::string_view("fixed"), TimeStepMode::fixed}};
}
constexpr auto method_names(DensityDiffusion) {
  return std::array{
      std::pair{std::string_view("fourtakas"), DensityDiffusion::fourtakas},
      std::pair{std::string_view("molteni_colagrossi"), DensityDiffusion::molteni_colagrossi},
      std::pair{std::string_view("none"), DensityDiffusion::none}};
}
constexpr auto method_names(ViscosityOperator) {
  return std::array{std::pair{std::string_view("morris"), ViscosityOperator::morris},
                    std::pair{std::string_view("strain_rate"), ViscosityOperator::strain_rate}};
}
constexpr auto method_names(BoundaryMethod) {
  return std::array{std::pair{std::string_view("adami"), BoundaryMethod::adami},
                    std::pair{std::string_view("dynamic"), BoundaryMethod::dynamic}};
}
constexpr auto method_names(ViscousIntegration) {
  return std::array{
      std::pair{std::string_view("explicit"), ViscousIntegration::explicit_},
      std::pair{std::string_view("implicit"), ViscousIntegration::implicit},
      std::pair{std::string_view("implicit_excess"), ViscousIntegration::implicit_excess}};
}
constexpr auto method_names(WallShape) {
  return std::array{std::pair{std::string_view("tank"), WallShape::tank},
                    std::pair{std::string_view("rectangle"), WallShape::rectangle},
                    std::pair{std::string_view("circle"), WallShape::circle}};
}
constexpr auto method_names(OutsideAction) {
  return std::array{std::pair{std::string_view("stop"), OutsideAction::stop},
                    std::pair{std::string_view("remove"), OutsideAction::remove}};
}
constexpr auto method_names(OpenBoundaryType) {
  return std::array{std::pair{std::string_view("inflow"), OpenBoundaryType::inflow},
                    std::pair{std::string_view("outflow"), OpenBoundaryType::outflow}};
}

constexpr auto method_names(PoreSurface) {
  return std::array{std::pair{std::string_view("contiguous"), PoreSurface::contiguous},
                    std::pair{std::string_view("highest"), PoreSurface::highest}};
}

constexpr auto method_names(Turbulence) {
  return std::array{std::pair{std::string_view("none"), Turbulence::none},
                    std::pair{std::string_view("sps"), Turbulence::sps},
                    std::pair{std::string_view("mixing_length"), Turbulence::mixing_length}};
}

constexpr auto method_names(BedShear) {
  return std::array{std::pair{std::string_view("laminar"), BedShear::laminar},
                    std::pair{std::string_view("wall_function"), BedShear::wall_function}};
}

/// A method's scene-file name ("?" for a value without one).
template <class E>
requires requires(E e) { method_names(e); }
constexpr std::string_view to_string(E e) {
  for (const auto& [name, value] : method_names(e))
    if (value == e) return name;
  return "?";
}

/// Force evaluations (rate passes) per step of an integrator.
constexpr int evaluations_per_step(Integrator i) noexcept {
  return i == Integrator::leapfrog ? 1 : 2;
}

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
