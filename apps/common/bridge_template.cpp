// The [bridge] scene template (bridge_template.hpp): its keys, and the tables it generates.
#include "bridge_template.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sph::apps {

namespace {

TemplateKey length(const char* name, Real def, Real hi, const char* meaning,
                   bool zero_allowed = false, const char* doc_allowed = "") {
  TemplateKey k;
  k.name = name;
  k.meaning = meaning;
  k.doc_allowed = doc_allowed;
  k.default_number = def;
  k.lo = 0;
  k.lo_open = !zero_allowed;
  k.hi = hi;
  k.unit = "m";
  return k;
}

TemplateKey phase(const char* name, const char* def, const char* meaning) {
  TemplateKey k;
  k.name = name;
  k.meaning = meaning;
  k.doc_allowed = "a phase";
  k.is_string = true;
  k.default_string = def;
  return k;
}

/// The values with the bed rounded to whole layers of dx, so that its top lies exactly at y = 0
/// under the water blocks (a lattice fills whole rows of dx from the floor up: 0.5 m at
/// dx = 4 cm would leave a 2 cm gap under the water).
BridgeConfig resolve(const TemplateValues& v) {
  BridgeConfig b;
  b.enabled = true;
  b.water_phase = v.string("water_phase");
  b.sediment_phase = v.string("sediment_phase");
  b.reservoir_height = v.number("reservoir_height");
  b.reservoir_length = v.number("reservoir_length");
  b.bed_thickness = v.number("bed_thickness");
  b.tailwater_depth = v.number("tailwater_depth");
  b.deck_length = v.number("deck_length");
  b.opening_height = v.number("opening_height");
  b.deck_thickness = v.number("deck_thickness");
  b.gate_to_deck = v.number("gate_to_deck");
  b.downstream_length = v.number("downstream_length");
  b.freeboard = v.number("freeboard");
  if (v.dx) b.bed_thickness = std::max(1.0, std::round(b.bed_thickness / *v.dx)) * *v.dx;
  return b;
}

/// A TOML float that reads back to the same double (shortest round trip, always a float).
std::string num(Real x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}
std::string point(Real x, Real y) { return fmt::format("[{}, {}]", num(x), num(y)); }

std::string block(const std::string& phase, Real x0, Real y0, Real x1, Real y1) {
  return fmt::format("[[blocks]]\nphase = \"{}\"\nmin = {}\nmax = {}\n", phase, point(x0, y0),
                     point(x1, y1));
}

std::string expand(const TemplateValues& v) {
  const BridgeConfig b = resolve(v);
  if (b.tailwater_depth >= b.reservoir_height)
    throw TemplateError("tailwater_depth",
                        fmt::format("bridge.tailwater_depth = {} m is out of range: must be < "
                                    "bridge.reservoir_height = {} m (a dam break needs a higher "
                                    "reservoir)",
                                    b.tailwater_depth, b.reservoir_height));
  const Real x0 = b.x_start(), x1 = b.x_end();
  const Real top = b.reservoir_height + b.freeboard;
  if (b.opening_height + b.deck_thickness > top)
    throw TemplateError(
        "deck_thickness",
        fmt::format("the deck top at bridge.opening_height + bridge.deck_thickness = {} m is "
                    "above the tank top (reservoir_height + freeboard = {} m)",
                    b.opening_height + b.deck_thickness, top));
  // The domain leaves room for the tank walls: 2h covered, up to 3 h_over_dx layers of dx.
  const Real margin = 0.5 * (b.reservoir_height + b.bed_thickness);
  std::string s =
      fmt::format("[domain]\nmin = {}\nmax = {}\n", point(x0 - margin, -b.bed_thickness - margin),
                  point(x1 + margin, top + margin));
  s += block(b.sediment_phase, x0, -b.bed_thickness, x1, 0.0);
  s += block(b.water_phase, x0, 0.0, b.x_gate(), b.reservoir_height);
  // Tailwater from the gate to the end, except the deck itself when it dips into it.
  if (b.tailwater_depth > 0) {
    if (b.opening_height >= b.tailwater_depth) {
      s += block(b.water_phase, b.x_gate(), 0.0, x1, b.tailwater_depth);
    } else {
      s += block(b.water_phase, b.x_gate(), 0.0, x1, b.opening_height);
      const Real above = std::min(b.tailwater_depth, b.opening_height + b.deck_thickness);
      s += block(b.water_phase, b.x_gate(), b.opening_height, 0.0, b.tailwater_depth);
      s += block(b.water_phase, b.deck_length, b.opening_height, x1, b.tailwater_depth);
      if (above < b.tailwater_depth)
        s += block(b.water_phase, 0.0, above, b.deck_length, b.tailwater_depth);
    }
  }
  s += fmt::format("[[walls]]\nshape = \"tank\"\nmin = {}\nmax = {}\nopen_top = true\n",
                   point(x0, -b.bed_thickness), point(x1, top));
  s += fmt::format("[[walls]]\nshape = \"rectangle\"\nmin = {}\nmax = {}\n",
                   point(0.0, b.opening_height),
                   point(b.deck_length, b.opening_height + b.deck_thickness));
  return s;
}

}  // namespace

const SceneTemplate& bridge_template() {
  static const SceneTemplate t{
      "bridge",
      {phase("water_phase", "water", "reservoir and tailwater"),
       phase("sediment_phase", "sand", "the bed"),
       length("reservoir_height", 1.5, 100, "Hw: reservoir surface above the initial bed"),
       length("reservoir_length", 20.0, 1000, "Bw"),
       length("bed_thickness", 0.5, 100,
              "sediment layer thickness, rounded to whole layers of dx (0.52 m at dx = 4 cm) so "
              "that the bed top is exactly y = 0"),
       length("tailwater_depth", 0.25, 100, "still water over the bed downstream of the reservoir",
              true, "[0, reservoir_height)"),
       length("deck_length", 3.0, 1000, "L, along the flow"),
       length("opening_height", 0.5, 100, "hb: deck underside above the initial bed"),
       length("deck_thickness", 0.3, 100, "not given by the paper", false,
              "(0, 100], deck top below the tank top"),
       length("gate_to_deck", 4.0, 1000,
              "reservoir end to the deck's upstream edge; not given by the paper"),
       length("downstream_length", 4.5, 1000,
              "deck's downstream edge to the end wall; not given by the paper"),
       length("freeboard", 0.5, 100, "tank walls above the reservoir surface")},
      {"domain", "blocks", "walls", "gates"},
      "the bridge template",
      expand};
  return t;
}

const std::vector<SceneTemplate>& app_templates() {
  static const std::vector<SceneTemplate> all{bridge_template()};
  return all;
}

BridgeConfig bridge_config(const SceneConfig& cfg) {
  const auto it = cfg.templates.find("bridge");
  return it == cfg.templates.end() ? BridgeConfig{} : resolve(it->second);
}

SceneConfig load_app_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_config(path, overrides, app_templates());
}

}  // namespace sph::apps
