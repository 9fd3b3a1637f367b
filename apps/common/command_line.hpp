#pragma once
/// What the apps share on the command line: their exit codes, the report of a bad command line
/// and run.json's command line.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <string>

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
}  // namespace exit_code

/// The end of a failed CLI11 parse: --help and --version print and return 0; anything else is one
/// line on stderr, "NAME: error: WHAT (see NAME --help)", and returns `usage`.
inline int parse_failure(const CLI::App& app, const CLI::ParseError& e, const char* name,
                         int usage = exit_code::usage) {
  if (e.get_exit_code() == 0) return app.exit(e);
  fmt::print(stderr, "{0}: error: {1} (see {0} --help)\n", name, e.what());
  return usage;
}

}  // namespace sph
