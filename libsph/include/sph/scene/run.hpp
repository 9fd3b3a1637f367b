#pragma once
/// Running a scene to its end time with output: the library's driver, used by sph_run and by any
/// code that wants a complete run folder (snapshots, XDMF, timeseries.csv, run.json).
#include <functional>
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph {

struct RunOptions {
  std::string output_dir;    ///< created if missing; must be empty unless overwrite
  bool overwrite = false;    ///< allow writing into a non-empty folder
  int threads = 0;           ///< OpenMP threads; 0 = OpenMP's default
  bool progress = true;      ///< progress line on stderr
  std::string command_line;  ///< recorded in run.json
};

struct RunSummary {
  long steps = 0;
  long particles = 0;
  double end_time = 0;   ///< [s]
  double wall_time = 0;  ///< [s]
  int snapshots = 0;
  int threads = 1;
  double particle_steps_per_second = 0;  ///< particles x force evaluations (2 per step) / s
};

/// Runs the scene; throws ConfigError for a bad scene (before anything is written) and
/// std::runtime_error for I/O failures.
RunSummary run_scene(const SceneConfig& cfg, const RunOptions& opt);

/// Refuses a non-empty output folder unless overwrite; creates it. Throws std::runtime_error.
void prepare_output_dir(const std::string& dir, bool overwrite);

}  // namespace sph
