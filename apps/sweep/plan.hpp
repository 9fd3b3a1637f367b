#pragma once
/// scour_sweep's plan: the sweep file, the base scene and every case's overrides, read and
/// checked before anything is written (any problem is a ConfigError naming the sweep file's key).
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

#include "case_state.hpp"
#include "sweep_config.hpp"

namespace sweep {

struct Plan {
  sph::SweepConfig sweep;
  std::string scene;              ///< absolute path of the base scene
  std::string sediment_phase;     ///< the [bridge] table's sediment phase
  std::vector<std::string> sets;  ///< every case's overrides: the sweep file's, the command line's
  std::vector<Case> cases;
};

/// Reads the sweep file `config` (with `ensemble` members per point if > 0, overriding the
/// file's), the base scene with the file's and the command line's overrides `cli_sets`, and every
/// case's scene. Opening heights or sediment densities the file does not list are the base
/// scene's (one value). With `check_fits`, a case too large for this machine's memory is an
/// error (not for --list or --merge: a login node is not the machine that runs the cases).
Plan make_plan(const std::string& config, int ensemble, const std::vector<std::string>& cli_sets,
               bool check_fits = true);

/// "case K (hb = 0.5 m, rho_s = 1800 kg/m^3, friction_angle = 35, ensemble member 2)".
std::string describe(const Plan& plan, const Case& k);

}  // namespace sweep
