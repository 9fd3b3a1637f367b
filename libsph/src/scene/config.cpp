// Scene-file parser: TOML (toml++) -> validated SceneConfig. See docs/config.md for the schema.
//
// Flow: parse the text -> apply the --set overrides to the TOML table -> walk the schema table by
// table (unknown keys first, then types, ranges and method names), writing every default back into
// the table -> cross-checks between tables -> resolved_json from the completed table.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sph/scene/builder.hpp>
#include <sph/scene/config.hpp>
#include <sstream>
#include <utility>

#include "config_json.hpp"
#include "config_open_boundaries.hpp"
#include "config_override.hpp"
#include "config_table.hpp"
#include "config_text.hpp"
#include "schema.hpp"

namespace sph {
namespace {

using namespace config_detail;
using config_text::closest;
using config_text::describe;
using config_text::num;

// ---------------------------------------------------------------------------------------------
// Geometry

struct Box {
  Vec2 lo, hi;
};

bool overlaps(const Box& a, const Box& b) {
  return std::min(a.hi.x(), b.hi.x()) - std::max(a.lo.x(), b.lo.x()) > kTol &&
         std::min(a.hi.y(), b.hi.y()) - std::max(a.lo.y(), b.lo.y()) > kTol;
}
/// A computed box, rounded to 10 significant digits (no 0.04000000000000001 in messages).
std::string box(const Box& b) {
  return fmt::format("[{:.10g}, {:.10g}]..[{:.10g}, {:.10g}]", b.lo.x(), b.lo.y(), b.hi.x(),
                     b.hi.y());
}

/// Rectangles of a tank's wall band of thickness t (names: "floor", "left wall", ...).
std::vector<std::pair<std::string, Box>> tank_bands(const WallConfig& w, Real t, bool periodic_x) {
  const Real tx = periodic_x ? 0.0 : t;
  const Real top = w.open_top ? w.max.y() : w.max.y() + t;
  std::vector<std::pair<std::string, Box>> bands;
  bands.push_back(
      {"floor", {Vec2(w.min.x() - tx, w.min.y() - t), Vec2(w.max.x() + tx, w.min.y())}});
  if (!periodic_x) {
    bands.push_back({"left wall", {Vec2(w.min.x() - t, w.min.y() - t), Vec2(w.min.x(), top)}});
    bands.push_back({"right wall", {Vec2(w.max.x(), w.min.y() - t), Vec2(w.max.x() + t, top)}});
  }
  if (!w.open_top)
    bands.push_back(
        {"lid", {Vec2(w.min.x() - tx, w.max.y()), Vec2(w.max.x() + tx, w.max.y() + t)}});
  return bands;
}

/// Tank wall thickness [m]: layers * dx, or enough layers to cover the kernel support 2h.
Real tank_thickness(const WallConfig& w, const SceneConfig& cfg, int* layers_out) {
  const Real dx = cfg.discretisation.dx;
  const int layers = tank_layers(cfg, w);  // the same count the builder uses
  if (layers_out) *layers_out = layers;
  return layers * dx;
}

// ---------------------------------------------------------------------------------------------
// The schema, table by table

/// A table of the schema read through the key table into `section`.
void read_table(const Context& ctx, toml::table& root, SceneConfig& cfg, std::string_view id,
                void* section) {
  const std::string name(id);
  Table t(ctx, sub_table(ctx, root, "", id), name, "[" + name + "]", id);
  read_keys(t, id, section, cfg);
}

void read_domain(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "domain"), "domain", "[domain]", "domain");
  read_keys(t, "domain", &cfg.domain, cfg);
  if (!(cfg.domain.max.array() > cfg.domain.min.array()).all())
    t.fail(
        "max",
        fmt::format("domain.max = {} m is out of range: each component must be > domain.min = {} m",
                    vec(cfg.domain.max), vec(cfg.domain.min)));
}

void read_gravity(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "gravity"), "gravity", "[gravity]", "gravity");
  read_keys(t, "gravity", &cfg, cfg);
  if (!(cfg.gravity.array().abs() <= 1000.0).all())
    t.fail("g", fmt::format("gravity.g = {} m/s^2 is out of range: each component must be >= -1000 "
                            "m/s^2 and <= 1000 m/s^2",
                            vec(cfg.gravity)));
}

