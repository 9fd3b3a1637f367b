// The run driver: steps a scene to its end time, writing snapshots, the XDMF index, the time
// series and run.json, with a progress line on long runs; checkpoints and --resume; the
// numerical-failure checks after every step and the removal of particles leaving the domain.
#include <fmt/core.h>
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <sph/io/checkpoint.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/restart.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sph/scene/simulation.hpp>
#include <sph/scene/step_checks.hpp>
#include <stdexcept>

namespace sph {

namespace fs = std::filesystem;

void prepare_output_dir(const std::string& dir, bool overwrite) {
  if (dir.empty()) throw std::runtime_error("no output folder given (--output DIR)");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw std::runtime_error("output path '" + dir + "' is not a folder");
    if (!fs::is_empty(dir, ec) && !overwrite)
      throw std::runtime_error(
          "output folder '" + dir +
          "' is not empty: pass --overwrite to replace its run, or choose another");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + dir + "': " + ec.message());
}

void save_run_folder(io::CheckpointData& d, const RunFolderState& s) {
  d.put("folder.snapshots", s.snapshots);
  d.put("folder.started", static_cast<std::uint8_t>(s.started));
  d.put("folder.next_row", s.next_row);
  d.put("folder.next_out", s.next_out);
  d.put("folder.last_snapshot_time", s.last_snapshot_time);
  d.put("folder.timeseries_bytes", s.timeseries_bytes);
  d.put_vector("folder.snapshot_times", s.snapshot_times);
  d.put_vector("folder.snapshot_sizes", s.snapshot_sizes);
  d.put("removals.by_side", s.removals.by_side);
  d.put_vector("removals.mass", s.removals.mass);
}

RunFolderState load_run_folder(const io::CheckpointData& d) {
  RunFolderState s;
  s.snapshots = d.get<int>("folder.snapshots");
  s.started = d.get<std::uint8_t>("folder.started") != 0;
  s.next_row = d.get<Real>("folder.next_row");
  s.next_out = d.get<Real>("folder.next_out");
  s.last_snapshot_time = d.get<Real>("folder.last_snapshot_time");
  s.timeseries_bytes = d.get<long>("folder.timeseries_bytes");
  s.snapshot_times = d.get_vector<double>("folder.snapshot_times");
  s.snapshot_sizes = d.get_vector<Index>("folder.snapshot_sizes");
  s.removals.by_side = d.get<std::array<long, 4>>("removals.by_side");
  s.removals.mass = d.get_vector<Real>("removals.mass");
  return s;
}

io::CheckpointData newest_valid_checkpoint(const std::string& dir, const std::string& program) {
  const auto all = io::list_checkpoints(dir);
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      return io::read_checkpoint(*it);
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}: warning: skipping {}\n", program, e.what());
    }
  }
  throw std::runtime_error("cannot resume: no valid checkpoint in '" + dir + "'");
}

std::string write_run_checkpoint(const std::string& dir, long step, const io::CheckpointData& d,
                                 int keep) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir + "': " + ec.message());
  const std::string path = (fs::path(dir) / io::checkpoint_name(step)).string();
  io::write_checkpoint(path, d);
  io::prune_checkpoints(dir, keep);
  return path;
}

void check_resume_dir(const std::string& dir) {
  std::error_code ec;
  if (dir.empty()) throw std::runtime_error("no folder to resume given (--resume DIR)");
  if (!fs::is_directory(fs::path(dir) / "checkpoints", ec))
    throw std::runtime_error("cannot resume '" + dir +
                             "': it has no checkpoints/ folder (not a run folder, or a run that "
                             "wrote no checkpoint)");
}

