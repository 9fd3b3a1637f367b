#pragma once
/// The pieces every validation case of `validate` shares: the command-line options, the scenes a
/// case runs, stepping to exact sample times with a run folder and a progress line, surface and
/// bed profiles, particle counts and exact masses per phase, summary.json and the plots.
#include <fmt/core.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sph/io/text_output.hpp>
#include <sph/particles/particles.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/json.hpp"

namespace validate {

using sph::Index;
using sph::Real;

/// What the command line asked for.
struct Options {
  std::string output;  ///< DIR: the case's folder
  std::string scene;   ///< scene file; empty = configs/CASE.toml of the source tree
  Real dx = -1;        ///< [m] particle spacing; < 0: the case's default
  Real end_time = -1;  ///< [s] shorter physical time; < 0: the case's default
  int threads = 0;     ///< OpenMP threads; 0 = OpenMP's default
  bool overwrite = false, quiet = false;
  bool convergence = false;       ///< flume_case2: run a ladder of resolutions
  std::vector<Real> ladder;       ///< [m] flume_case2 --dp: the ladder, coarse to fine
  std::vector<std::string> sets;  ///< --set key=value, passed on to every scene of the case
  std::string command_line;
};

/// One simulation of a case: its scene and the sub-folder of DIR it writes.
struct Scene {
  std::string label;   ///< for progress lines and tables, e.g. "a = 0.5"
  std::string folder;  ///< sub-folder of DIR for the run folder
  Real parameter = 0;  ///< the swept value (aspect ratio, dx), if any
  sph::SceneConfig cfg;
};

/// A validation case: `scenes` loads and checks every scene it will run (throws
/// sph::ConfigError; writes nothing), `run` runs them into DIR (throws std::runtime_error).
struct Case {
  const char* name;
  const char* description;
  std::function<std::vector<Scene>(const Options&)> scenes;
  std::function<void(const Options&, const std::vector<Scene>&)> run;
};

std::vector<Case> all_cases();

// --- loading scenes ------------------------------------------------------------------------

/// The scene file of a case: opt.scene, or configs/NAME.toml in the source tree.
std::string scene_path(const Options& opt, const std::string& name);
/// Loads `path` with the case's overrides, then the user's --set, then --dx and --end-time.
sph::SceneConfig load_case_scene(const std::string& path, const Options& opt,
                                 const std::vector<std::string>& case_overrides,
                                 Real default_dx = -1);
/// The index of phase `name`; throws ConfigError naming the file if the scene lacks it.
int require_phase(const sph::SceneConfig& cfg, const std::string& name);
/// "0.1" for 0.1: the shortest text that reads back as the value (for overrides and labels).
std::string shortest(double v);

// --- running -------------------------------------------------------------------------------

/// What a run did: steps, particles (fluid and wall), where it ended, its cost.
/// A case's run: steps, particles, end time, wall time, snapshots (the driver's summary).
using RunResult = sph::RunSummary;
using Sampler = std::function<void(Real time, const sph::Particles<2>& p)>;
/// A run of one scene into its run folder `dir`, stopping exactly at t_start + k * interval
/// (k = 0, 1, ...) and at the end time to call `sample(sim_time, particles)`; if `done` is given
/// and returns true after a sample, the run ends there. Throws std::runtime_error if the time
/// step collapses.
RunResult run_sampled(const Scene& scene, const Options& opt, const std::string& dir, Real interval,
                      const Sampler& sample, const std::function<bool()>& done = {});

// --- measuring -----------------------------------------------------------------------------

/// Bins [x0, x0 + n bin) in x; per bin the highest particle top (centre + dx/2) [m] of the
/// fluid phases selected, NaN where the bin holds none.
std::vector<Real> top_profile(const sph::Particles<2>& p, Real x0, Real bin, int n, Real dx,
                              const std::function<bool(int phase)>& selected);

/// Per phase: fluid particle count and the mass summed in sorted order, so the sum does not
/// depend on the particle order (bit-identical when no particle is lost or changed) [kg/m].
struct PhaseMass {
  std::vector<long> count;
  std::vector<Real> mass;
};
PhaseMass phase_mass(const sph::Particles<2>& p, std::size_t phases);

// --- writing -------------------------------------------------------------------------------

/// summary.json: case, version, git hash, command line, then the case's keys.
sph::io::JsonObject summary_head(const std::string& name, const Options& opt);
/// Runs scripts/plot_validation.py CASE DIR; a failure is a warning (returns false).
bool plot(const std::string& name, const Options& opt);

/// Left-aligned table with a header row and a rule, to stdout.
void print_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows);

}  // namespace validate