void read_numerics(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "numerics"), "numerics", "[numerics]", "numerics");
  auto& c = cfg.numerics;
  read_keys(t, "numerics", &c, cfg);
  if (c.implicit_viscosity() && c.viscosity_operator != ViscosityOperator::morris)
    t.fail("viscous_integration",
           fmt::format("numerics.viscous_integration = \"{}\" needs numerics.viscosity_operator = "
                       "\"morris\" (the implicit solve is the Morris operator), got \"{}\"",
                       to_string(c.viscous_integration), to_string(c.viscosity_operator)));
  if (c.bed_shear == BedShear::wall_function && c.viscosity_operator != ViscosityOperator::morris)
    t.fail("bed_shear",
           fmt::format("numerics.bed_shear = \"wall_function\" needs numerics.viscosity_operator "
                       "= \"morris\" (the wall function replaces the Morris pair viscosity "
                       "between water and bed), got \"{}\"",
                       to_string(c.viscosity_operator)));
}

void read_phases(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::table& phases = sub_table(ctx, root, "", "phases");
  // toml++ orders a table's keys alphabetically: restore the order of appearance in the file.
  // Phases an override created have no source position and come last.
  struct Entry {
    std::string name;
    toml::node* node;
    std::pair<std::uint32_t, std::uint32_t> pos;
  };
  std::vector<Entry> entries;
  for (auto&& [key, value] : phases) {
    const auto& b = value.source().begin;
    const bool has_pos = b.line > 0 && !(value.source().path && *value.source().path == kSetSource);
    constexpr auto last = std::numeric_limits<std::uint32_t>::max();
    entries.push_back({std::string(key.str()), &value,
                       has_pos ? std::pair{b.line, b.column} : std::pair{last, last}});
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.pos < b.pos; });
  if (entries.empty())
    ctx.fail(&phases, "phases",
             "at least one phase is required: add a table [phases.NAME] with at least c0, e.g. "
             "[phases.water] with c0 = 20");
  for (const Entry& e : entries) {
    const std::string path = "phases." + e.name;
    toml::table* tbl = e.node->as_table();
    if (!tbl)
      ctx.fail(e.node, path,
               fmt::format("wrong type: every key of [phases] names a phase and must be a table "
                           "[phases.{}], got {}",
                           e.name, describe(*e.node)));
    Table t(ctx, *tbl, path, "[" + path + "]", "phases");
    PhaseConfig p;
    p.name = e.name;
    read_keys(t, "phases", &p, cfg);
    if (p.rheology != "newtonian") read_keys(t, "phases", &p, cfg, p.rheology);
    if (p.rheology == "carreau")
      p.effective_pressure_floor = 0;  // no yield stress: p' enters only the p_eff output
    // A key of another rheology is an error.
    for (const KeySpec& k : keys()) {
      if (k.table != "phases" || k.rheology.empty() || k.rheology == p.rheology) continue;
      const toml::node* n = tbl->get(k.name);
      std::string owners;
      bool ours = false;
      for (const KeySpec& o : keys())
        if (o.table == "phases" && o.name == k.name) {
          ours |= o.rheology == p.rheology;
          owners += (owners.empty() ? "\"" : " or \"") + std::string(o.rheology) + "\"";
        }
      if (n && !ours)
        ctx.fail(n, path + "." + std::string(k.name),
                 fmt::format("{}.{} applies only to rheology = {} (this phase is \"{}\")", path,
                             k.name, owners, p.rheology));
    }
    cfg.phases.push_back(std::move(p));
  }
  bool water = false;
  for (const auto& ph : cfg.phases) water |= ph.rheology == "newtonian";
  for (auto& ph : cfg.phases)
    if (ph.effective_pressure_floor < 0) {
      ph.effective_pressure_floor = water ? 0.5 : 0.0;
      phases[ph.name].as_table()->insert_or_assign("effective_pressure_floor",
                                                   ph.effective_pressure_floor);
    }
  for (const auto& ph : cfg.phases)
    if (ph.erosion_threshold == "shields" && !water)
      ctx.fail(phases[ph.name].as_table()->get("erosion_threshold"),
               "phases." + ph.name + ".erosion_threshold",
               "\"shields\" needs water over the bed (a Newtonian phase fills the pores and "
               "shears the surface): this scene has none; use \"none\"");
}

