#pragma once
/// The resolved scene table as JSON (private to the scene reader): keys in table order, [phases]
/// in the file's order, written by nlohmann-json (doubles in their shortest exact form).
#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph {

/// The JSON value of `n`; at the top level `phase_order` (if given) orders [phases] as the file
/// did rather than by name.
nlohmann::ordered_json config_json(const toml::node& n,
                                   const std::vector<PhaseConfig>* phase_order = nullptr);

/// config_json(n, phase_order) as text, indented by two spaces.
std::string config_json_text(const toml::node& n, const std::vector<PhaseConfig>* phase_order);

}  // namespace sph
