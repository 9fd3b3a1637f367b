#pragma once
/// A sweep file (configs/scour_sweep.toml) as plain data: the grid of bridge-scour cases that
/// `scour_sweep` runs, opening heights x sediment densities x any further scene keys (`[[axes]]`),
/// each case the base scene with a few overrides. Parsing (toml++) lives in
/// src/scene/sweep_config.cpp; docs/bridge.md ("Sweeps") documents every key.
#include <sph/core/error.hpp>
#include <sph/core/types.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

/// A further axis of a sweep: one scene key and its values (`[[axes]]` in the sweep file).
struct SweepAxis {
  std::string key;                  ///< the scene key, e.g. "phases.sand.friction_angle"
  std::vector<std::string> values;  ///< as TOML values for --set, e.g. "35.0", "\"mohr_coulomb\""
  std::vector<std::string> labels;  ///< as shown in tables and sweep.csv: "35", "mohr_coulomb"
  std::string name;                 ///< the key's last part, for folder names: "friction_angle"
};

/// One case of a sweep: the base scene with hb, rho_s and each further axis's value set (and, in
/// an ensemble, a member's perturbation seed).
struct SweepCase {
  int index = 0;                ///< K, 0-based: densities outer, opening heights, axes, members
  Real opening_height = 0;      ///< [m] hb, written to bridge.opening_height
  Real sediment_density = 0;    ///< [kg/m^3] rho_s, written to phases.SEDIMENT.rho0
  std::vector<int> axis_value;  ///< per further axis, the index of this case's value
  int member = -1;              ///< ensemble member m (seed m + 1); -1: no ensemble
  /// The near field's inflow section for this hb (`inflows`, written to bridge.inflow); "" = the
  /// base scene's
  std::string inflow;
  /// "case_K_hbHB_rhoRHO", e.g. "case_3_hb0.5_rho2000", then "_NAMEVALUE" for each further axis
  /// ("_friction_angle35"), then "_mM" if a member
  std::string folder;

  /// Whether `o` differs from this case by its ensemble member only.
  bool same_point(const SweepCase& o) const {
    return opening_height == o.opening_height && sediment_density == o.sediment_density &&
           axis_value == o.axis_value;
  }
};

/// A validated sweep file. Every list is non-empty, its values finite, positive and distinct.
struct SweepConfig {
  std::string source;  ///< the file it came from (or the name given)
  std::string title;   ///< free text
  std::string scene;   ///< base scene file; relative paths are resolved
                       ///< against the sweep file's folder; "" = not given
  /// [m] hb values, > 0; empty if the file has none: the base scene's (scour_sweep fills it in)
  std::vector<Real> opening_heights;
  std::vector<Real> sediment_densities;  ///< [kg/m^3] rho_s values, > 0 and <= 1e5; as above
  /// Per opening height, the section.csv that feeds the near field (bridge_scour
  /// --record-section of a full run with that hb), absolute (relative ones are read from the
  /// sweep file's folder); empty = every case the base scene's bridge.inflow. Same length as
  /// opening_heights.
  std::vector<std::string> inflows;
  std::vector<SweepAxis> axes;    ///< further axes, in the file's order
  std::vector<std::string> sets;  ///< "key=value" scene overrides for every case
  /// Runs per (hb, rho_s): 1, or N members whose initial fluid positions differ by a seeded
  /// offset of up to `perturbation` dx (discretisation.perturbation, _seed = m + 1).
  int ensemble = 1;
  Real perturbation = 1e-3;  ///< [dx] in (0, 0.1]

  /// The cross product, K = ((i_rho * opening_heights.size() + i_hb) * n_axes + i_axes) *
  /// ensemble + m, where i_axes counts the further axes' values, the last axis fastest.
  std::vector<SweepCase> cases() const;
};

/// The scene overrides that make case `c` out of the base scene: bridge.opening_height and
/// phases.`sediment_phase`.rho0, written so that they read back exactly, each further axis's
/// value, the hb's inflow section if the sweep gives one, and for an ensemble's member its
/// perturbation (`perturbation` dx) and seed.
std::vector<std::string> sweep_case_overrides(const SweepCase& c, const std::string& sediment_phase,
                                              Real perturbation = 1e-3,
                                              const std::vector<SweepAxis>& axes = {});

/// Parses and validates a sweep file. Throws ConfigError naming the file, line, key and allowed
/// range on any problem (unknown key, wrong type, empty list, non-positive or repeated value).
SweepConfig load_sweep_config(const std::string& path);

/// As load_sweep_config, from text in memory; `source` names it in error messages and is the
/// folder relative scene paths are resolved against.
SweepConfig parse_sweep_config(std::string_view text, const std::string& source);

}  // namespace sph
