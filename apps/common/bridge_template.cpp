// The [bridge] scene template (bridge_template.hpp): its keys, and the tables it generates.
#include "bridge_template.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sph/diag/shallow_water_dam_break.hpp>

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

TemplateKey text(const char* name, const char* def, const char* meaning, const char* allowed) {
  TemplateKey k;
  k.name = name;
  k.meaning = meaning;
  k.doc_allowed = allowed;
  k.is_string = true;
  k.default_string = def;
  return k;
}
TemplateKey phase(const char* name, const char* def, const char* meaning) {
  return text(name, def, meaning, "a phase");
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
  b.near_field = v.number("near_field");
  b.inflow = v.string("inflow");
  if (v.dx) b.bed_thickness = std::max(1.0, std::round(b.bed_thickness / *v.dx)) * *v.dx;
  return b;
}

}  // namespace

std::string deck_thickness_warning(const BridgeConfig& b, Real dx, Real support) {
  if (b.deck_thickness + dx >= support) return {};
  return fmt::format(
      "bridge.deck_thickness = {} m is thinner than the kernel support ({:.3g} m) less dx: the "
      "water above and below the deck interacts through it; use dx <= {:.3g} m (h_over_dx as "
      "now) or a thicker deck",
      b.deck_thickness, support, b.deck_thickness / (support / dx - 1));
}

namespace {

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
  const bool near = b.near_field > 0;
  if (near && !(b.x_start() > b.x_reservoir() && b.x_start() < b.x_gate()))
    throw TemplateError(
        "near_field",
        fmt::format("bridge.near_field = {} m is out of range: the inflow must lie in the "
                    "reservoir, more than bridge.gate_to_deck = {} m and less than gate_to_deck "
                    "+ reservoir_length = {} m upstream of the deck",
                    b.near_field, b.gate_to_deck, b.gate_to_deck + b.reservoir_length));
  // The domain leaves room for the tank walls: 2h covered, up to 3 h_over_dx layers of dx. The
  // near field's domain starts at its inflow.
  const Real margin = 0.5 * (b.reservoir_height + b.bed_thickness);
  std::string s = fmt::format("[domain]\nmin = {}\nmax = {}\n",
                              point(near ? x0 : x0 - margin, -b.bed_thickness - margin),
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
  const std::string deck = fmt::format("[[walls]]\nshape = \"rectangle\"\nmin = {}\nmax = {}\n",
                                       point(0.0, b.opening_height),
                                       point(b.deck_length, b.opening_height + b.deck_thickness));
  if (!near) {
    s += fmt::format("[[walls]]\nshape = \"tank\"\nmin = {}\nmax = {}\nopen_top = true\n",
                     point(x0, -b.bed_thickness), point(x1, top));
    return s + deck;
  }
  // Near field: a floor and an end wall as the tank's (walls[0], walls[2]; the deck stays
  // walls[1]), and a block of wall under the inflow's buffer that holds the bed at x0 and runs
  // on under the buffer as far as the reader allows (its layers and 2h).
  const Real dx = v.dx.value_or(0.04), two_h = 2 * (v.h_over_dx.value_or(1.3) * dx);
  const int layers = static_cast<int>(std::ceil(two_h / dx - 1e-9));
  const Real t = layers * dx, under = layers * dx + two_h;
  const auto rect = [&](Real xa, Real ya, Real xb, Real yb) {
    return fmt::format("[[walls]]\nshape = \"rectangle\"\nmin = {}\nmax = {}\n", point(xa, ya),
                       point(xb, yb));
  };
  s += rect(x0 - under, -b.bed_thickness - t, x1 + t, -b.bed_thickness) + deck;
  s += rect(x1, -b.bed_thickness, x1 + t, top);
  s += rect(x0 - under, -b.bed_thickness, x0, 0.0);
  s += fmt::format(
      "[[open_boundaries]]\ntype = \"inflow\"\nside = \"x_min\"\nfrom = 0.0\nto = {}\n"
      "layers = {}\nphase = \"{}\"\n",
      num(top), layers, b.water_phase);
  if (b.inflow != "stoker")
    return s + fmt::format("velocity = \"table\"\ndepth = \"table\"\ntable = \"{}\"\n", b.inflow);
  std::string depth = "depth = [", velocity = "velocity = [";
  for (const SectionRow& r : stoker_section(b, x0, 120.0)) {
    depth += fmt::format("[{}, {}], ", num(r.t), num(r.depth));
    velocity += fmt::format("[{}, {}], ", num(r.t), num(std::max(r.velocity, 0.0)));
  }
  return s + depth + "]\n" + velocity + "]\n";
}

}  // namespace

std::vector<SectionRow> stoker_section(const BridgeConfig& b, Real x, Real t_end) {
  const sph::ShallowWaterDamBreak dam(b.reservoir_height, b.tailwater_depth, 9.81, b.x_gate());
  std::vector<SectionRow> rows;
  const auto add = [&](Real t) {
    if (t > 0) {
      const auto s = dam.at(x, t);
      rows.push_back({t, s.depth, s.velocity});
    } else {  // still water either side of the gate
      rows.push_back({t, x < b.x_gate() ? b.reservoir_height : b.tailwater_depth, 0.0});
    }
  };
  // The first change reaches x with the rarefaction's head (upstream of the gate) or the bore.
  const Real first = x < b.x_gate() ? (b.x_gate() - x) / std::sqrt(9.81 * b.reservoir_height)
                                    : (x - b.x_gate()) / dam.shock_speed();
  add(0);
  for (Real t = std::max(first, 1e-3); t < t_end; t *= 1.02) add(t);
  add(t_end);
  return rows;
}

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
       length("freeboard", 0.5, 100, "tank walls above the reservoir surface"),
       length("near_field", 0.0, 1000,
              "near field: the inflow lies this far upstream of the deck, in the reservoir; 0 = "
              "the whole flume",
              true, "0, or (gate_to_deck, gate_to_deck + reservoir_length)"),
       text("inflow", "stoker",
            "near field: the inflow's history, \"stoker\" (the 1D dam break with tailwater) "
            "or a CSV file of time_s, depth_m, velocity_m_per_s relative to the scene file "
            "(bridge_scour --record-section)",
            "`\"stoker\"` or a CSV file")},
      {"domain", "blocks", "walls", "gates", "open_boundaries"},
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

void add_deck_probes(SceneConfig& cfg, const BridgeConfig& b, Real interval) {
  const Real L = b.deck_length, hb = b.opening_height, th = b.deck_thickness;
  const auto add = [&](const char* name, Vec2 from, Vec2 to, Real spacing) {
    for (const auto& pr : cfg.probes)
      if (pr.name == name) return;  // the scene's own probe of that name
    ProbeConfig pr;
    pr.name = name;
    pr.start = from;
    pr.end = to;
    pr.count = std::max(2, static_cast<int>(std::lround((to - from).norm() / spacing)) + 1);
    pr.interval = interval;
    cfg.probes.push_back(pr);
  };
  add("deck_underside", Vec2(0, hb), Vec2(L, hb), 0.1);  // every 10 cm along the opening's top
  add("deck_front", Vec2(0, hb), Vec2(0, hb + th), 0.05);
}

SceneConfig load_app_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_config(path, overrides, app_templates());
}

}  // namespace sph::apps
