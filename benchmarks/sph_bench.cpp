// sph_bench: times the step on the benchmark dam break (1 m x 2 m water column in a 4 m x 3 m
// tank), I/O off, neighbour search and sorting included. --sediment puts the column on a 0.2 m
// saturated sand bed over the whole floor (HBP viscosity with a Drucker-Prager yield stress on
// the effective pressure, pore-pressure columns, Vand suspension). Per-pass times: grid (binning
// and the Morton counting sort), sort (permuting every field), eos+walls, rheology (pore
// pressure and apparent viscosity), stress (strain-rate operator only), continuity+momentum (one
// fused pass), integrate. Timed over --sim-time seconds of flow (0.1 s) or exactly --steps steps.
//   sph_bench [--dx DX] [--threads N] [--sim-time T | --steps S] [--sediment] [--h-over-dx R]
//             [--kernel NAME] [--cells-per-support K] [--sort-interval S] [--integrator NAME]
//             [--set key=value ...] [--json] [--output FILE]
//   sph_bench --config SCENE.toml [--dx DX] [--set key=value ...] ...   (a scene file instead)
// --dp is the old spelling of --dx. --output FILE also writes the JSON object to FILE.
// particle_steps_per_second counts particles x force evaluations per second: the symplectic
// scheme evaluates the rates twice per step, the leapfrog once, and each evaluation counts
// (docs/performance.md).
#include <fmt/core.h>
#include <omp.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <exception>
#include <sph/io/text_output.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

#include "common/bridge_template.hpp"
#include "common/command_line.hpp"

