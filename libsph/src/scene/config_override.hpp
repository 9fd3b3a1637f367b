#pragma once
// --set overrides (config_override.cpp).
#include <toml++/toml.h>

#include <string>

namespace sph::config_detail {

/// Applies one "dotted.path[index]=value" override (value in TOML syntax, or a bare word taken
/// as a string) to `root`; creates missing tables. Throws ConfigError with file "--set".
void apply_override(toml::table& root, const std::string& text);

}  // namespace sph::config_detail
