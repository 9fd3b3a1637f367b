#pragma once
/// Running a scene to its end time with output: the library's driver, used by sph_run and by any
/// code that wants a complete run folder (snapshots, XDMF, timeseries.csv, run.json).
#include <csignal>
#include <functional>
#include <limits>
#include <sph/io/checkpoint.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/run_folder.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

struct RunOptions {
  std::string output_dir;    ///< created if missing; must be empty unless overwrite
  bool overwrite = false;    ///< allow writing into a non-empty folder
  int threads = 0;           ///< OpenMP threads; 0 = OpenMP's default
  bool progress = true;      ///< progress line on stderr
  std::string command_line;  ///< recorded in run.json
  /// Continue the run in output_dir from its newest valid checkpoint, appending to its outputs.
  bool resume = false;
  long max_steps = -1;  ///< stop with a checkpoint once the run has taken this many steps (-1: no)
  /// Set (by a signal handler) to stop with a checkpoint at the end of the current step.
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// A numerical failure detected after a step (NaN/Inf, density out of band, dt below the floor, a
/// wall particle off its path, particles outside the domain or too many removed). The message
/// names the particle, its position and phase, the step, the time and the dt limit; the state
/// that failed is in the run folder's failed_state.h5.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a scene will cost, without running it (sph_run --dry-run).
struct SceneEstimate {
  long particles = 0, fluid = 0, walls = 0;
  double h = 0;                 ///< [m]
  double c0_max = 0;            ///< [m/s] largest phase sound speed
  double dt = 0;                ///< [s] initial step estimate: min(CFL h / c0, viscous h^2 / nu)
  std::string dt_limit;         ///< "cfl" | "viscous" | "fixed"
  double steps = 0;             ///< (time.end - time.start) / dt
  double memory_bytes = 0;      ///< particle fields
  double snapshot_bytes = 0;    ///< one snapshot
  int snapshots = 0;            ///< snapshots the run writes
  double checkpoint_bytes = 0;  ///< one checkpoint
  double disk_bytes = 0;        ///< snapshots + kept checkpoints
};
SceneEstimate estimate_scene(const SceneConfig& cfg);

struct RunSummary {
  long steps = 0;
  long particles = 0;
  /// [s] simulated time this call started from (a resumed run: the checkpoint's)
  double start_time = 0;
  double end_time = 0;   ///< [s]
  double wall_time = 0;  ///< [s] of this call (a resumed run: since the resume)
  int snapshots = 0;
  int threads = 1;
  double particle_steps_per_second = 0;  ///< particles x force evaluations (2 per step) / s
  bool stopped = false;    ///< stopped before time.end (signal, max_steps) with a checkpoint
  std::string checkpoint;  ///< the last checkpoint written ("" if none)
  long removed = 0;        ///< fluid particles removed ([checks] outside = "remove")
  std::vector<Real> removed_mass;  ///< [kg/m] their mass per phase
  /// [kg/m] per phase, summed over the open boundaries: what entered and what left through them
  /// (empty without open boundaries)
  std::vector<Real> mass_in, mass_out;
  long resumed_from = -1;  ///< the step of the checkpoint resumed from (-1: a fresh run)
  /// [s] the wall time of the legs before this one, to the checkpoint resumed from (0 for a
  /// fresh run; NaN if that checkpoint has no record of it: one by an earlier build). The run's
  /// whole cost is wall_time_before + wall_time.
  double wall_time_before = 0;
};

struct DriveOptions;  // sph/scene/driver.hpp

/// Runs the scene; throws ConfigError for a bad scene (before anything is written),
/// NumericalFailure for a numerical failure and std::runtime_error for I/O failures. Checkpoints
/// go to output_dir/checkpoints/ ([checkpoint] in docs/config.md).
RunSummary run_scene(const SceneConfig& cfg, const RunOptions& opt);
/// The same, with the driver's options (its program name, an after-step hook, ...).
RunSummary run_scene(const SceneConfig& cfg, const DriveOptions& opt);

/// Refuses a non-empty output folder unless overwrite; creates it. Throws std::runtime_error.
void prepare_output_dir(const std::string& dir, bool overwrite);

/// A folder to resume: it must hold a checkpoints/ folder. Throws std::runtime_error.
void check_resume_dir(const std::string& dir);

/// A run folder's state in checkpoint records ("folder.*", "removals.*") and back.
void save_run_folder(io::CheckpointData& d, const RunFolderState& s);
RunFolderState load_run_folder(const io::CheckpointData& d);

/// The newest checkpoint in `dir` that reads back valid; each invalid one is reported on stderr
/// as "PROGRAM: warning: skipping ..." and skipped. Throws std::runtime_error if there is none.
io::CheckpointData newest_valid_checkpoint(const std::string& dir, const std::string& program);

/// Writes `d` as DIR/checkpoint_STEP.bin (creating DIR), keeps the newest `keep`; returns the
/// path. `halfway`: io::write_checkpoint's hook. `run_wall_time` [s], the wall time of the run's
/// legs so far (NaN: unknown), goes beside it into checkpoint_STEP.bin.json, not into the
/// checkpoint, so that a stopped and resumed run's checkpoints stay those of a straight run byte
/// for byte; it is written first, and a pruned checkpoint's record (or one whose checkpoint was
/// never completed) is removed.
std::string write_run_checkpoint(const std::string& dir, long step, const io::CheckpointData& d,
                                 int keep, const std::function<void()>& halfway = {},
                                 double run_wall_time = std::numeric_limits<double>::quiet_NaN());

/// [s] The run's wall time to the checkpoint `path` (its .json record); NaN if it has none.
double checkpoint_wall_time(const std::string& path);

}  // namespace sph
