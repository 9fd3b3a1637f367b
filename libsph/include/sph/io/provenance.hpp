#pragma once
/// Where and with what a run was made, for run.json: the host, the start time, the CPU and the
/// build of the library (compiler, build type, compile flags, SPH_NATIVE). docs/config.md, "The
/// run folder", lists the keys.
#include <sph/io/text_output.hpp>
#include <string>

namespace sph::io {

/// The machine's host name (gethostname), "unknown" if it has none.
std::string host_name();
/// The CPU's "model name" line of /proc/cpuinfo, "unknown" where there is none.
std::string cpu_model();
/// The time now as ISO 8601 UTC, to the second: "2025-03-01T14:05:09Z".
std::string utc_timestamp();

/// How the library was built (from CMake, sph_build_info.h).
struct BuildInfo {
  const char* compiler;    ///< CMAKE_CXX_COMPILER_ID and version, e.g. "GNU 12.2.0"
  const char* build_type;  ///< CMAKE_BUILD_TYPE, e.g. "Release"
  /// CMAKE_CXX_FLAGS, CMAKE_CXX_FLAGS_<TYPE> and the library's compile options, space-separated
  const char* flags;
  bool native;  ///< SPH_NATIVE: compiled for the build machine's CPU (-march=native)
};
BuildInfo build_info() noexcept;

/// Sets run.json's provenance keys in `j`: host, start_time_utc (now), cpu_model, compiler,
/// build_type, build_flags and build_native.
void set_provenance(JsonObject& j);

}  // namespace sph::io
