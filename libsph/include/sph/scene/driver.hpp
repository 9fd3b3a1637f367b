#pragma once
/// The run driver: steps a Simulation to time.end and writes its run folder (snapshots, XDMF,
/// timeseries.csv, run.json), with the numerical checks after every step, the progress line,
/// checkpoints, --resume, --max-steps and a stop on signal. Every app is a client: sph_run
/// (run_scene) as it is, bridge_scour and validate with their measurements as observers, called at
/// exact sample times, after each snapshot and at each checkpoint (to save and restore their own
/// state, so that a resumed run continues their outputs bit for bit).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sph/io/checkpoint.hpp>
#include <sph/scene/restart.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sph/scene/step_checks.hpp>
#include <string>
#include <vector>

namespace sph {

/// The first multiple of `every` after t + eps, counted from `start`: the driver's sample and
/// checkpoint grids.
inline Real next_multiple(Real t, Real start, Real every, Real eps) noexcept {
  return start + (std::floor((t - start + eps) / every) + 1) * every;
}

/// What a client of the driver measures. Every hook is optional.
template <class Sim>
struct Observer {
  /// At time.start of a fresh run and at every sample time, exactly (the step is clipped to it).
  std::function<void(Sim&)> sample;
  /// After each sample: true ends the run there, as completed (a case run to rest).
  std::function<bool(const Sim&)> done;
  /// After each snapshot the run folder writes, with its index (snapshot_NNNNNN.h5).
  std::function<void(const Sim&, int snapshot)> output;
  /// Its state into each checkpoint (records under its own prefix) ...
  std::function<void(io::CheckpointData&)> save;
  /// ... and back on --resume, before the run continues.
  std::function<void(const io::CheckpointData&)> restore;
};

/// The driver's options: a run's (RunOptions: folder, resume, max_steps, stop, progress) and
/// the sampling and checkpoint choices of the client.
struct DriveOptions : RunOptions {
  std::string program = "libsph";   ///< names its messages ("sph_run: resumed from ...")
  std::string progress_label;       ///< starts the progress line
  bool progress_wall_time = false;  ///< the progress line shows the wall time so far
  /// [s] samples at time.start + k * sample_interval (0: only at time.end).
  Real sample_interval = 0;
  std::vector<Real> exact_times;  ///< [s] further sample times (a report's times)
  bool checkpoints = true;        ///< the scene's [checkpoint] cadence (a stop always writes one)
  /// With checkpoints: one at time.end (a run to extend; of the state before the last step if
  /// that step was shortened to land on time.end).
  bool final_checkpoint = true;
  /// After each step, before the checks (fault injection in the command-line tests).
  std::function<void(Particles<2>&, long step)> after_step;
  /// Half-way through writing each checkpoint (the kill test of the command-line tests).
  std::function<void()> checkpoint_halfway;
};

/// An I/O failure (a full disk) in run.json: `completed = false` and `failure = what` added to
/// `folder`'s record (null: to the record in `dir`, if there is one), rewritten in place if the
/// atomic rewrite fails too, so that run.json never says a failed run completed (a numerical
/// failure's StepChecks has recorded it already). Never throws.
void record_run_failure(const RunFolder* folder, const std::string& dir, const std::string& what);

namespace detail {

/// drive() up to its failure handling: `opening` is set once the run folder is being written
/// (after a resume's checkpoint is read and accepted), `folder` is the run folder once it is open.
template <class Sim>
RunSummary drive_run(Sim& sim, const SceneConfig& cfg, const DriveOptions& opt,
                     const std::vector<Observer<Sim>>& observers, bool& opening,
                     std::unique_ptr<RunFolder>& folder) {
  using clock = std::chrono::steady_clock;
  const auto t_wall0 = clock::now();
  auto& p = sim.particles();
  p.enable_reference_position();  // the [checks] wall check
  const std::filesystem::path dir(opt.output_dir);
  const std::string ck_dir = (dir / "checkpoints").string();
  const Real t_end = cfg.time.end;
  const Real eps = 1e-9 * std::max(Real(1), std::abs(t_end));
  Index fluid0 = 0;
  for (Index i = 0; i < p.size(); ++i) fluid0 += p.is_fluid(i);
  // The next sample time: the next multiple of sample_interval from time.start, an exact time
  // before it, or time.end. A function of the current time alone, so nothing of the sampling is
  // kept in checkpoints, and a resumed run with a later time.end samples on.
  const auto next_sample_time = [&] {
    Real t = t_end;
    if (opt.sample_interval > 0)
      t = std::min(t, next_multiple(sim.time(), cfg.time.start, opt.sample_interval, eps));
    for (Real x : opt.exact_times)
      if (x > sim.time() + eps && x < t - eps) t = x;
    return t;
  };

  RunSummary s;
  const auto record = [&] {
    if (!folder->record(step_state(sim), p)) return;
    for (const auto& o : observers)
      if (o.output) o.output(sim, folder->snapshots() - 1);
  };
  if (opt.resume) {
    const auto d = newest_valid_checkpoint(ck_dir, opt.program);
    restore_simulation(d, sim);
    const RunFolderState st = load_run_folder(d);
    fluid0 = d.get<Index>("run.initial_fluid");
    for (const auto& o : observers)
      if (o.restore) o.restore(d);
    opening = true;
    folder = std::make_unique<RunFolder>(cfg, opt.output_dir, opt.command_line, p.size(), &st);
    folder->reindex_snapshots(p);
    s.resumed_from = sim.steps();
    s.wall_time_before = checkpoint_wall_time(d.source);
    std::printf("%s: resumed from %s (step %ld, t = %.9g s)\n", opt.program.c_str(),
                d.source.c_str(), sim.steps(), static_cast<double>(sim.time()));
  } else {
    opening = true;
    folder = std::make_unique<RunFolder>(cfg, opt.output_dir, opt.command_line, p.size());
    record();
    for (const auto& o : observers)
      if (o.sample) o.sample(sim);
  }
  s.start_time = sim.time();  // the checkpoint's time after a resume
  const auto checkpoint_data = [&] {
    io::CheckpointData d;
    save_simulation(d, sim);
    save_run_folder(d, folder->state());
    d.put("run.initial_fluid", fluid0);
    for (const auto& o : observers)
      if (o.save) o.save(d);
    return d;
  };
  // A last step shortened to land on time.end is no step of a longer run: a run extended with
  // --resume (a later time.end) must continue from the state before it, so the steps close to
  // time.end keep that state in memory and a checkpoint of the shortened end writes it instead.
  std::optional<io::CheckpointData> before_step;
  bool shortened_end = false;  // the last step was shortened to land on time.end
  // [s] This leg's wall time so far, and the run's: the legs before a resume and this one.
  const auto leg_wall = [&] {
    return std::chrono::duration<double>(clock::now() - t_wall0).count();
  };
  const auto run_wall = [&] { return s.wall_time_before + leg_wall(); };
  const auto write_checkpoint = [&] {
    if (shortened_end && before_step) {
      s.checkpoint = write_run_checkpoint(ck_dir, sim.steps() - 1, *before_step,
                                          cfg.checkpoint.keep, opt.checkpoint_halfway, run_wall());
      return;
    }
    if (shortened_end)  // dt grew more than the window below allows in one step
      std::fprintf(stderr,
                   "%s: warning: the checkpoint at t = %.9g s follows a step shortened to land "
                   "on time.end: a run extended from it is not the longer run bit for bit\n",
                   opt.program.c_str(), static_cast<double>(sim.time()));
    s.checkpoint = write_run_checkpoint(ck_dir, sim.steps(), checkpoint_data(), cfg.checkpoint.keep,
                                        opt.checkpoint_halfway, run_wall());
  };
  // Checkpoints by simulated time at the multiples of the interval, and by wall time.
  const Real every = opt.checkpoints ? cfg.checkpoint.interval : 0;
  const double wall_every = opt.checkpoints ? cfg.checkpoint.wall_interval : 0;
  Real next_ck = every > 0 ? next_multiple(sim.time(), cfg.time.start, every, eps)
                           : std::numeric_limits<Real>::infinity();
  auto last_ck_wall = clock::now();

  StepChecks checks(cfg, opt.output_dir, opt.program);
  ProgressLine progress(sim.time(), t_end, cfg.time.progress_interval, opt.progress,
                        opt.progress_label, opt.progress_wall_time);
  const auto t_loop0 = clock::now();
  long particle_steps = 0;
  while (sim.time() < t_end - eps) {
    const Real t_next = next_sample_time();  // after now + eps, so a step is due
    if (opt.max_steps >= 0 && sim.steps() >= opt.max_steps) {
      s.stopped = true;
      break;
    }
    // The state before a step that may be shortened to land on time.end (within 4 steps of
    // the last dt limit; dt follows the state, so it rarely grows by more in one step).
    before_step.reset();
    if (t_end - sim.time() <= 4 * sim.last_limit_dt() || sim.last_limit_dt() <= 0)
      before_step = checkpoint_data();
    sim.step(t_next);
    shortened_end = sim.time() >= t_end - eps && sim.last_dt() < sim.last_limit_dt();
    particle_steps += 2 * static_cast<long>(p.size());  // two force evaluations per step
    if (opt.after_step) opt.after_step(p, sim.steps());
    checks.after_step(p, sim.model(), step_state(sim), sim.last_limit_dt(), *folder, fluid0);
    record();
    progress.update(step_state(sim));
    bool done = false;
    if (sim.time() >= t_next - eps) {
      for (const auto& o : observers)
        if (o.sample) o.sample(sim);
      for (const auto& o : observers) done = done || (o.done && o.done(sim));
    }
    // A stop after the sample of this step's time, if it has one: the resumed run's next sample
    // time lies after the checkpoint's, so a sample skipped here would be lost.
    if (opt.stop && *opt.stop) {
      s.stopped = true;
      break;
    }
    const double since = std::chrono::duration<double>(clock::now() - last_ck_wall).count();
    if (sim.time() >= next_ck - eps || (wall_every > 0 && since >= wall_every)) {
      write_checkpoint();
      last_ck_wall = clock::now();
      if (every > 0) next_ck = next_multiple(sim.time(), cfg.time.start, every, eps);
    }
    if (done) break;
  }
  s.steps = sim.steps();
  s.particles = p.size();
  s.end_time = sim.time();
  s.threads = omp_get_max_threads();
  s.removed = folder->removals().total();
  s.removed_mass = folder->removals().mass;
  {
    const StepState end = step_state(sim);  // the open boundaries' totals
    s.mass_in = end.mass_in;
    s.mass_out = end.mass_out;
  }
  const double loop = std::chrono::duration<double>(clock::now() - t_loop0).count();
  s.particle_steps_per_second = loop > 0 ? particle_steps / loop : 0;
  if (s.stopped) {
    write_checkpoint();
    folder->update_record([&](io::JsonObject& run) {
      run.set("stopped_at_step", s.steps).set("end_time_s", s.end_time);
      run.set("checkpoint", std::filesystem::relative(s.checkpoint, dir).string());
    });
    s.snapshots = folder->snapshots();
    s.wall_time = leg_wall();
    return s;
  }
  // The final checkpoint before the final snapshot and `completed = true`: the folder state of a
  // longer run (its snapshots numbered on from here), and completed only once all is on disk.
  if (opt.final_checkpoint && (every > 0 || wall_every > 0)) write_checkpoint();
  const int before = folder->snapshots();
  folder->finish(step_state(sim), p, [&](io::JsonObject& run) {
    s.wall_time = leg_wall();
    s.snapshots = folder->snapshots();
    run.set("wall_time_s", s.wall_time).set("steps", s.steps);
    if (std::isfinite(s.wall_time_before))  // all legs (a resumed run's earlier ones too)
      run.set("wall_time_total_s", s.wall_time_before + s.wall_time);
    run.set("end_time_s", s.end_time).set("snapshots", s.snapshots);
    run.set("particle_steps_per_second", s.particle_steps_per_second);
    run.set("checks_wall_time_s", checks.wall_time());
    if (cfg.checks.outside == OutsideAction::remove) run.set("removed_particles", s.removed);
  });
  if (folder->snapshots() > before)  // the final state
    for (const auto& o : observers)
      if (o.output) o.output(sim, before);
  return s;
}

}  // namespace detail

/// Runs `sim` (built from `cfg`, not yet stepped) to cfg.time.end, or to the first sample at
/// which an observer is done, writing into opt.output_dir (prepare_output_dir or
/// check_resume_dir first). Throws NumericalFailure and std::runtime_error as run_scene does;
/// on a failure once the folder is being written, run.json says `completed = false` with the
/// `failure` (record_run_failure).
template <class Sim>
RunSummary drive(Sim& sim, const SceneConfig& cfg, const DriveOptions& opt,
                 const std::vector<Observer<Sim>>& observers = {}) {
  bool opening = false;
  std::unique_ptr<RunFolder> folder;
  try {
    return detail::drive_run(sim, cfg, opt, observers, opening, folder);
  } catch (const NumericalFailure&) {
    throw;  // recorded by StepChecks
  } catch (const std::exception& e) {
    // A checkpoint refused on --resume (of another scene) leaves the folder unchanged.
    if (opening) record_run_failure(folder.get(), opt.output_dir, e.what());
    throw;
  }
}

}  // namespace sph
