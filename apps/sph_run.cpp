// sph_run: run a scene file to its end time.
//   sph_run SCENE.toml | --config SCENE.toml  --output DIR [--set key=value ...] [--dx DX]
//   [--threads N] [--end-time T] [--overwrite] [--resume [DIR]] [--max-steps N] [--dry-run]
// The run folder keeps the console output in run.log. Exit codes (sph::exit_code): 0 done,
// 1 usage error, 2 scene-file error, 3 output-folder error, 4 run failure, 5 stopped early with a
// checkpoint (SIGINT/SIGTERM, --max-steps), 6 numerical failure (failed_state.h5 written).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <sph/io/text_output.hpp>
#include <sph/scene/builder.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/run.hpp>
#include <thread>

#include "common/bridge_template.hpp"
#include "common/command_line.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;

extern "C" void request_stop(int) { stop_requested = 1; }

/// Fault injection for the command-line tests (tests/cli/test_failures.sh), through the driver's
/// after-step hook: SPH_TEST_INJECT=nan@STEP, speed@STEP or push_wall@STEP puts, after STEP, a NaN
/// in the velocity of the first fluid particle, 1e8 m/s for it (the next dt collapses), or moves
/// the first wall particle down by 3 dx.
/// The kill test (tests/cli/test_kill.sh): SPH_TEST_CHECKPOINT_PAUSE_S=T makes the writer sleep
/// T seconds half-way through each checkpoint, so that the test can kill it mid-write.
std::function<void()> checkpoint_pause() {
  const char* e = std::getenv("SPH_TEST_CHECKPOINT_PAUSE_S");
  if (!e) return {};
  const double seconds = std::atof(e);
  return [seconds] { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); };
}

std::function<void(sph::Particles<2>&, long)> fault_injection(sph::Real dx) {
  const char* e = std::getenv("SPH_TEST_INJECT");
  if (!e) return {};
  const std::string s(e);
  const auto at = s.find('@');
  if (at == std::string::npos) return {};
  const std::string what = s.substr(0, at);
  const long step = std::atol(s.c_str() + at + 1);
  return [what, step, dx](sph::Particles<2>& p, long now) {
    if (now != step) return;
    for (sph::Index i = 0; i < p.size(); ++i) {
      if ((what == "nan" || what == "speed") && p.is_fluid(i)) {
        p.v[i][0] = what == "nan" ? std::numeric_limits<sph::Real>::quiet_NaN() : sph::Real(1e8);
        return;
      }
      if (what == "push_wall" && !p.is_fluid(i)) {
        p.x[i][1] -= 3 * dx;
        return;
      }
    }
  };
}

std::string bytes_text(double b) {
  if (b < 1e6) return fmt::format("{:.0f} kB", b / 1e3);
  if (b < 1e9) return fmt::format("{:.1f} MB", b / 1e6);
  return fmt::format("{:.2f} GB", b / 1e9);
}

void print_estimate(const sph::SceneConfig& cfg, const sph::SceneEstimate& e) {
  fmt::print("sph_run: dry run of {}: the scene is valid\n", cfg.source);
  fmt::print("  particles        {} ({} fluid, {} wall)\n", e.particles, e.fluid, e.walls);
  fmt::print("  dx, h            {} m, {:.6g} m\n", cfg.discretisation.dx, e.h);
  fmt::print("  c0 (largest)     {} m/s\n", e.c0_max);
  fmt::print("  dt estimate      {:.3g} s ({}), about {:.3g} steps to t = {} s\n", e.dt, e.dt_limit,
             e.steps, cfg.time.end);
  fmt::print("  memory           {} (particle fields)\n", bytes_text(e.memory_bytes));
  fmt::print("  disk             {} ({} snapshots of {}, {} checkpoints of {})\n",
             bytes_text(e.disk_bytes), e.snapshots, bytes_text(e.snapshot_bytes),
             cfg.checkpoint.keep, bytes_text(e.checkpoint_bytes));
}

