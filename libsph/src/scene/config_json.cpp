// The resolved scene as JSON (SceneConfig::resolved_json, run.json's "config").
#include "config_json.hpp"

#include <sstream>
#include <string>

namespace sph {

nlohmann::ordered_json config_json(const toml::node& n,
                                   const std::vector<PhaseConfig>* phase_order) {
  using Json = nlohmann::ordered_json;
  if (const auto* t = n.as_table()) {
    Json out = Json::object();
    for (auto&& [k, v] : *t) {
      if (phase_order && k.str() == "phases" && v.is_table()) {
        // The phases object in file order (= phase index) rather than sorted by name.
        Json phases = Json::object();
        for (const PhaseConfig& phase : *phase_order)
          phases[phase.name] = config_json(*v.as_table()->get(phase.name));
        out[std::string(k.str())] = std::move(phases);
      } else {
        out[std::string(k.str())] = config_json(v);
      }
    }
    return out;
  }
  if (const auto* a = n.as_array()) {
    Json out = Json::array();
    for (const toml::node& e : *a) out.push_back(config_json(e));
    return out;
  }
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) return f->get();  // finite after validation
  if (const auto* b = n.as_boolean()) return b->get();
  // Dates and times cannot pass validation; written as TOML text for completeness.
  std::ostringstream os;
  n.visit([&](auto&& v) {
    if constexpr (toml::is_date<decltype(v)> || toml::is_time<decltype(v)> ||
                  toml::is_date_time<decltype(v)>)
      os << v;
  });
  return os.str();
}

std::string config_json_text(const toml::node& n, const std::vector<PhaseConfig>* phase_order) {
  return config_json(n, phase_order).dump(2);
}

}  // namespace sph
