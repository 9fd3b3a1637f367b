// The run driver: steps a scene to its end time, writing snapshots, the XDMF index, the time
// series and run.json, with a progress line on long runs.
#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sph/scene/simulation.hpp>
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

namespace {

template <class K>
RunSummary run_with(const SceneConfig& cfg, const RunOptions& opt, const K& kernel) {
  using clock = std::chrono::steady_clock;
  const auto t_wall0 = clock::now();
  Simulation<2, K> sim(cfg, kernel);
  auto& p = sim.particles();
  RunFolder folder(cfg, opt.output_dir, opt.command_line, p.size());
  const Real t_end = cfg.time.end;
  folder.record(step_state(sim), p);
  ProgressLine progress(cfg.time.start, t_end, cfg.time.progress_interval, opt.progress);
  const auto t_loop0 = clock::now();
  long particle_steps = 0;
  while (sim.time() < t_end - 1e-12 * std::max(Real(1), std::abs(t_end))) {
    sim.step(t_end);
    particle_steps += 2 * static_cast<long>(p.size());  // two force evaluations per step
    if (!std::isfinite(sim.last_dt()) || sim.last_dt() <= 0)
      throw std::runtime_error(fmt::format("time step collapsed to {} s at t = {} s, step {}",
                                           sim.last_dt(), sim.time(), sim.steps()));
    folder.record(step_state(sim), p);
    progress.update(step_state(sim));
  }
  RunSummary s;
  s.steps = sim.steps();
  s.particles = p.size();
  s.end_time = sim.time();
  s.threads = omp_get_max_threads();
  folder.finish(step_state(sim), p, [&](io::JsonObject& run) {
    const double wall = std::chrono::duration<double>(clock::now() - t_wall0).count();
    const double loop = std::chrono::duration<double>(clock::now() - t_loop0).count();
    s.wall_time = wall;
    s.snapshots = folder.snapshots();
    s.particle_steps_per_second = loop > 0 ? particle_steps / loop : 0;
    run.set("wall_time_s", wall).set("steps", s.steps);
    run.set("end_time_s", s.end_time).set("snapshots", s.snapshots);
    run.set("particle_steps_per_second", s.particle_steps_per_second);
  });
  return s;
}

}  // namespace

RunSummary run_scene(const SceneConfig& cfg, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  prepare_output_dir(opt.output_dir, opt.overwrite);
  return with_kernel<2>(cfg.discretisation.kernel, cfg.h(),
                        [&](const auto& W) { return run_with(cfg, opt, W); });
}

}  // namespace sph