namespace {

std::string scene_text(double dp, double h_over_dx, const std::string& kernel, bool sediment,
                       int cells_per_support, int sort_interval, double skin, double cap,
                       const std::string& viscous, const std::string& integrator) {
  // The sand bed: the bridge-scour sand (docs/bridge.md) with a lower viscosity cap, so that the
  // acoustic limit, not the viscous one, sets the step as in the water case.
  const std::string bed = R"(
[phases.sand]
rho0 = 1800.0
c0 = 45.0
rheology = "hbp"
dynamic_viscosity = 1.0e-2
power_index = 1.0
papanastasiou_m = 100.0
viscosity_cap = {cap}
yield_criterion = "drucker_prager"
friction_angle = 35.0
cohesion = 0.0
dp_matching = "plane_strain"
porosity = 0.4
[[blocks]]
phase = "sand"
min = [0.0, 0.0]
max = [4.0, 0.2]
)";
  const std::string bed_text = fmt::format(fmt::runtime(bed), fmt::arg("cap", cap));
  const double y0 = sediment ? 0.2 : 0.0;
  const double margin = 0.1 + 3 * dp;  // the domain holds the 3-layer wall band at any dp
  return fmt::format(R"(
title = "benchmark dam break: 1 m x 2 m water column in a 4 m x 3 m tank"
[domain]
min = [{}, {}]
max = [{}, {}]
[time]
end = 100.0
[discretisation]
dx = {}
h_over_dx = {}
kernel = "{}"
[numerics]
integrator = "{}"
density_diffusion = "fourtakas"
delta = 0.1
viscous_integration = "{}"
[neighbors]
cells_per_support = {}
sort_interval = {}
skin = {}
[phases.water]
rho0 = 1000.0
c0 = 45.0
dynamic_viscosity = 1.0e-3
[[blocks]]
phase = "water"
min = [0.0, {}]
max = [1.0, {}]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [4.0, 3.0]
open_top = true
)",
                     -margin, -margin, 4 + margin, 3 + margin, dp, h_over_dx, kernel, integrator,
                     viscous, cells_per_support, sort_interval, skin, y0, y0 + 2.0) +
         (sediment ? bed_text : "");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"libsph benchmark: the water step on a 2D dam break"};
  double dp = 0.01, h_over_dx = 1.3;
  int threads = 0, steps = 0, warmup = 5, cells_per_support = 1, sort_interval = 1;
  double sim_time = 0.1, skin = sph::SimulationOptions<2>{}.skin;
  bool sediment = false;
  double cap = 200.0;
  std::string viscous = "explicit";
  std::string integrator = "symplectic";
  std::string kernel = "wendland_c2";
  bool json = false;
  std::string config, output;
  std::vector<std::string> sets;
  auto* dx_opt =
      app.add_option("--dx,--dp", dp, "particle spacing [m] (default 0.01; --dp: the old name)")
          ->check(CLI::Range(1e-4, 0.1));
  auto* config_opt = app.add_option(
      "--config,-c", config,
      "time this scene file instead of the built-in dam break (--dx and --set apply to it)");
  app.add_option("--set", sets, "override a scene key, e.g. --set numerics.cfl=0.2 (repeatable)");
  app.add_option("--output,-o", output, "also write the JSON object to this file");
  app.add_option("--threads", threads, "OpenMP threads (default: all)")->check(CLI::Range(1, 1024));
  app.add_option("--sim-time", sim_time, "timed span of simulated time [s] (default 0.1)")
      ->check(CLI::Range(1e-6, 10.0));
  app.add_option("--steps", steps, "timed steps, instead of --sim-time")
      ->check(CLI::Range(1, 1000000));
  app.add_flag("--sediment", sediment, "the dam break over a 0.2 m saturated sand bed");
  app.add_option("--cap", cap, "the sand's viscosity cap [Pa s] (default 200)")
      ->check(CLI::Range(1.0, 1e9));
  app.add_option("--viscous-integration", viscous,
                 "[numerics] viscous_integration: explicit | implicit | implicit_excess")
      ->check(CLI::IsMember({"explicit", "implicit", "implicit_excess"}));
  app.add_option("--integrator", integrator,
                 "[numerics] integrator: symplectic (2 force evaluations per step) | leapfrog (1)")
      ->check(CLI::IsMember({"symplectic", "leapfrog"}));
  app.add_option("--warmup", warmup, "untimed steps first")->check(CLI::Range(0, 10000));
  app.add_option("--h-over-dx", h_over_dx, "h / dp")->check(CLI::Range(0.9, 3.0));
  app.add_option("--kernel", kernel, "wendland_c2 | cubic_spline");
  app.add_option("--cells-per-support", cells_per_support,
                 "[neighbors] cells_per_support: cells of support / K (1: 3x3 stencil, 2: 5x5)")
      ->check(CLI::Range(1, 3));
  app.add_option("--sort-interval", sort_interval,
                 "[neighbors] sort_interval: Morton re-sort every S steps")
      ->check(CLI::Range(1, 1000));
  app.add_option("--skin", skin,
                 "[neighbors] skin: Verlet-list skin as a fraction of the support (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--json", json, "print one JSON object");
  // The built-in scene's knobs: a scene file sets them itself.
  for (const char* name :
       {"--sediment", "--cap", "--viscous-integration", "--integrator", "--h-over-dx", "--kernel",
        "--cells-per-support", "--sort-interval", "--skin"})
    app.get_option(name)->excludes(config_opt);
  sph::add_version_flag(app);
  namespace ec = sph::exit_code;
  app.footer(sph::exit_code_footer({ec::done, ec::usage, ec::scene, ec::output}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(app, e, "sph_bench");
  }
  if (threads > 0) omp_set_num_threads(threads);

  sph::SceneConfig cfg;
  try {
    if (config.empty()) {
      cfg = sph::parse_scene_config(scene_text(dp, h_over_dx, kernel, sediment, cells_per_support,
                                               sort_interval, skin, cap, viscous, integrator),
                                    "sph_bench scene", sets);
    } else {
      if (dx_opt->count() > 0) sph::add_dx_override(sets, dp);
      cfg = sph::apps::load_app_scene(config, sets);
      dp = cfg.discretisation.dx;  // what the report names: the scene's
      h_over_dx = cfg.discretisation.h_over_dx;
      kernel = cfg.discretisation.kernel;
      cells_per_support = cfg.neighbors.cells_per_support;
      sort_interval = cfg.neighbors.sort_interval;
      skin = cfg.neighbors.skin;
      integrator = sph::to_string(cfg.numerics.integrator);
      viscous = sph::to_string(cfg.numerics.viscous_integration);
    }
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "sph_bench: error: {}\n", e.what());
    return ec::scene;
  }
  return sph::with_kernel<2>(cfg.discretisation.kernel, cfg.h(), [&](const auto& W) {
    using K = std::decay_t<decltype(W)>;
    sph::Simulation<2, K> sim(cfg, W);
    for (int k = 0; k < warmup; ++k) sim.step(cfg.time.end);
    const auto before = sim.pass_times();
    const long cg0 = sim.viscous_totals().iterations;
    const long builds0 = sim.list_builds();
    const double t_sim0 = sim.time();
    const auto t0 = std::chrono::steady_clock::now();
    // A scene file's time.end also ends the timed span.
    if (steps > 0)
      for (int k = 0; k < steps && sim.time() < cfg.time.end; ++k) sim.step(cfg.time.end);
    else
      while (sim.time() - t_sim0 < sim_time && sim.time() < cfg.time.end) sim.step(cfg.time.end);
    steps = static_cast<int>(sim.steps() - warmup);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& after = sim.pass_times();
    const double cg_per_step =
        static_cast<double>(sim.viscous_totals().iterations - cg0) / std::max(steps, 1);
    const long n = sim.particles().size();
    const long pairs = sim.count_pairs();  // ordered pairs i != j within the support
    const int evals_per_step = sph::evaluations_per_step(cfg.numerics.integrator);
    const double evals = static_cast<double>(evals_per_step) * steps;  // force evaluations
    const double pss = n * evals / wall;
    const double ips = static_cast<double>(pairs) * evals / wall;
    const double per = 1e3 / steps;  // ms per step
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double rss = 1024.0 * static_cast<double>(usage.ru_maxrss);  // peak RSS [bytes]
    sph::io::JsonObject o;
    o.set("benchmark", !config.empty() ? "scene " + cfg.source
                       : sediment      ? "dam_break_sediment_bed"
                                       : "dam_break_water")
        .set("dp_m", dp)
        .set("h_over_dx", h_over_dx);
    o.set("kernel", kernel).set("threads", omp_get_max_threads());
    o.set("cells_per_support", cells_per_support).set("sort_interval", sort_interval);
    o.set("skin", skin).set("list_builds", sim.list_builds() - builds0);
    o.set("particles", n).set("steps", static_cast<long>(steps));
    o.set("integrator", integrator)
        .set("force_evaluations_per_step", evals_per_step)
        .set("simulated_time_s", sim.time() - t_sim0);
    o.set("wall_time_s", wall).set("particle_steps_per_second", pss);
    o.set("pair_interactions_per_second", ips);
    o.set("interactions_per_particle", static_cast<double>(pairs) / n);
    o.set("peak_rss_bytes", rss).set("peak_rss_bytes_per_particle", rss / n);
    o.set("ms_per_step_grid", (after.grid - before.grid) * per);
    o.set("ms_per_step_sort", (after.sort - before.sort) * per);
    o.set("ms_per_step_eos_walls", (after.boundary - before.boundary) * per);
    o.set("ms_per_step_rheology", (after.rheology - before.rheology) * per);
    o.set("ms_per_step_stress", (after.stress - before.stress) * per);
    o.set("ms_per_step_continuity_momentum", (after.rates - before.rates) * per);
    o.set("ms_per_step_integrate", (after.integrate - before.integrate) * per);
    o.set("ms_per_step_viscous_solve", (after.viscous_solve - before.viscous_solve) * per);
    o.set("viscous_integration", viscous).set("viscosity_cap_Pa_s", cap);
    o.set("cg_iterations_per_step", cg_per_step);
    o.set("wall_time_per_simulated_second_s", wall / (sim.time() - t_sim0));
    if (!output.empty()) {
      try {
        sph::io::write_text_atomic(output, o.str() + "\n");
      } catch (const std::exception& e) {
        fmt::print(stderr, "sph_bench: error: {}\n", e.what());
        return ec::output;
      }
    }
    if (json) {
      fmt::print("{}\n", o.str());
    } else {
      fmt::print(
          "{} benchmark{}: dp = {} m, h = {} dp, kernel {}, {} threads, cells of 1/{} "
          "support, re-sort every {} steps\n",
          config.empty() ? "dam break" : cfg.source, sediment ? " over a sand bed" : "", dp,
          h_over_dx, kernel, omp_get_max_threads(), cells_per_support, sort_interval);
      fmt::print("  particles               {}\n", n);
      if (skin > 0)
        fmt::print("  Verlet list             skin {} support, {} builds ({:.1f} steps each)\n",
                   skin, sim.list_builds() - builds0,
                   steps / std::max(1.0, static_cast<double>(sim.list_builds() - builds0)));
      fmt::print(
          "  steps                   {} ({}, {} force evaluations each), {:.4f} s simulated\n",
          steps, integrator, evals_per_step, sim.time() - t_sim0);
      fmt::print("  wall time               {:.3f} s\n", wall);
      fmt::print("  particle-steps/s        {:.3e}  (particles x force evaluations / s)\n", pss);
      fmt::print("  pair interactions/s     {:.3e}  ({:.1f} neighbours per particle)\n", ips,
                 static_cast<double>(pairs) / n);
      fmt::print("  peak memory             {:.1f} MB ({:.0f} bytes per particle)\n", rss / 1e6,
                 rss / n);
      fmt::print(
          "  per step [ms]: grid {:.3f}  sort {:.3f}  eos+walls {:.3f}  rheology {:.3f}  "
          "stress {:.3f}  continuity+momentum {:.3f}  integrate {:.3f}  viscous solve {:.3f}\n",
          (after.grid - before.grid) * per, (after.sort - before.sort) * per,
          (after.boundary - before.boundary) * per, (after.rheology - before.rheology) * per,
          (after.stress - before.stress) * per, (after.rates - before.rates) * per,
          (after.integrate - before.integrate) * per,
          (after.viscous_solve - before.viscous_solve) * per);
      fmt::print(
          "  wall time per simulated second {:.1f} s; viscous integration {}, {:.1f} BiCGStab "
          "iterations per step\n",
          wall / (sim.time() - t_sim0), viscous, cg_per_step);
    }
    return 0;
  });
}
