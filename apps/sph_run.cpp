// sph_run: run a scene file to its end time.
//   sph_run SCENE.toml --output DIR [--set key=value ...] [--threads N] [--end-time T]
//   [--overwrite]
// Exit codes: 0 success, 1 usage error, 2 scene-file error, 3 output-folder error, 4 run failure.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <sph/io/text_output.hpp>
#include <sph/scene/run.hpp>

int main(int argc, char** argv) {
  CLI::App app{"libsph: run an SPH scene file (2D weakly-compressible SPH)"};
  std::string scene, output;
  std::vector<std::string> sets;
  int threads = 0;
  double end_time = -1;
  bool overwrite = false, quiet = false;
  app.add_option("scene", scene, "scene file (TOML); keys in docs/config.md")->required();
  app.add_option("--output,-o", output, "run folder for snapshots, timeseries.csv and run.json")
      ->required();
  app.add_option("--set", sets,
                 "override a scene key, e.g. --set discretisation.dx=0.01 (repeatable)");
  app.add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--end-time", end_time, "override time.end [s]");
  app.add_flag("--overwrite", overwrite, "write into a non-empty output folder");
  app.add_flag("--quiet,-q", quiet, "no progress lines");
  app.set_version_flag("--version",
                       std::string(sph::io::version()) + " (" + sph::io::git_hash() + ")");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  std::string cmd;
  for (int k = 0; k < argc; ++k) cmd += (k ? " " : "") + std::string(argv[k]);
  if (end_time >= 0) sets.push_back(fmt::format("time.end={:.17g}", end_time));

  sph::SceneConfig cfg;
  try {
    cfg = sph::load_scene_config(scene, sets);
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return 2;
  }
  sph::RunOptions opt;
  opt.output_dir = output;
  opt.overwrite = overwrite;
  opt.threads = threads;
  opt.progress = !quiet;
  opt.command_line = cmd;
  try {
    sph::prepare_output_dir(output, overwrite);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return 3;
  }
  try {
    fmt::print("sph_run: {} -> {}\n", scene, output);
    const auto s = sph::run_scene(cfg, opt);
    fmt::print(
        "sph_run: done: {} particles, {} steps to t = {:.4g} s in {:.1f} s wall time on {} threads "
        "({:.3g} particle-steps/s), {} snapshots\n",
        s.particles, s.steps, s.end_time, s.wall_time, s.threads, s.particle_steps_per_second,
        s.snapshots);
  } catch (const std::exception& e) {
    fmt::print(stderr, "sph_run: error: {}\n", e.what());
    return 4;
  }
  return 0;
}