/// Checks that [lo, hi] of entry `t` (its keys `lo_key`, `hi_key`) is inside the domain
/// (tolerance kTol), widened along x by `wide_lo` at x_min and `wide_hi` at x_max (walls under
/// open boundaries' buffers). A point: lo = hi, both keys its own.
void require_inside_domain(const Table& t, const SceneConfig& cfg, const Vec2& lo, const Vec2& hi,
                           Real wide_lo = 0, Real wide_hi = 0, std::string_view lo_key = "min",
                           std::string_view hi_key = "max") {
  const Vec2 dmin = cfg.domain.min - Vec2(wide_lo, 0), dmax = cfg.domain.max + Vec2(wide_hi, 0);
  const std::string note =
      wide_lo > 0 || wide_hi > 0
          ? fmt::format(
                ", the domain widened along x by {} m at x_min and {} m at x_max under "
                "the open boundaries' buffers",
                num(wide_lo), num(wide_hi))
          : "";
  if (!(lo.array() >= dmin.array() - kTol).all())
    t.fail(lo_key, fmt::format("{} = {} m is outside the domain: must be >= {} m (tolerance {} "
                               "m{})",
                               t.key_path(lo_key), vec(lo),
                               note.empty() ? "domain.min = " + vec(dmin) : vec(dmin), kTol, note));
  if (!(hi.array() <= dmax.array() + kTol).all())
    t.fail(hi_key, fmt::format("{} = {} m is outside the domain: must be <= {} m (tolerance {} "
                               "m{})",
                               t.key_path(hi_key), vec(hi),
                               note.empty() ? "domain.max = " + vec(dmax) : vec(dmax), kTol, note));
}

void require_max_above_min(const Table& t, const Vec2& lo, const Vec2& hi) {
  if (!(hi.array() > lo.array()).all())
    t.fail("max", fmt::format("{} = {} m is out of range: each component must be > {} = {} m",
                              t.key_path("max"), vec(hi), t.key_path("min"), vec(lo)));
}

void read_blocks(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::array& arr = table_array(ctx, root, "blocks");
  if (arr.empty())
    ctx.fail(arr.source().begin.line > 0 ? &arr : nullptr, "blocks",
             "at least one [[blocks]] entry is required (a rectangle of fluid: phase, min, max)");
  std::vector<std::string_view> names;
  for (const auto& p : cfg.phases) names.push_back(p.name);
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("blocks[{}]", k);
    Table t(ctx, *arr.get(k)->as_table(), path, "[[blocks]] entry " + path, "blocks");
    BlockConfig b;
    read_keys(t, "blocks", &b, cfg);
    if (cfg.phase_index(b.phase) < 0)
      t.fail("phase",
             fmt::format("{}.phase = \"{}\" is not one of the phases defined in [phases]: {}", path,
                         b.phase, quoted_list(names)));
    require_max_above_min(t, b.min, b.max);
    require_inside_domain(t, cfg, b.min, b.max);
    cfg.blocks.push_back(std::move(b));
  }
}

/// A circle wall: centre and radius given, the disc (radius, the wall surface) inside the domain.
void read_circle(const Table& t, const std::string& path, const SceneConfig& cfg,
                 const WallConfig& w, bool has_center, bool has_radius) {
  if (!has_center) t.missing("center", "an array of exactly 2 numbers [x, y] in m");
  if (!has_radius) t.missing("radius", "a number in m that must be > 0 m");
  const Vec2 r(w.radius, w.radius);
  const Vec2 lo = w.center - r, hi = w.center + r;
  const bool inside = (lo.array() >= cfg.domain.min.array() - kTol).all() &&
                      (hi.array() <= cfg.domain.max.array() + kTol).all();
  if (!inside)
    t.fail(
        "radius",
        fmt::format("the circle {} with center = {} m and radius = {} m spans {} m, which is not "
                    "inside the domain {} m (tolerance {} m): the radius must be <= {} m",
                    path, vec(w.center), num(w.radius), box({lo, hi}),
                    box({cfg.domain.min, cfg.domain.max}), kTol,
                    num(std::max(Real(0), std::min((w.center - cfg.domain.min).minCoeff(),
                                                   (cfg.domain.max - w.center).minCoeff())))));
}

