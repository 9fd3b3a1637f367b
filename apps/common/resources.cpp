// The apps' resource folder (resources.hpp): installed share/libsph, else the build's source tree.
#include "resources.hpp"

#include <system_error>

#include "sph_resources_build.hpp"

namespace sph::apps {

namespace {

namespace fs = std::filesystem;

/// The folder of the running executable, symbolic links resolved (Linux: /proc/self/exe).
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return fs::current_path(ec);
  return exe.parent_path();
}

fs::path find_resource_dir() {
  const fs::path bin = executable_dir();
  const fs::path installed = (bin / ".." / "share" / "libsph").lexically_normal();
  std::error_code ec;
  if (fs::is_directory(installed / "configs", ec)) return installed;
  const fs::path source = (bin / kSourceFromBin).lexically_normal();
  if (fs::is_directory(source / "configs", ec)) return source;
  return installed;
}

}  // namespace

const fs::path& resource_dir() {
  static const fs::path dir = find_resource_dir();
  return dir;
}

std::string resource_path(const std::string& relative) {
  return (resource_dir() / relative).string();
}

}  // namespace sph::apps