namespace {

using clock = std::chrono::steady_clock;

/// Test hooks (SPH_TEST_INJECT=nan@STEP, speed@STEP or push_wall@STEP): after STEP, a NaN in the
/// velocity of the first fluid particle, 1e8 m/s for it (the next dt collapses), or the first
/// wall particle moved down by 3 dx.
struct TestHook {
  std::string what;
  long step = -1;
  TestHook() {
    const char* e = std::getenv("SPH_TEST_INJECT");
    if (!e) return;
    const std::string s(e);
    const auto at = s.find('@');
    if (at == std::string::npos) return;
    what = s.substr(0, at);
    step = std::atol(s.c_str() + at + 1);
  }
  void apply(Particles<2>& p, long step_now, Real dx) const {
    if (step_now != step) return;
    for (Index i = 0; i < p.size(); ++i) {
      if ((what == "nan" || what == "speed") && p.is_fluid(i)) {
        p.v[i][0] = what == "nan" ? std::numeric_limits<Real>::quiet_NaN() : Real(1e8);
        return;
      }
      if (what == "push_wall" && !p.is_fluid(i)) {
        p.x[i][1] -= 3 * dx;
        return;
      }
    }
  }
};

template <class K>
RunSummary run_with(const SceneConfig& cfg, const RunOptions& opt, const K& kernel) {
  const auto t_wall0 = clock::now();
  Simulation<2, K> sim(cfg, kernel);
  auto& p = sim.particles();
  p.enable_reference_position();
  const fs::path dir(opt.output_dir);
  const std::string ck_dir = (dir / "checkpoints").string();
  const Real t_end = cfg.time.end;
  Index fluid0 = 0;
  for (Index i = 0; i < p.size(); ++i) fluid0 += p.is_fluid(i);

  RunSummary s;
  std::unique_ptr<RunFolder> folder;
  if (opt.resume) {
    const auto d = newest_valid_checkpoint(ck_dir, "sph_run");
    restore_simulation(d, sim);
    const RunFolderState st = load_run_folder(d);
    fluid0 = d.get<Index>("run.initial_fluid");
    folder = std::make_unique<RunFolder>(cfg, opt.output_dir, opt.command_line, p.size(), &st);
    folder->reindex_snapshots(p);
    s.resumed_from = sim.steps();
    fmt::print("sph_run: resumed from {} (step {}, t = {:.9g} s)\n", d.source, sim.steps(),
               sim.time());
  } else {
    folder = std::make_unique<RunFolder>(cfg, opt.output_dir, opt.command_line, p.size());
    folder->record(step_state(sim), p);
  }
  const bool checkpoints = cfg.checkpoint.interval > 0 || cfg.checkpoint.wall_interval > 0;
  auto write_checkpoint = [&] {
    io::CheckpointData d;
    save_simulation(d, sim);
    save_run_folder(d, folder->state());
    d.put("run.initial_fluid", fluid0);
    s.checkpoint = write_run_checkpoint(ck_dir, sim.steps(), d, cfg.checkpoint.keep);
  };
  // The next checkpoint by simulated time: the first multiple of the interval after now.
  const Real every = cfg.checkpoint.interval;
  Real next_ck = std::numeric_limits<Real>::infinity();
  if (every > 0)
    next_ck =
        cfg.time.start + (std::floor((sim.time() - cfg.time.start) / every + 1e-9) + 1) * every;
  auto last_ck_wall = clock::now();

  StepChecks checks(cfg, opt.output_dir, "sph_run");
  const TestHook hook;

  ProgressLine progress(sim.time(), t_end, cfg.time.progress_interval, opt.progress);
  const auto t_loop0 = clock::now();
  long particle_steps = 0;
  while (sim.time() < t_end - 1e-12 * std::max(Real(1), std::abs(t_end))) {
    if (opt.max_steps >= 0 && sim.steps() >= opt.max_steps) {
      s.stopped = true;
      break;
    }
    sim.step(t_end);
    particle_steps += 2 * static_cast<long>(p.size());  // two force evaluations per step
    hook.apply(p, sim.steps(), cfg.discretisation.dx);

    checks.after_step(p, sim.model(), step_state(sim), sim.last_limit_dt(), *folder, fluid0);
    folder->record(step_state(sim), p);
    progress.update(step_state(sim));
    if (opt.stop && *opt.stop) {
      s.stopped = true;
      break;
    }
    const double since = std::chrono::duration<double>(clock::now() - last_ck_wall).count();
    const bool by_wall = cfg.checkpoint.wall_interval > 0 && since >= cfg.checkpoint.wall_interval;
    if (sim.time() >= next_ck - 1e-12 || by_wall) {
      write_checkpoint();
      last_ck_wall = clock::now();
      while (next_ck <= sim.time() + 1e-12) next_ck += every;
    }
  }
  s.steps = sim.steps();
  s.particles = p.size();
  s.end_time = sim.time();
  s.threads = omp_get_max_threads();
  s.removed = folder->removals().total();
  s.snapshots = folder->snapshots();
  const double loop = std::chrono::duration<double>(clock::now() - t_loop0).count();
  s.particle_steps_per_second = loop > 0 ? particle_steps / loop : 0;
  if (s.stopped) {
    write_checkpoint();
    folder->update_record([&](io::JsonObject& run) {
      run.set("stopped_at_step", s.steps).set("end_time_s", s.end_time);
      run.set("checkpoint", fs::relative(s.checkpoint, dir).string());
    });
    s.wall_time = std::chrono::duration<double>(clock::now() - t_wall0).count();
    return s;
  }
  folder->finish(step_state(sim), p, [&](io::JsonObject& run) {
    const double wall = std::chrono::duration<double>(clock::now() - t_wall0).count();
    s.wall_time = wall;
    s.snapshots = folder->snapshots();
    run.set("wall_time_s", wall).set("steps", s.steps);
    run.set("end_time_s", s.end_time).set("snapshots", s.snapshots);
    run.set("particle_steps_per_second", s.particle_steps_per_second);
    run.set("checks_wall_time_s", checks.wall_time());
    if (cfg.checks.outside == "remove") run.set("removed_particles", s.removed);
  });
  if (checkpoints) write_checkpoint();
  return s;
}

template <class K>
SceneEstimate estimate_with(const SceneConfig& cfg, const K& kernel) {
  Simulation<2, K> sim(cfg, kernel);
  const auto& p = sim.particles();
  SceneEstimate e;
  e.particles = p.size();
  for (Index i = 0; i < p.size(); ++i) e.fluid += p.is_fluid(i);
  e.walls = e.particles - e.fluid;
  e.h = cfg.h();
  for (const auto& ph : cfg.phases) e.c0_max = std::max<double>(e.c0_max, ph.c0);
  const auto& n = cfg.numerics;
  if (n.time_step == "fixed") {
    e.dt = n.dt;
    e.dt_limit = "fixed";
  } else {
    // Sound speed c0 (1 + 10%) for the density variation of weak compressibility.
    e.dt = n.cfl * e.h / (1.1 * e.c0_max);
    e.dt_limit = "cfl";
    const Real nu = sim.model().explicit_kinematic_viscosity();  // implicit phases: no limit
    if (nu > 0 && n.viscous_factor * e.h * e.h / nu < e.dt) {
      e.dt = n.viscous_factor * e.h * e.h / nu;
      e.dt_limit = "viscous";
    }
  }
  e.steps = (cfg.time.end - cfg.time.start) / e.dt;
  p.registry().for_each_bytes(
      [&](const std::string&, const void*, std::size_t bytes) { e.checkpoint_bytes += bytes; });
  e.memory_bytes = e.checkpoint_bytes + 16.0 * e.particles;  // + x_ref, the grid's arrays
  for (const auto& v : p.registry().output_views())
    e.snapshot_bytes += (v.type == io::DType::f64 ? 8.0 : 4.0) * v.components * e.particles;
  e.snapshots = cfg.output.snapshots
                    ? static_cast<int>(std::floor(
                          (cfg.time.end - cfg.time.start) / cfg.time.output_interval + 1e-9)) +
                          2
                    : 0;
  e.disk_bytes = e.snapshots * e.snapshot_bytes + cfg.checkpoint.keep * e.checkpoint_bytes;
  return e;
}

}  // namespace

SceneEstimate estimate_scene(const SceneConfig& cfg) {
  return with_kernel<2>(cfg.discretisation.kernel, cfg.h(),
                        [&](const auto& W) { return estimate_with(cfg, W); });
}

RunSummary run_scene(const SceneConfig& cfg, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.resume)
    check_resume_dir(opt.output_dir);
  else
    prepare_output_dir(opt.output_dir, opt.overwrite);
  return with_kernel<2>(cfg.discretisation.kernel, cfg.h(),
                        [&](const auto& W) { return run_with(cfg, opt, W); });
}

}  // namespace sph