void read_walls(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::array& arr = table_array(ctx, root, "walls");
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("walls[{}]", k);
    Table t(ctx, *arr.get(k)->as_table(), path, "[[walls]] entry " + path, "walls");
    WallConfig w;
    toml::table& entry = *arr.get(k)->as_table();
    const bool has_min = entry.contains("min"), has_max = entry.contains("max");
    const bool has_radius = entry.contains("radius"), has_center = entry.contains("center");
    read_keys(t, "walls", &w, cfg);
    if (w.roughness > 0 && cfg.numerics.boundary != BoundaryMethod::adami)
      t.fail("roughness",
             fmt::format("{}.roughness = {} m needs numerics.boundary = \"adami\" (the log-law "
                         "wall function reads the dummy particles' wall normals), got \"{}\"",
                         path, num(w.roughness), to_string(cfg.numerics.boundary)));
    // The resolved configuration keeps the keys of the shape only (its defaults written back).
    const bool circle = w.shape == WallShape::circle;
    // A key of the other shape would be ignored: say so instead of building a different wall.
    const std::array<std::pair<const char*, bool>, 2> other_keys =
        circle ? std::array{std::pair{"min", has_min}, std::pair{"max", has_max}}
               : std::array{std::pair{"center", has_center}, std::pair{"radius", has_radius}};
    for (const auto& [key, given] : other_keys)
      if (given)
        t.fail(key,
               fmt::format("{}.{} is not a key of a {} wall: {}", path, key, to_string(w.shape),
                           circle ? "a circle has center and radius"
                                  : "a tank or rectangle has min and max (center and "
                                    "radius belong to shape = \"circle\")"));
    entry.erase(circle ? "min" : "center");
    entry.erase(circle ? "max" : "radius");
    if (circle) {
      read_circle(t, path, cfg, w, has_center, has_radius);
      cfg.walls.push_back(std::move(w));
      continue;
    }
    if (!has_min) t.missing("min", "an array of exactly 2 numbers [x, y] in m");
    if (!has_max) t.missing("max", "an array of exactly 2 numbers [x, y] in m");
    require_max_above_min(t, w.min, w.max);
    if (w.shape == WallShape::rectangle) {
      // A bed or a lid may run on under the open boundaries' buffers, outside the domain.
      const auto [lo, hi] = wall_overhang(cfg);
      require_inside_domain(t, cfg, w.min, w.max, lo, hi);
    } else {
      int layers = 0;
      const Real th = tank_thickness(w, cfg, &layers);
      const bool px = cfg.domain.periodic_x;
      const Box outer{Vec2(w.min.x() - (px ? 0.0 : th), w.min.y() - th),
                      Vec2(w.max.x() + (px ? 0.0 : th), w.max.y() + (w.open_top ? 0.0 : th))};
      const bool inside = (outer.lo.array() >= cfg.domain.min.array() - kTol).all() &&
                          (outer.hi.array() <= cfg.domain.max.array() + kTol).all();
      if (!inside)
        t.fail_table(fmt::format(
            "the tank with its wall band (thickness {} layers x dx {} m = {:.10g} m{}{}) spans "
            "{} m, which is not inside the domain {} m (tolerance {} m); enlarge the domain or "
            "move the tank",
            layers, cfg.discretisation.dx, th, w.layers == 0 ? ", covering 2h" : "",
            px ? ", no side walls as x is periodic" : "", box(outer),
            box({cfg.domain.min, cfg.domain.max}), kTol));
    }
    cfg.walls.push_back(std::move(w));
  }
}

void read_gates(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::array& arr = table_array(ctx, root, "gates");
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("gates[{}]", k);
    Table t(ctx, *arr.get(k)->as_table(), path, "[[gates]] entry " + path, "gates");
    GateConfig g;
    read_keys(t, "gates", &g, cfg);
    require_max_above_min(t, g.min, g.max);
    require_inside_domain(t, cfg, g.min, g.max);
    cfg.gates.push_back(g);
  }
}

void read_probes(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::array& arr = table_array(ctx, root, "probes");
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("probes[{}]", k);
    Table t(ctx, *arr.get(k)->as_table(), path, "[[probes]] entry " + path, "probes");
    ProbeConfig pr;
    read_keys(t, "probes", &pr, cfg);
    if (pr.name.empty()) pr.name = fmt::format("probe_{}", k);
    const bool word = std::all_of(pr.name.begin(), pr.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!word)
      t.fail("name", fmt::format("{} = \"{}\" may hold only letters, digits, '_' and '-' (it "
                                 "names the probe in probes.csv)",
                                 t.key_path("name"), pr.name));
    for (const auto& other : cfg.probes)
      if (other.name == pr.name)
        t.fail("name", fmt::format("{} = \"{}\" is the name of an earlier probe: names must be "
                                   "unique",
                                   t.key_path("name"), pr.name));
    if (!pr.end.allFinite()) {
      if (pr.count > 1)
        t.fail("end", fmt::format("{} = {} points need a line: give {} (the last point)",
                                  t.key_path("count"), pr.count, t.key_path("end")));
      pr.end = pr.start;
    }
    require_inside_domain(t, cfg, pr.start, pr.start, 0, 0, "start", "start");
    require_inside_domain(t, cfg, pr.end, pr.end, 0, 0, "end", "end");
    cfg.probes.push_back(pr);
  }
}

