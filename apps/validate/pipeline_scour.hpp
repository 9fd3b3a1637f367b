#pragma once
/// pipeline_scour: the scene's geometry (the pipe, the bed, the inflow), Mao's (1986) data and
/// the measures compared with them (docs/pipeline_scour.md).
#include <sph/diag/bed_profile.hpp>
#include <string>
#include <vector>

#include "validate_case.hpp"

namespace validate {

/// What the case reads from its scene: the first circle wall (the pipe), the first sand block
/// (the bed) and the inflow.
struct PipeSpec {
  Real x_pipe = 0, y_pipe = 0, diameter = 0;  ///< [m] centre and D
  Real bed_top = 0, bed_bottom = 0;           ///< [m] the initial bed and the sand block's floor
  Real bed_from = 0, bed_to = 0;              ///< [m] the sand block's x-extent
  Real inflow_x = 0;                          ///< [m] the inflow side (domain min x)
  Real inflow_velocity = 0;                   ///< [m/s] prescribed (at t = 0)
  Real inflow_depth = 0;                      ///< [m] prescribed (at t = 0)
  /// [m] S is sought over columns centred in [x_pipe - window, x_pipe + window]: 2 D.
  Real window() const { return 2 * diameter; }
  /// [m] the pipe's bottom: S = pipe bottom - the deepest bed point, >= 0.
  Real pipe_bottom() const { return y_pipe - diameter / 2; }
  /// [m] where the inflow's depth and velocity are measured: 2 D inside the domain.
  Real section_x() const { return inflow_x + 2 * diameter; }
};

/// The geometry of a scene; throws ConfigError if it lacks a circle wall, a sand block or an
/// inflow with constant velocity and depth.
PipeSpec pipe_spec(const sph::SceneConfig& cfg);

/// Overrides that fit every wall rectangle reaching beyond a side of the domain (the floor and
/// the aprons under the buffers) to the buffer of spacing `dx` and smoothing length h_over_dx dx
/// plus 2h, the most the scene reader allows; `cfg` is the scene as written.
std::vector<std::string> fit_walls_to_buffers(const sph::SceneConfig& cfg, Real dx, Real h_over_dx);

/// Mao's (1986) data as digitised by the SedFoam developers (data/reference/, its README):
/// S/D against t, and bed profiles (t, x, y) at 11, 18 and 25 s. Empty if the files are missing.
struct MaoData {
  std::vector<Real> t, s_over_d;                      ///< [s], [-]
  std::vector<Real> profile_t, profile_x, profile_y;  ///< [s], [m], [m]
  std::string source;                                 ///< the folder read, or why nothing was
};
MaoData read_mao_data(const std::string& folder);

/// Linear interpolation of (xs, ys) at x, xs increasing; NaN outside [xs.front(), xs.back()].
Real interpolate(const std::vector<Real>& xs, const std::vector<Real>& ys, Real x);

/// One sample of the run.
struct PipeSample {
  Real t = 0, scour = 0, scour_x = 0;  ///< [s], S [m] (>= 0), the deepest column's centre [m]
  Real section_depth = 0, section_velocity = 0;  ///< [m], [m/s] at PipeSpec::section_x
  long sand_particles = 0;
};

/// S [m]: the pipe's bottom minus the deepest bed surface (sph::bed_profile, contiguous bed) of the
/// columns centred within the window, 0 if the bed lies nowhere below the pipe's bottom.
sph::MaxScour pipe_scour(const sph::BedProfile& bed, const PipeSpec& spec);

}  // namespace validate
