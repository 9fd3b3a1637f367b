#pragma once
/// Where the apps find their configs, plotting scripts and reference data, found from the running
/// executable rather than from a path fixed at compile time, so that an installed app works from
/// any folder and a moved install prefix still works.
#include <filesystem>
#include <string>

namespace sph::apps {

/// The folder that holds `configs/`, `scripts/` and `tests/data/`:
/// - `<exe_dir>/../share/libsph` when it exists (the app is installed: `cmake --install`);
/// - else the source tree the app was built from, found by the path from the build's `bin/` to
///   the source that CMake computed (resources_build.hpp.in), so a build tree works in place;
/// - else `<exe_dir>/../share/libsph` all the same, so that errors name the installed place.
/// Read once, at the first call; never throws (no /proc/self/exe: the current folder is used).
const std::filesystem::path& resource_dir();

/// resource_dir() / `relative` as a string, e.g. resource_path("configs/bridge_scour.toml").
std::string resource_path(const std::string& relative);

}  // namespace sph::apps