/// A scene template's table (SceneTemplate): its keys validated into cfg.templates, then the
/// tables its expansion generates parsed into the root, in place of the file's own (refused).
void expand_template(const Context& ctx, toml::table& root, SceneConfig& cfg,
                     const SceneTemplate& tmpl) {
  if (!root.contains(tmpl.table)) return;
  for (const std::string& k : tmpl.generates)
    if (const toml::node* n = root.get(k))
      ctx.fail(n, k,
               fmt::format("[{}] cannot be given together with [{}]: {} generates it (change it "
                           "through the {}.* keys)",
                           k, tmpl.table, tmpl.what, tmpl.table));
  const std::string label = "[" + tmpl.table + "]";
  SchemaTable keys{tmpl.table, label, {}};
  for (const TemplateKey& k : tmpl.keys) keys.keys.push_back(k.name);
  Table t(ctx, sub_table(ctx, root, "", tmpl.table), tmpl.table, label, keys);
  TemplateValues& v = cfg.templates[tmpl.table];
  for (const TemplateKey& k : tmpl.keys) read_key(t, spec_of(k), &v, cfg);
  for (auto [key, value] :
       {std::pair{"discretisation.dx", &v.dx}, std::pair{"discretisation.h_over_dx", &v.h_over_dx}})
    if (const toml::node* n = root.at_path(key).node()) {
      const std::optional<double> x = n->value<double>();
      if (x && *x > 0 && std::isfinite(*x)) *value = *x;
    }
  std::string text;
  try {
    text = tmpl.expand(v);
  } catch (const TemplateError& e) {
    t.fail(e.key, e.what());
  }
  toml::table generated;
  try {
    generated = toml::parse(text, kGeneratedSource);
  } catch (const toml::parse_error& e) {
    throw std::logic_error(fmt::format("libsph: {} generated TOML that does not parse: {}",
                                       tmpl.what, e.description()));
  }
  for (auto&& [key, value] : generated) root.insert_or_assign(key.str(), std::move(value));
}

/// No block may overlap a wall rectangle or a tank's wall band (a circle cuts a hole into it).
void check_block_wall_overlaps(const Context& ctx, toml::table& root, const SceneConfig& cfg) {
  const toml::array& blocks = *root.get("blocks")->as_array();
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const Box blk{cfg.blocks[b].min, cfg.blocks[b].max};
    for (std::size_t w = 0; w < cfg.walls.size(); ++w) {
      const WallConfig& wall = cfg.walls[w];
      if (wall.shape == WallShape::circle) continue;  // it cuts a hole into the block
      std::vector<std::pair<std::string, Box>> parts;
      if (wall.shape == WallShape::rectangle)
        parts.push_back({"rectangle", {wall.min, wall.max}});
      else
        parts = tank_bands(wall, tank_thickness(wall, cfg, nullptr), cfg.domain.periodic_x);
      for (const auto& [what, region] : parts) {
        if (!overlaps(blk, region)) continue;
        const std::string where = wall.shape == WallShape::rectangle
                                      ? fmt::format("the wall rectangle {} m", box(region))
                                      : fmt::format("the tank's {} band {} m", what, box(region));
        ctx.fail(blocks.get(b), fmt::format("blocks[{}]", b),
                 fmt::format("blocks[{}] {} m overlaps walls[{}] ({}); fluid and wall particles "
                             "must not overlap (tolerance {} m)",
                             b, box(blk), w, where, kTol));
      }
    }
  }
}

