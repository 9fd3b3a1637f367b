#pragma once
/// Errors a user can act on: bad scene files and bad command-line input.
#include <stdexcept>
#include <string>

namespace sph {

/// A scene-file or override error. what() is one line: "FILE:LINE: key 'KEY': MESSAGE".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, std::string message, int line = 0)
      : std::runtime_error(format(file, key, message, line)),
        file_(std::move(file)),
        key_(std::move(key)),
        line_(line) {}
  const std::string& file() const noexcept { return file_; }
  const std::string& key() const noexcept { return key_; }
  int line() const noexcept { return line_; }

 private:
  static std::string format(const std::string& file, const std::string& key,
                            const std::string& message, int line) {
    std::string s;
    s.reserve(file.size() + key.size() + message.size() + 24);
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append("key '").append(key).append("': ");
    s.append(message);
    return s;
  }
  std::string file_, key_;
  int line_;
};

}  // namespace sph
