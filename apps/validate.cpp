// validate: run a named validation case, write its data and plots into DIR, and print measured
// against reference values.
//   validate CASE --output DIR [--dx M] [--end-time T] [--threads N] [--overwrite] [-q]
//            [--set key=value ...] [--config FILE] [--convergence [--dx LIST]]
// --scene is the old spelling of --config, --dp of the ladder --dx LIST. Each run folder keeps
// its console output in run.log, DIR too. Exit codes: 0 success, 1 usage error (an unknown CASE
// lists the cases), 2 scene-file error or a scene too large for the machine (nothing written), 3
// output-folder error, 4 run failure, 6 numerical failure. The cases: docs/validation.md.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <sph/scene/builder.hpp>
#include <sph/scene/run.hpp>

#include "common/command_line.hpp"
#include "convergence/dp_list.hpp"
#include "validate/validate_case.hpp"

namespace validate {
Case granular_collapse_case();
Case zech_dambreak_case();
Case flume_case2_case();
Case pipeline_scour_case();
Case rough_channel_case();
std::vector<Case> all_cases() {
  return {granular_collapse_case(), zech_dambreak_case(), flume_case2_case(), pipeline_scour_case(),
          rough_channel_case()};
}
}  // namespace validate

int main(int argc, char** argv) {
  const auto cases = validate::all_cases();
  std::string case_list;
  for (const auto& c : cases) case_list += fmt::format("\n  {:<18} {}", c.name, c.description);

  CLI::App app{
      "libsph: run a validation case, write its data and plots, print measured vs "
      "reference"};
  namespace ec = sph::exit_code;
  app.footer(
      "cases:" + case_list + "\n\n" +
      sph::exit_code_footer({ec::done, ec::usage, ec::scene, ec::output, ec::run, ec::numerical}));
  validate::Options opt;
  std::string name;
  app.add_option("case", name, "validation case (listed below)")->required();
  app.add_option("--output,-o", opt.output, "folder for the data, plots and run folders")
      ->required();
  std::vector<double> dxs, dps;
  convergence::add_dp_option(app, dxs,
                             "particle spacing [m] (default: the case's); flume_case2: a "
                             "ladder, comma-separated, at least 3 (implies --convergence)",
                             "--dx");
  app.add_option("--end-time", opt.end_time, "shorter physical end time [s], for quick runs")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", opt.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--set", opt.sets,
                 "override a scene key of every run, e.g. --set numerics.delta=0.05 (repeatable)");
  app.add_option("--config,--scene,-c", opt.scene, "scene file (default: configs/CASE.toml)");
  app.add_flag("--convergence", opt.convergence,
               "flume_case2: run dp = 3, 2 and 1.5 mm (or --dx LIST) and plot the trap mass "
               "against dp, with the observed order and GCI");
  convergence::add_dp_option(
      app, dps,
      "flume_case2: the ladder of --convergence [m], as --dx LIST, e.g. 0.01,0.007071,0.005 "
      "(implies --convergence)",
      "--dp");
  app.add_flag("--overwrite", opt.overwrite, "write into a non-empty output folder");
  app.add_flag("--quiet,-q", opt.quiet, "no progress lines");
  sph::add_version_flag(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(app, e, "validate");
  }
  opt.command_line = sph::joined_command_line(argc, argv);

  const validate::Case* c = nullptr;
  for (const auto& x : cases)
    if (x.name == name) c = &x;
  if (!c) {
    fmt::print(stderr, "validate: error: unknown case '{}'; the cases are:{}\n", name, case_list);
    return sph::exit_code::usage;
  }
  // --dx: one spacing, or the ladder of --convergence (--dp, the old spelling of the ladder).
  if (!dps.empty() && !dxs.empty()) {
    fmt::print(stderr, "validate: error: --dp is the old spelling of --dx: give one of them\n");
    return sph::exit_code::usage;
  }
  if (!dps.empty()) dxs = dps;
  if (!dps.empty() || dxs.size() > 1) opt.convergence = true;
  if (opt.convergence && std::string(c->name) != "flume_case2") {
    fmt::print(stderr,
               "validate: error: --convergence and a --dx ladder apply only to "
               "flume_case2\n");
    return sph::exit_code::usage;
  }
  if (opt.convergence && !dxs.empty()) {
    try {
      convergence::check_ladder(dxs);
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr,
                 "validate: error: --dx: {} (--convergence runs 3, 2 and 1.5 mm, or the "
                 "ladder --dx LIST)\n",
                 e.what());
      return sph::exit_code::usage;
    }
    for (double v : dxs) opt.ladder.push_back(v);
  } else if (!dxs.empty()) {
    opt.dx = dxs.front();
  }

  std::vector<validate::Scene> scenes;
  try {
    scenes = c->scenes(opt);
    // A scene too large for this machine is a scene error, before the output folder exists.
    for (const validate::Scene& s : scenes) sph::check_scene_fits(s.cfg);
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "validate: error: {}\n", e.what());
    return sph::exit_code::scene;
  }
  try {
    sph::prepare_output_dir(opt.output, opt.overwrite);
  } catch (const std::exception& e) {
    fmt::print(stderr, "validate: error: {}\n", e.what());
    return sph::exit_code::output;
  }
  const auto log = sph::start_run_log(opt.output, false, "validate");  // DIR/run.log: the case
  if (!log) return sph::exit_code::output;
  try {
    if (!opt.quiet) fmt::print(stderr, "validate: {} -> {}\n", c->name, opt.output);
    c->run(opt, scenes);
  } catch (const sph::NumericalFailure& e) {
    fmt::print(stderr, "validate: error: {}\n", e.what());
    return sph::exit_code::numerical;
  } catch (const std::exception& e) {
    fmt::print(stderr, "validate: error: {}\n", e.what());
    return sph::exit_code::run;
  }
  return 0;
}