/// A circle wall's rings fill the disc of its radius: no other wall's particles may lie in it.
void check_circle_wall_overlaps(const Context& ctx, toml::table& root, const SceneConfig& cfg) {
  for (std::size_t c = 0; c < cfg.walls.size(); ++c) {
    const WallConfig& circ = cfg.walls[c];
    if (circ.shape != WallShape::circle) continue;
    for (std::size_t w = 0; w < cfg.walls.size(); ++w) {
      if (w == c) continue;
      const WallConfig& other = cfg.walls[w];
      std::vector<std::pair<std::string, Box>> parts;
      Real reach = circ.radius;  // distance below which the other wall's particles are inside
      if (other.shape == WallShape::circle) {
        if (w < c) continue;  // each pair once
        parts.push_back({"circle", {other.center, other.center}});
        reach += other.radius;
      } else if (other.shape == WallShape::rectangle) {
        parts.push_back({"rectangle", {other.min, other.max}});
      } else {
        parts = tank_bands(other, tank_thickness(other, cfg, nullptr), cfg.domain.periodic_x);
      }
      for (const auto& [what, region] : parts) {
        const Vec2 nearest = circ.center.cwiseMax(region.lo).cwiseMin(region.hi);
        const Real gap = (circ.center - nearest).norm() - reach;
        if (gap >= -kTol) continue;
        ctx.fail(root.get("walls")->as_array()->get(c), fmt::format("walls[{}].radius", c),
                 fmt::format("the circle walls[{}] (center = {} m, radius = {} m) overlaps "
                             "walls[{}] ({} {} m) by {:.3g} m; wall particles must not overlap: "
                             "move the circle or shrink its radius",
                             c, vec(circ.center), num(circ.radius), w, what,
                             what == "circle" ? fmt::format("center = {}, radius = {}",
                                                            vec(other.center), num(other.radius))
                                              : box(region),
                             -gap));
      }
    }
  }
}

SceneConfig build(toml::table& root, const std::string& source,
                  const std::vector<std::string>& overrides,
                  const std::vector<SceneTemplate>& templates) {
  for (const std::string& o : overrides) apply_override(root, o);

  const Context ctx(source);
  SceneConfig cfg;
  cfg.source = source;
  SchemaTable top_keys = schema_table("");
  for (const SceneTemplate& tmpl : templates) top_keys.keys.push_back(tmpl.table);
  Table top(ctx, root, "", "the top level", top_keys);
  read_keys(top, "", &cfg, cfg);
  for (const SceneTemplate& tmpl : templates) expand_template(ctx, root, cfg, tmpl);
  read_domain(ctx, root, cfg);
  read_table(ctx, root, cfg, "time", &cfg.time);
  read_gravity(ctx, root, cfg);
  read_table(ctx, root, cfg, "discretisation", &cfg.discretisation);
  read_numerics(ctx, root, cfg);
  read_phases(ctx, root, cfg);
  read_blocks(ctx, root, cfg);
  read_open_boundaries(ctx, root, cfg);
  read_walls(ctx, root, cfg);
  read_gates(ctx, root, cfg);
  read_probes(ctx, root, cfg);
  read_table(ctx, root, cfg, "output", &cfg.output);
  read_table(ctx, root, cfg, "checkpoint", &cfg.checkpoint);
  read_table(ctx, root, cfg, "checks", &cfg.checks);
  read_table(ctx, root, cfg, "diagnostics", &cfg.diagnostics);
  read_table(ctx, root, cfg, "neighbors", &cfg.neighbors);
  check_block_wall_overlaps(ctx, root, cfg);
  check_circle_wall_overlaps(ctx, root, cfg);

  cfg.resolved_json = config_json_text(root, &cfg.phases) + "\n";
  toml::table physics = root;
  physics.erase("checkpoint");
  if (auto* time = physics.get_as<toml::table>("time")) {
    time->erase("end");
    time->erase("progress_interval");
  }
  cfg.physics_json = config_json_text(physics, &cfg.phases);
  return cfg;
}

}  // namespace

Real TemplateValues::number(std::string_view key) const {
  const auto it = numbers.find(key);
  if (it == numbers.end())
    throw std::out_of_range("TemplateValues: no number '" + std::string(key) + "'");
  return it->second;
}

const std::string& TemplateValues::string(std::string_view key) const {
  const auto it = strings.find(key);
  if (it == strings.end())
    throw std::out_of_range("TemplateValues: no string '" + std::string(key) + "'");
  return it->second;
}

SceneConfig parse_scene_config(std::string_view text, const std::string& source,
                               const std::vector<std::string>& overrides,
                               const std::vector<SceneTemplate>& templates) {
  toml::table root = config_text::parse_toml(text, source);
  return build(root, source, overrides, templates);
}

SceneConfig load_scene_config(const std::string& path, const std::vector<std::string>& overrides,
                              const std::vector<SceneTemplate>& templates) {
  return parse_scene_config(config_text::read_text_file(path, "scene file"), path, overrides,
                            templates);
}

}  // namespace sph
