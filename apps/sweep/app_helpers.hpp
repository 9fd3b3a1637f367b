#pragma once
/// Small pieces shared by the apps that run other apps (scour_sweep, convergence): the key of a
/// --set override, the message of a ConfigError without its place, elapsed time as [h:]mm:ss,
/// the folder of this executable, an integer environment variable.
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sph/core/error.hpp>
#include <string>

namespace sweep {

/// "time.end" of "time.end = 0.5" (the key, trimmed).
inline std::string override_path(const std::string& set) {
  std::string p = set.substr(0, set.find('='));
  p.erase(0, p.find_first_not_of(" \t"));
  p.erase(p.find_last_not_of(" \t") + 1);
  return p;
}

/// "MESSAGE" of a ConfigError's "FILE[:LINE]: [key 'KEY': ]MESSAGE".
inline std::string message_of(const sph::ConfigError& e) {
  const std::string w = e.what();
  std::string head = e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": ";
  if (!e.key().empty()) head += "key '" + e.key() + "': ";
  return w.rfind(head, 0) == 0 ? w.substr(head.size()) : w;
}

/// Elapsed seconds as "mm:ss", or "h:mm:ss" from an hour on.
inline std::string hms(double s) {
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{:02}:{:02}", t / 60, t % 60);
}

/// The folder holding this executable (build/bin/), "." if it cannot be told.
inline std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(".") : self.parent_path();
}

}  // namespace sweep
