// The run driver: steps a scene to its end time, writing snapshots, the XDMF index, the time
// series and run.json, with a progress line on long runs.
#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>
#include <sph/io/hdf5_snapshot.hpp>
#include <sph/io/text_output.hpp>
#include <sph/io/xdmf.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/run.hpp>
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

std::string format_duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

template <class K>
RunSummary run_with(const SceneConfig& cfg, const RunOptions& opt, const K& kernel) {
  using clock = std::chrono::steady_clock;
  const auto t_wall0 = clock::now();
  Simulation<2, K> sim(cfg, kernel);
  auto& p = sim.particles();
  const fs::path dir(opt.output_dir);

  io::JsonObject run;
  run.set("program", "libsph").set("version", io::version()).set("git_hash", io::git_hash());
  run.set("scene", cfg.source).set("command_line", opt.command_line);
  run.set("threads", omp_get_max_threads()).set("particles", static_cast<long>(p.size()));
  run.set("completed", false);
  run.set_raw("config", cfg.resolved_json.empty() ? "{}" : cfg.resolved_json);
  run.write((dir / "run.json").string());

  // Time series: one row per `timeseries_interval` of simulated time (0: every step).
  std::vector<std::string> cols = {"time_s",   "step",      "dt_s",
                                   "dt_limit", "particles", "fluid_particles"};
  for (const auto& ph : cfg.phases) cols.push_back("mass_" + ph.name + "_kg_per_m");
  for (const char* c :
       {"momentum_x_kg_per_s", "momentum_y_kg_per_s", "kinetic_energy_J_per_m",
        "potential_energy_J_per_m", "max_speed_m_per_s", "rho_min_kg_per_m3", "rho_max_kg_per_m3"})
    cols.push_back(c);
  if (cfg.diagnostics.front) cols.push_back("front_x_m");
  io::CsvWriter ts((dir / "timeseries.csv").string(), cols);
  const Real front_start = cfg.blocks.empty() ? cfg.domain.min[0] : cfg.blocks[0].min[0];
  const Real front_bin = cfg.diagnostics.front_bin * cfg.discretisation.dx;
  auto write_row = [&] {
    const auto b = fluid_budget(p, cfg.phases.size(), sim.model().gravity);
    std::vector<std::string> row = {
        fmt::format("{:.9g}", sim.time()),    fmt::format("{}", sim.steps()),
        fmt::format("{:.6g}", sim.last_dt()), to_string(sim.last_limit()),
        fmt::format("{}", p.size()),          fmt::format("{}", b.fluid)};
    for (Real m : b.mass) row.push_back(fmt::format("{:.12g}", m));
    for (Real v :
         {b.momentum[0], b.momentum[1], b.kinetic, b.potential, b.max_speed, b.rho_min, b.rho_max})
      row.push_back(fmt::format("{:.9g}", v));
    if (cfg.diagnostics.front)
      row.push_back(fmt::format("{:.6g}", front_position(p, front_start, front_bin)));
    ts.row_text(row);
  };

  io::XdmfSeries xdmf((dir / "snapshots.xdmf").string());
  int snap = 0;
  Real last_snapshot_time = -std::numeric_limits<Real>::infinity();
  auto write_snapshot = [&] {
    if (!cfg.output.snapshots) return;
    last_snapshot_time = sim.time();
    const std::string name = fmt::format("snapshot_{:06d}.h5", snap++);
    const auto views = p.registry().output_views();
    io::write_snapshot((dir / name).string(), sim.time(), sim.steps(), p.size(), views);
    xdmf.add(name, sim.time(), p.size(), views);
  };

  const Real t_end = cfg.time.end;
  Real next_out = cfg.time.start + cfg.time.output_interval;
  Real next_row = cfg.time.start + cfg.time.timeseries_interval;
  write_snapshot();
  write_row();
  auto last_progress = clock::now();
  const auto t_loop0 = clock::now();
  long particle_steps = 0;
  while (sim.time() < t_end - 1e-12 * std::max(Real(1), std::abs(t_end))) {
    sim.step(t_end);
    particle_steps += 2 * static_cast<long>(p.size());  // two force evaluations per step
    if (!std::isfinite(sim.last_dt()) || sim.last_dt() <= 0)
      throw std::runtime_error(fmt::format("time step collapsed to {} s at t = {} s, step {}",
                                           sim.last_dt(), sim.time(), sim.steps()));
    if (sim.time() >= next_row - 1e-12) {  // timeseries_interval = 0: every step
      write_row();
      const Real every = cfg.time.timeseries_interval;
      if (every > 0)
        while (next_row <= sim.time() + 1e-12) next_row += every;
    }
    if (sim.time() >= next_out - 1e-12) {
      write_snapshot();
      while (next_out <= sim.time() + 1e-12) next_out += cfg.time.output_interval;
    }
    const auto now = clock::now();
    if (opt.progress &&
        std::chrono::duration<double>(now - last_progress).count() >= cfg.time.progress_interval) {
      last_progress = now;
      const double el = std::chrono::duration<double>(now - t_loop0).count();
      const double frac = (sim.time() - cfg.time.start) / (t_end - cfg.time.start);
      fmt::print(stderr,
                 "  t = {:.4f} s of {:.4f} s ({:4.1f}%)  step {}  dt = {:.2e} s ({})  {:.0f} "
                 "steps/s  ETA {}\n",
                 sim.time(), t_end, 100 * frac, sim.steps(), sim.last_dt(),
                 to_string(sim.last_limit()), sim.steps() / el,
                 format_duration(el * (1 - frac) / std::max(frac, 1e-9)));
    }
  }
  if (last_snapshot_time != sim.time()) write_snapshot();  // the final state is always on disk
  const double wall = std::chrono::duration<double>(clock::now() - t_wall0).count();
  const double loop = std::chrono::duration<double>(clock::now() - t_loop0).count();
  RunSummary s;
  s.steps = sim.steps();
  s.particles = p.size();
  s.end_time = sim.time();
  s.wall_time = wall;
  s.snapshots = snap;
  s.threads = omp_get_max_threads();
  s.particle_steps_per_second = loop > 0 ? particle_steps / loop : 0;
  run.set("completed", true).set("wall_time_s", wall).set("steps", s.steps);
  run.set("end_time_s", s.end_time).set("snapshots", snap);
  run.set("particle_steps_per_second", s.particle_steps_per_second);
  run.write((dir / "run.json").string());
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