/// The folder that --resume continues: its DIR, or without one the --output folder, as
/// bridge_scour's --resume. Throws CLI::ParseError for two different folders, a file as DIR (the
/// scene given after a bare --resume) or no folder at all.
std::string resumed_folder(const std::string& dir, const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (dir.empty()) {
    if (output.empty()) throw CLI::RequiredError("--resume DIR (or --output DIR --resume)");
    return output;
  }
  if (fs::is_regular_file(dir, ec))
    throw CLI::ValidationError("--resume", "'" + dir +
                                               "' is a file, not a run folder (give the scene "
                                               "before --resume, or --resume DIR)");
  const auto folder = [&](const std::string& x) {  // "run/" and "./run" are "run"
    fs::path c = fs::weakly_canonical(x, ec);
    return c.has_filename() ? c : c.parent_path();
  };
  if (!output.empty() && folder(dir) != folder(output))
    throw CLI::ValidationError("--resume", "'" + dir + "' is not the --output folder '" + output +
                                               "': give the run folder once");
  return dir;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ec = sph::exit_code;
  CLI::App app{"libsph: run an SPH scene file (2D weakly-compressible SPH)"};
  std::string scene, config, output, resume;
  std::vector<std::string> sets;
  int threads = 0;
  double end_time = -1, dx = -1;
  long max_steps = -1;
  bool overwrite = false, quiet = false, dry_run = false;
  auto* scene_opt = app.add_option("scene", scene, "scene file (TOML); keys in docs/config.md");
  app.add_option("--config,-c", config, "scene file (instead of the positional SCENE)")
      ->excludes(scene_opt);
  auto* out_opt = app.add_option("--output,-o", output,
                                 "run folder for snapshots, timeseries.csv and run.json");
  auto* resume_opt = app.add_option("--resume", resume,
                                    "continue the run in DIR (without DIR: the --output folder, "
                                    "as bridge_scour's --resume) from its newest valid "
                                    "checkpoint, appending to its outputs (the same scene; "
                                    "time.end may change)")
                         ->expected(0, 1)
                         ->type_name("[DIR]");
  app.add_option("--set", sets,
                 "override a scene key, e.g. --set discretisation.dx=0.01 (repeatable)");
  sph::add_dx_shorthand(app, dx);
  app.add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--end-time", end_time, "override time.end [s]");
  app.add_option("--max-steps", max_steps,
                 "stop with a checkpoint once the run has taken N steps (exit code 5)")
      ->check(CLI::NonNegativeNumber);
  auto* over = app.add_flag("--overwrite", overwrite, "write into a non-empty output folder");
  over->excludes(resume_opt);
  app.add_flag("--dry-run", dry_run,
               "validate the scene, print particle count, h, c0, dt, memory and disk estimates");
  app.add_flag("--quiet,-q", quiet, "no progress lines");
  sph::add_version_flag(app);
  app.footer(sph::exit_code_footer());
  try {
    app.parse(argc, argv);
    if (resume_opt->count() > 0) resume = resumed_folder(resume, output);
    if (scene.empty()) scene = config;
    if (scene.empty()) throw CLI::RequiredError("SCENE (or --config SCENE)");
    if (output.empty() && resume.empty() && !dry_run)
      throw CLI::RequiredError("--output (or --resume DIR)");
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(app, e, "sph_run");
  }
  sph::add_dx_override(sets, dx);
  if (end_time >= 0) sets.push_back(fmt::format("time.end={:.17g}", end_time));

  sph::SceneConfig cfg;
  try {
    cfg = sph::apps::load_app_scene(scene, sets);
    // A scene too large for this machine is a scene error, before the output folder exists.
    sph::check_scene_fits(cfg);
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return ec::scene;
  }
  if (dry_run) {
    try {
      print_estimate(cfg, sph::estimate_scene(cfg));
    } catch (const std::exception& e) {
      fmt::print(stderr, "sph_run: error: {}: {}\n", cfg.source, e.what());
      return ec::scene;
    }
    return ec::done;
  }
  sph::DriveOptions opt;
  opt.program = "sph_run";
  opt.after_step = fault_injection(cfg.discretisation.dx);
  opt.checkpoint_halfway = checkpoint_pause();
  opt.output_dir = resume.empty() ? output : resume;
  opt.overwrite = overwrite;
  opt.resume = !resume.empty();
  opt.max_steps = max_steps;
  opt.threads = threads;
  opt.progress = !quiet;
  opt.command_line = sph::joined_command_line(argc, argv);
  opt.stop = &stop_requested;
  try {
    if (opt.resume)
      sph::check_resume_dir(opt.output_dir);
    else
      sph::prepare_output_dir(output, overwrite);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return ec::output;
  }
  const auto log = sph::start_run_log(opt.output_dir, opt.resume, "sph_run");  // until main ends
  if (!log) return ec::output;
  opt.overwrite = true;  // the folder was checked above; it holds run.log now
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    fmt::print("sph_run: {} -> {}\n", scene, opt.output_dir);
    const auto s = sph::run_scene(cfg, opt);
    if (s.stopped) {
      fmt::print(stderr,
                 "sph_run: stopped at step {}, t = {:.9g} s ({}); checkpoint {}; continue with "
                 "--resume {}\n",
                 s.steps, s.end_time, stop_requested ? "signal" : "--max-steps", s.checkpoint,
                 opt.output_dir);
      return ec::stopped;
    }
    fmt::print(
        "sph_run: done: {} particles, {} steps to t = {:.4g} s in {:.1f} s wall time on {} threads "
        "({:.3g} particle-steps/s), {} snapshots{}\n",
        s.particles, s.steps, s.end_time, s.wall_time, s.threads, s.particle_steps_per_second,
        s.snapshots, s.removed ? fmt::format(", {} fluid particles removed", s.removed) : "");
  } catch (const sph::NumericalFailure& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return ec::numerical;
  } catch (const std::exception& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return ec::run;
  }
  return ec::done;
}
