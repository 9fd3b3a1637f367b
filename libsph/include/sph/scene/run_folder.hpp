#pragma once
/// The files of one run folder (run.json, timeseries.csv, HDF5 snapshots and their XDMF index)
/// and the progress line, for any driver that steps a Simulation itself: run_scene uses them, and
/// so do apps that stop at exact times to measure (apps/validate).
#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <sph/integrate/viscous_solve_stats.hpp>
#include <sph/io/text_output.hpp>
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph {

namespace io {
class CsvWriter;
class XdmfSeries;
}  // namespace io
class ProbeOutput;

/// Where a run is: simulated time [s], steps taken, the last step [s] and what limited it.
/// With implicit viscosity, the last step's solve and the run's totals.
struct StepState {
  Real time = 0;
  long step = 0;
  Real dt = 0;
  DtLimit limit = DtLimit::cfl;
  ViscousSolveStats viscous;
  ViscousTotals viscous_totals;
  /// Open boundaries, summed over them: the fluid mass that entered and left [kg/m] per phase
  /// (empty without open boundaries) and the particles that crossed in and out.
  std::vector<Real> mass_in, mass_out;
  long entered = 0, left = 0;
};

/// The StepState of any Simulation.
template <class Sim>
StepState step_state(const Sim& sim) {
  StepState s;
  s.time = sim.time();
  s.step = sim.steps();
  s.dt = sim.last_dt();
  s.limit = sim.last_limit();
  s.viscous = sim.viscous_solve();
  s.viscous_totals = sim.viscous_totals();
  for (const auto& c : sim.open_boundaries().counters()) {
    s.mass_in.resize(c.mass_in.size(), 0);
    s.mass_out.resize(c.mass_out.size(), 0);
    for (std::size_t k = 0; k < c.mass_in.size(); ++k) {
      s.mass_in[k] += c.mass_in[k];
      s.mass_out[k] += c.mass_out[k];
    }
    s.entered += c.entered;
    s.left += c.left;
  }
  return s;
}

/// Fluid particles removed from a run ([checks] outside = "remove"), by the side of the domain
/// they left through, and their mass per phase.
struct Removals {
  std::array<long, 4> by_side{};  ///< through x_min, x_max, y_min, y_max
  std::vector<Real> mass;         ///< [kg/m] per phase
  long total() const noexcept { return by_side[0] + by_side[1] + by_side[2] + by_side[3]; }
};

/// What a checkpoint carries of a run folder, so that a resumed run continues it: the snapshot
/// numbering and index, the output cadences and the length of timeseries.csv.
struct RunFolderState {
  int snapshots = 0;
  bool started = false;
  Real next_row = 0, next_out = 0;
  Real last_snapshot_time = -std::numeric_limits<Real>::infinity();
  long timeseries_bytes = 0;
  std::vector<double> snapshot_times;  ///< [s] of snapshot_000000.h5, ...
  std::vector<Index> snapshot_sizes;   ///< particles in each
  Removals removals;
  long probes_bytes = 0;         ///< probes.csv's length ([[probes]])
  std::vector<Real> probe_next;  ///< [s] each probe's next sample time
};

/// A run folder being written. The constructor writes run.json with `completed = false` and the
/// header of timeseries.csv; record() writes the time-series row and the snapshot that are due
/// (by time.timeseries_interval and time.output_interval; both at the first call); finish() writes
/// the final snapshot if it is not on disk yet and run.json with `completed = true`. The folder
/// must exist (prepare_output_dir). Throws std::runtime_error on I/O failures. With `resume`
/// (a checkpoint's state) it continues the folder: timeseries.csv is cut to the checkpoint's
/// length and appended to, snapshots are numbered on, and the XDMF index keeps the earlier ones.
/// With [checks] outside = "remove" the time series has the removal columns of removals(); with
/// open boundaries, the mass that entered and left through them (StepState).
class RunFolder {
 public:
  RunFolder(const SceneConfig& cfg, const std::string& dir, const std::string& command_line,
            Index particles, const RunFolderState* resume = nullptr);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Returns true if it wrote a snapshot (snapshots() - 1 is its index).
  bool record(const StepState& s, const Particles<2>& p);
  /// Writes the final snapshot (if not on disk yet), sets `completed = true` in run.json, lets
  /// `add` add its keys (wall time, steps, ...; snapshots() counts the final one) and writes it.
  void finish(const StepState& s, const Particles<2>& p,
              const std::function<void(io::JsonObject&)>& add = {});
  int snapshots() const noexcept { return snap_; }
  /// The state a checkpoint records (see RunFolderState).
  RunFolderState state() const;
  /// The removal counters written to the time series; the driver updates them.
  Removals& removals() noexcept { return removals_; }
  /// A resumed run: rewrites snapshots.xdmf with the snapshots before the checkpoint (the fields
  /// of `p`, which a run never changes).
  void reindex_snapshots(const Particles<2>& p);
  /// Lets `add` set keys of run.json and rewrites it.
  void update_record(const std::function<void(io::JsonObject&)>& add);
  /// The run.json record as written so far (program, version, scene, config, ...).
  const io::JsonObject& record_json() const noexcept { return run_; }

 private:
  void row(const StepState& s, const Particles<2>& p);
  void snapshot(const StepState& s, const Particles<2>& p);

  SceneConfig cfg_;
  std::string dir_;
  io::JsonObject run_;
  std::unique_ptr<io::CsvWriter> ts_;
  std::unique_ptr<io::XdmfSeries> xdmf_;
  std::unique_ptr<ProbeOutput> probes_;  ///< probes.csv, with [[probes]]
  int snap_ = 0;
  bool started_ = false;
  Real next_row_ = 0, next_out_ = 0;
  Real last_snapshot_time_ = -std::numeric_limits<Real>::infinity();
  std::vector<double> snapshot_times_;
  std::vector<Index> snapshot_sizes_;
  Removals removals_;
};

/// A progress line on stderr every `interval` seconds of wall time: simulated time, the run's
/// share done (of the time from 0 to `t_end`, also after a resume), step, dt and its limit, steps
/// per second, the wall time so far (if `wall_time`) and the estimated time left (from this leg's
/// rate). `label` starts the line.
class ProgressLine {
 public:
  ProgressLine(Real t_start, Real t_end, double interval, bool enabled, std::string label = "",
               bool wall_time = false);
  void update(const StepState& s);

 private:
  using clock = std::chrono::steady_clock;
  Real t_start_, t_end_;
  double interval_;
  bool enabled_;
  std::string label_;
  bool wall_time_;
  clock::time_point t0_, last_;
  long step0_ = -1;
};

/// "42 s", "3.5 min", "1.2 h".
std::string format_duration(double seconds);

}  // namespace sph
