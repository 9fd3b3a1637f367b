#pragma once
/// What the apps share on the command line: their exit codes and the --help footer that lists
/// them, --version, the --dx shorthand, the report of a bad command line and run.json's command
/// line. README "Command line" describes the dialect.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <memory>
#include <sph/io/console_log.hpp>
#include <sph/io/text_output.hpp>
#include <string>
#include <vector>

namespace sph {

/// The command line as one string, arguments separated by spaces (run.json's `command_line`).
inline std::string joined_command_line(int argc, const char* const* argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) s += (k ? " " : "") + std::string(argv[k]);
  return s;
}

/// The exit codes of sph_run (and the other apps where they apply); README "Running a scene".
namespace exit_code {
inline constexpr int done = 0;       ///< the run reached time.end
inline constexpr int usage = 1;      ///< bad command line
inline constexpr int scene = 2;      ///< scene-file error (nothing written)
inline constexpr int output = 3;     ///< output-folder error (nothing written)
inline constexpr int run = 4;        ///< run failure (I/O, bad checkpoint)
inline constexpr int stopped = 5;    ///< stopped early (signal, --max-steps): checkpoint written
inline constexpr int numerical = 6;  ///< numerical failure: failed_state.h5 written

/// What each code means, for --help.
inline const char* meaning(int code) {
  switch (code) {
    case done:
      return "done";
    case usage:
      return "bad command line";
    case scene:
      return "scene- (or sweep-) file error, nothing written";
    case output:
      return "output-folder error, nothing written";
    case run:
      return "run failure (I/O, bad checkpoint, a failed case)";
    case stopped:
      return "stopped early (signal, --max-steps): checkpoint written, --resume";
    case numerical:
      return "numerical failure: failed_state.h5 written";
    default:
      return "?";
  }
}
}  // namespace exit_code

/// The end of --help: the exit codes `codes` of the app (default: all), one a line, with their
/// meaning.
inline std::string exit_code_footer(const std::vector<int>& codes = {
                                        exit_code::done, exit_code::usage, exit_code::scene,
                                        exit_code::output, exit_code::run, exit_code::stopped,
                                        exit_code::numerical}) {
  std::string s = "Exit codes:";
  for (int c : codes) s += fmt::format("\n  {}  {}", c, exit_code::meaning(c));
  return s;
}

/// --version on `app`: the library's version and the git hash of the build.
inline void add_version_flag(CLI::App& app) {
  app.set_version_flag("--version",
                       std::string(sph::io::version()) + " (" + sph::io::git_hash() + ")");
}

/// --dx on `app`: the particle spacing [m], a shorthand for --set discretisation.dx=DX (added to
/// the overrides by add_dx_override).
inline CLI::Option* add_dx_shorthand(CLI::App& app, double& dx) {
  return app.add_option("--dx", dx, "particle spacing [m], short for --set discretisation.dx=DX")
      ->check(CLI::PositiveNumber);
}
/// Appends discretisation.dx=DX to `sets` if --dx was given (dx > 0).
inline void add_dx_override(std::vector<std::string>& sets, double dx) {
  if (dx > 0) sets.push_back(fmt::format("discretisation.dx={}", dx));
}

/// Starts the copy of the console into the run folder's run.log (appended to with `append`, a
/// resumed run). On failure prints "NAME: error: WHAT" and returns null (exit code `output`).
inline std::unique_ptr<sph::io::ConsoleLog> start_run_log(const std::string& dir, bool append,
                                                          const char* name) {
  try {
    return std::make_unique<sph::io::ConsoleLog>(dir + "/run.log", append);
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", name, e.what());
    return nullptr;
  }
}

/// The end of a failed CLI11 parse: --help and --version print and return 0; anything else is one
/// line on stderr, "NAME: error: WHAT (see NAME --help)", and returns `usage`.
inline int parse_failure(const CLI::App& app, const CLI::ParseError& e, const char* name,
                         int usage = exit_code::usage) {
  if (e.get_exit_code() == 0) return app.exit(e);
  fmt::print(stderr, "{0}: error: {1} (see {0} --help)\n", name, e.what());
  return usage;
}

}  // namespace sph
