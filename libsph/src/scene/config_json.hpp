#pragma once
/// The resolved scene table as JSON (private to the scene reader): keys in table order, [phases]
/// in the file's order, doubles in their shortest exact form.
#include <toml++/toml.h>

#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph {

/// Appends the JSON of `n` to `out`, indented by `indent`; at the top level `phase_order` (if
/// given) orders [phases] as the file did.
void write_config_json(const toml::node& n, int indent, std::string& out,
                       const std::vector<PhaseConfig>* phase_order = nullptr);

}  // namespace sph
