#pragma once
/// What the apps share on the command line: their exit codes and run.json's command line.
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

}  // namespace sph
