// Scene-file parser: TOML (toml++) -> validated SceneConfig. See docs/config.md for the schema.
//
// Flow: parse the text -> apply the --set overrides to the TOML table -> walk the schema table by
// table (unknown keys first, then types, ranges and method names), writing every default back into
// the table -> cross-checks between tables -> resolved_json from the completed table.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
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
#include "config_text.hpp"

namespace sph {
namespace {

using config_text::closest;
using config_text::describe;
using config_text::num;

constexpr std::string_view kSetSource = "--set";  ///< the file name of override errors
constexpr Real kTol = 1e-9;                       ///< [m] geometric tolerance

// ---------------------------------------------------------------------------------------------
// Small text helpers

std::string quoted_list(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k)
    s += (k ? ", \"" : "\"") + std::string(names[k]) + "\"";
  return s;
}

std::string vec(const Vec2& v) { return fmt::format("[{}, {}]", v.x(), v.y()); }
std::string with_unit(const std::string& value, std::string_view unit) {
  return unit.empty() ? value : value + " " + std::string(unit);
}

// ---------------------------------------------------------------------------------------------
// Ranges of numbers, with the wording of their error messages

struct Bound {
  Real value;
  bool inclusive;
  std::string note;  ///< e.g. "(the smallest domain extent)"
};

struct Range {
  std::optional<Bound> lo, hi;

  /// False for NaN whenever there is a bound.
  bool contains(Real v) const {
    if (lo && !(lo->inclusive ? v >= lo->value : v > lo->value)) return false;
    if (hi && !(hi->inclusive ? v <= hi->value : v < hi->value)) return false;
    return true;
  }
  /// "> 0 m and < 1 m (the smallest domain extent)"
  std::string describe(std::string_view unit) const {
    auto part = [&](const Bound& b, const char* strict, const char* incl) {
      std::string s =
          std::string(b.inclusive ? incl : strict) + " " + with_unit(num(b.value), unit);
      return b.note.empty() ? s : s + " " + b.note;
    };
    if (lo && hi) return part(*lo, ">", ">=") + " and " + part(*hi, "<", "<=");
    if (lo) return part(*lo, ">", ">=");
    if (hi) return part(*hi, "<", "<=");
    return "finite";
  }
};

Range any_value() { return {}; }
Range above(Real lo, std::string note = {}) { return {Bound{lo, false, std::move(note)}, {}}; }
Range at_least(Real lo) { return {Bound{lo, true, {}}, {}}; }
Range closed(Real lo, Real hi) { return {Bound{lo, true, {}}, Bound{hi, true, {}}}; }
Range left_open(Real lo, Real hi) { return {Bound{lo, false, {}}, Bound{hi, true, {}}}; }

// ---------------------------------------------------------------------------------------------
// Error locations

class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}

  /// File and line of a source region: nodes from overrides report "--set" without a line,
  /// nodes the parser did not create (defaults, created tables) report the scene without a line.
  std::pair<std::string, int> where(const toml::source_region& r) const {
    if (r.path && *r.path == kSetSource) return {std::string(kSetSource), 0};
    return {source_, static_cast<int>(r.begin.line)};
  }

  [[noreturn]] void fail(const toml::node* n, const std::string& key,
                         const std::string& msg) const {
    auto [file, line] = n ? where(n->source()) : std::pair<std::string, int>{source_, 0};
    throw ConfigError(file, key, msg, line);
  }

 private:
  std::string source_;
};

// ---------------------------------------------------------------------------------------------
// The keys of every table of the schema (docs/config.md describes them)

struct SchemaTable {
  std::string_view id;     ///< "" (top level), "domain", ..., "phases" (a [phases.NAME] table)
  std::string_view label;  ///< how hints name it
  std::vector<std::string_view> keys;
};

const std::vector<SchemaTable>& schema() {
  static const std::vector<SchemaTable> tables = {
      {"",
       "the top level",
       {"title", "domain", "time", "gravity", "discretisation", "numerics", "phases", "blocks",
        "walls", "gates", "output", "checkpoint", "checks", "diagnostics", "neighbors", "bridge"}},
      {"bridge",
       "[bridge]",
       {"water_phase", "sediment_phase", "reservoir_height", "reservoir_length", "bed_thickness",
        "tailwater_depth", "deck_length", "opening_height", "deck_thickness", "gate_to_deck",
        "downstream_length", "freeboard"}},
      {"domain", "[domain]", {"min", "max", "periodic_x"}},
      {"time",
       "[time]",
       {"start", "end", "output_interval", "timeseries_interval", "progress_interval"}},
      {"gravity", "[gravity]", {"g"}},
      {"discretisation", "[discretisation]", {"dx", "h_over_dx", "kernel", "evolving_h"}},
      {"numerics",
       "[numerics]",
       {"integrator", "time_step", "dt", "cfl", "force_factor", "viscous_factor",
        "density_diffusion", "delta", "artificial_viscosity", "viscosity_operator", "boundary",
        "viscous_integration", "viscous_tolerance", "viscous_max_iterations",
        "viscous_picard_updates"}},
      {"phases",
       "[phases.NAME]",
       {"rho0", "c0", "dynamic_viscosity", "rheology", "power_index", "papanastasiou_m",
        "viscosity_cap", "yield_criterion", "yield_stress", "friction_angle", "cohesion",
        "dp_matching", "effective_pressure_floor", "porosity", "suspension_viscosity",
        "suspension_fraction", "carreau_time", "viscosity_infinite"}},
      {"blocks", "[[blocks]]", {"phase", "min", "max", "velocity", "hydrostatic"}},
      {"walls", "[[walls]]", {"shape", "min", "max", "layers", "open_top", "velocity"}},
      {"gates", "[[gates]]", {"min", "max", "remove_time"}},
      {"output", "[output]", {"snapshots"}},
      {"checkpoint", "[checkpoint]", {"interval", "wall_interval", "keep"}},
      {"checks",
       "[checks]",
       {"density_min", "density_max", "dt_min", "wall_tolerance", "outside",
        "max_removed_fraction"}},
      {"diagnostics", "[diagnostics]", {"front", "front_bin"}},
      {"neighbors", "[neighbors]", {"cells_per_support", "sort_interval"}},
  };
  return tables;
}

const SchemaTable& schema_table(std::string_view id) {
  for (const auto& t : schema())
    if (t.id == id) return t;
  throw std::logic_error("libsph: no schema table '" + std::string(id) + "'");
}

// ---------------------------------------------------------------------------------------------
// One TOML table of the schema: checks unknown keys on construction, then reads typed values,
// inserting the default of every absent optional key into the table.

class Table {
 public:
  /// `path`: dotted path of the table ("" for the top level, "blocks[0]"); `label`: how messages
  /// name it ("[discretisation]", "[[blocks]] entry blocks[0]").
  Table(const Context& ctx, toml::table& t, std::string path, std::string label,
        std::string_view schema_id)
      : ctx_(ctx),
        t_(t),
        path_(std::move(path)),
        label_(std::move(label)),
        schema_(schema_table(schema_id)) {
    check_unknown_keys();
  }

  std::string key_path(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }

  /// Fails at key k (at its node if present, else at the table).
  [[noreturn]] void fail(std::string_view k, const std::string& msg) const {
    const toml::node* n = t_.get(k);
    ctx_.fail(n ? n : &t_, key_path(k), msg);
  }
  [[noreturn]] void fail_table(const std::string& msg) const { ctx_.fail(&t_, path_, msg); }

  [[noreturn]] void missing(std::string_view k, const std::string& what) const {
    ctx_.fail(&t_, key_path(k),
              fmt::format("required key '{}' is missing from {}; expected {}", k, label_, what));
  }

  [[noreturn]] void wrong_type(std::string_view k, const toml::node& n,
                               const std::string& what) const {
    ctx_.fail(&n, key_path(k), fmt::format("wrong type: expected {}, got {}", what, describe(n)));
  }

  /// A number (integers accepted) in `range`, with `unit` for messages; std::nullopt def =
  /// required.
  Real real(std::string_view k, std::optional<Real> def, const Range& range,
            std::string_view unit) {
    const std::string what = fmt::format("a number{}{}", unit.empty() ? "" : " in ", unit) +
                             (range.lo || range.hi ? " that must be " + range.describe(unit) : "");
    const toml::node* n = t_.get(k);
    if (!n) {
      if (!def) missing(k, what);
      t_.insert_or_assign(std::string(k), *def);
      return *def;
    }
    Real v = 0;
    if (auto* i = n->as_integer())
      v = static_cast<Real>(i->get());
    else if (auto* f = n->as_floating_point())
      v = f->get();
    else
      wrong_type(k, *n, what);
    if (!std::isfinite(v))
      fail(k, fmt::format("{} = {} is not a finite number", key_path(k), num(v)));
    if (!range.contains(v))
      fail(k, fmt::format("{} = {} is out of range: must be {}", key_path(k),
                          with_unit(num(v), unit), range.describe(unit)));
    return v;
  }

  /// An array of exactly two finite numbers [x, y].
  Vec2 vec2(std::string_view k, std::optional<Vec2> def, std::string_view unit) {
    const std::string what =
        fmt::format("an array of exactly 2 numbers [x, y]{}{}", unit.empty() ? "" : " in ", unit);
    const toml::node* n = t_.get(k);
    if (!n) {
      if (!def) missing(k, what);
      t_.insert_or_assign(std::string(k), toml::array{def->x(), def->y()});
      return *def;
    }
    const toml::array* a = n->as_array();
    if (!a) wrong_type(k, *n, what);
    if (a->size() != 2)
      fail(k, fmt::format("{} must be {}, got {} element{}", key_path(k), what, a->size(),
                          a->size() == 1 ? "" : "s"));
    Vec2 v;
    for (std::size_t c = 0; c < 2; ++c) {
      const toml::node& e = *a->get(c);
      if (auto* i = e.as_integer())
        v[static_cast<Eigen::Index>(c)] = static_cast<Real>(i->get());
      else if (auto* f = e.as_floating_point())
        v[static_cast<Eigen::Index>(c)] = f->get();
      else
        ctx_.fail(&e, key_path(k),
                  fmt::format("wrong type: component {} must be a number, got {} ({} must be {})",
                              c, describe(e), key_path(k), what));
      if (!std::isfinite(v[static_cast<Eigen::Index>(c)]))
        fail(k, fmt::format("{} = {} has a component that is not a finite number", key_path(k),
                            vec(v)));
    }
    return v;
  }

  bool boolean(std::string_view k, bool def) {
    const toml::node* n = t_.get(k);
    if (!n) {
      t_.insert_or_assign(std::string(k), def);
      return def;
    }
    if (auto* b = n->as_boolean()) return b->get();
    wrong_type(k, *n, "a boolean (true or false)");
  }

  int integer(std::string_view k, int def, int lo, int hi, std::string_view note) {
    const std::string what = fmt::format("an integer that must be >= {} and <= {}", lo, hi);
    const toml::node* n = t_.get(k);
    if (!n) {
      t_.insert_or_assign(std::string(k), static_cast<std::int64_t>(def));
      return def;
    }
    auto* i = n->as_integer();
    if (!i) wrong_type(k, *n, what);
    const std::int64_t v = i->get();
    if (v < lo || v > hi)
      fail(k, fmt::format("{} = {} is out of range: must be >= {} and <= {}{}", key_path(k), v, lo,
                          hi, note));
    return static_cast<int>(v);
  }

  /// A string; std::nullopt def = required.
  std::string string(std::string_view k, std::optional<std::string> def) {
    const toml::node* n = t_.get(k);
    if (!n) {
      if (!def) missing(k, "a string");
      t_.insert_or_assign(std::string(k), *def);
      return *def;
    }
    if (auto* s = n->as_string()) return s->get();
    wrong_type(k, *n, "a string");
  }

  /// A string that must be one of `allowed`; the first allowed name is the default.
  std::string choice(std::string_view k, const std::vector<std::string_view>& allowed) {
    const std::string what = "one of " + quoted_list(allowed);
    const toml::node* n = t_.get(k);
    if (!n) {
      t_.insert_or_assign(std::string(k), std::string(allowed.front()));
      return std::string(allowed.front());
    }
    auto* s = n->as_string();
    if (!s) wrong_type(k, *n, "a string, " + what);
    const std::string& v = s->get();
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
    std::string msg = fmt::format("{} = \"{}\" is not {}", key_path(k), v, what);
    if (auto c = closest(v, allowed)) msg += fmt::format("; did you mean \"{}\"?", *c);
    fail(k, msg);
  }

 private:
  void check_unknown_keys() const {
    const auto& known = schema_.keys;
    for (auto&& [key, value] : t_) {
      const std::string_view k = key.str();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string msg = fmt::format("unknown key '{}' {}", k,
                                    path_.empty() ? "at the top level" : "in " + label_);
      if (auto c = closest(k, known)) {
        msg += fmt::format("; did you mean '{}'?", *c);
      } else {
        msg += "; allowed keys are ";
        for (std::size_t j = 0; j < known.size(); ++j)
          msg += (j ? ", '" : "'") + std::string(known[j]) + "'";
      }
      // A key of another table put in the wrong one (e.g. kernel in [numerics]): say where it goes.
      std::string elsewhere;
      for (const auto& other : schema())
        if (other.id != schema_.id && !other.id.empty() &&
            std::find(other.keys.begin(), other.keys.end(), k) != other.keys.end())
          elsewhere += (elsewhere.empty() ? "" : ", ") + std::string(other.label);
      if (!elsewhere.empty()) msg += fmt::format(" ('{}' is a key of {})", k, elsewhere);
      // The key's own position if the parser saw it, else its value's (overrides: "--set").
      const toml::source_region& r =
          key.source().begin.line > 0 || key.source().path ? key.source() : value.source();
      auto [file, line] = ctx_.where(r);
      throw ConfigError(file, key_path(k), msg, line);
    }
  }

  const Context& ctx_;
  toml::table& t_;
  std::string path_, label_;
  const SchemaTable& schema_;
};

/// The sub-table `key` of `parent`, created empty if absent; fails if it is not a table.
toml::table& sub_table(const Context& ctx, toml::table& parent, const std::string& parent_path,
                       std::string_view key) {
  const std::string path =
      parent_path.empty() ? std::string(key) : parent_path + "." + std::string(key);
  toml::node* n = parent.get(key);
  if (!n) return *parent.insert_or_assign(std::string(key), toml::table{}).first->second.as_table();
  if (auto* t = n->as_table()) return *t;
  ctx.fail(n, path, fmt::format("wrong type: expected a table [{}], got {}", path, describe(*n)));
}

/// The array of tables `key` ([[key]]) of the top level, created empty if absent.
toml::array& table_array(const Context& ctx, toml::table& root, std::string_view key) {
  toml::node* n = root.get(key);
  if (!n) return *root.insert_or_assign(std::string(key), toml::array{}).first->second.as_array();
  auto* a = n->as_array();
  if (!a)
    ctx.fail(
        n, std::string(key),
        fmt::format("wrong type: expected an array of tables [[{}]], got {}", key, describe(*n)));
  for (std::size_t k = 0; k < a->size(); ++k)
    if (!a->get(k)->is_table())
      ctx.fail(a->get(k), fmt::format("{}[{}]", key, k),
               fmt::format("wrong type: each [[{}]] entry must be a table, got {}", key,
                           describe(*a->get(k))));
  return *a;
}

// ---------------------------------------------------------------------------------------------
// Overrides: "path=value" applied to the parsed table

struct PathSegment {
  std::string key;
  std::vector<std::size_t> indices;
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

bool is_bare_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

[[noreturn]] void override_error(const std::string& key, const std::string& msg) {
  throw ConfigError(std::string(kSetSource), key, msg);
}

std::vector<PathSegment> parse_override_path(const std::string& path, const std::string& text) {
  std::vector<PathSegment> segs;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) {
    override_error(path, fmt::format("malformed override '{}': {}; expected path=value, e.g. "
                                     "time.end=0.5 or blocks[0].max=[1.0, 2.0]",
                                     text, why));
  };
  if (path.empty()) bad("the key path is empty");
  while (true) {
    PathSegment seg;
    while (i < path.size() && is_bare_key_char(path[i])) seg.key += path[i++];
    if (seg.key.empty()) bad(fmt::format("expected a key name at position {} of the path", i + 1));
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) bad("unclosed '['");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          !std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        bad(fmt::format("array index '[{}]' is not a small non-negative integer", digits));
      seg.indices.push_back(static_cast<std::size_t>(std::stoull(digits)));
      i = close + 1;
    }
    segs.push_back(std::move(seg));
    if (i == path.size()) break;
    if (path[i] != '.') bad(fmt::format("unexpected character '{}' in the path", path[i]));
    ++i;
  }
  return segs;
}

/// A bare word such as cubic_spline: taken as a string when it is not a TOML value.
bool is_bare_word(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == '+';
  });
}

/// A table parsed from "v = VALUE" with source "--set", so that its node reports "--set".
toml::table parse_override_value(const std::string& path, const std::string& value,
                                 const std::string& text) {
  if (value.empty())
    override_error(path, fmt::format("override '{}' has no value after '='", text));
  if (value.find('\n') == std::string::npos) {
    try {
      toml::table t = toml::parse(std::string_view("v = " + value), kSetSource);
      if (t.size() == 1 && t.get("v")) return t;
    } catch (const toml::parse_error& e) {
      if (!is_bare_word(value))
        override_error(path,
                       fmt::format("cannot parse the value of override '{}' as TOML: {} "
                                   "(strings with spaces need quotes, e.g. title=\"My case\")",
                                   text, e.description()));
    }
  }
  if (!is_bare_word(value))
    override_error(path,
                   fmt::format("cannot parse the value of override '{}' as one TOML value", text));
  // Build the string node through the parser too, so it carries the "--set" source.
  return toml::parse(std::string_view("v = \"" + value + "\""), kSetSource);
}

/// An empty table that reports "--set" as its source (for tables an override creates).
toml::table override_created_table() {
  toml::table t = toml::parse(std::string_view("[v]\n"), kSetSource);
  toml::table v = std::move(*t.get("v")->as_table());
  return v;
}

void apply_override(toml::table& root, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    override_error(
        "", fmt::format("override '{}' is not of the form path=value, e.g. time.end=0.5", text));
  const std::string path = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  const std::vector<PathSegment> segs = parse_override_path(path, text);
  toml::table parsed = parse_override_value(path, value, text);
  toml::node& new_value = *parsed.get("v");

  toml::node* cur = &root;
  std::string prefix;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const PathSegment& seg = segs[s];
    const bool last = s + 1 == segs.size();
    toml::table* tbl = cur->as_table();
    if (!tbl)
      override_error(path, fmt::format("cannot set '{}': '{}' is {}, not a table", path, prefix,
                                       describe(*cur)));
    prefix += (prefix.empty() ? "" : ".") + seg.key;
    if (last && seg.indices.empty()) {
      tbl->insert_or_assign(seg.key, std::move(new_value));
      return;
    }
    toml::node* child = tbl->get(seg.key);
    if (!child) {
      if (!seg.indices.empty())
        override_error(
            path, fmt::format("cannot set '{}': '{}' does not exist, so it cannot be indexed", path,
                              prefix));
      child = &tbl->insert_or_assign(seg.key, override_created_table()).first->second;
    }
    for (std::size_t j = 0; j < seg.indices.size(); ++j) {
      const std::size_t idx = seg.indices[j];
      toml::array* arr = child->as_array();
      if (!arr)
        override_error(path, fmt::format("cannot set '{}': '{}' is {}, not an array", path, prefix,
                                         describe(*child)));
      if (idx >= arr->size())
        override_error(path,
                       fmt::format("cannot set '{}': index [{}] is out of range, '{}' has {} "
                                   "element{}",
                                   path, idx, prefix, arr->size(), arr->size() == 1 ? "" : "s"));
      prefix += fmt::format("[{}]", idx);
      if (last && j + 1 == seg.indices.size()) {
        arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(idx), std::move(new_value));
        return;
      }
      child = arr->get(idx);
    }
    cur = child;
  }
}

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

void read_domain(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "domain"), "domain", "[domain]", "domain");
  cfg.domain.min = t.vec2("min", std::nullopt, "m");
  cfg.domain.max = t.vec2("max", std::nullopt, "m");
  if (!(cfg.domain.max.array() > cfg.domain.min.array()).all())
    t.fail(
        "max",
        fmt::format("domain.max = {} m is out of range: each component must be > domain.min = {} m",
                    vec(cfg.domain.max), vec(cfg.domain.min)));
  cfg.domain.periodic_x = t.boolean("periodic_x", false);
}

void read_time(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "time"), "time", "[time]", "time");
  auto& c = cfg.time;
  c.start = t.real("start", 0.0, any_value(), "s");
  c.end = t.real("end", std::nullopt, above(c.start, "(time.start)"), "s");
  c.output_interval = t.real("output_interval", 0.1, above(0), "s");
  c.timeseries_interval = t.real("timeseries_interval", 0.0, at_least(0), "s");
  c.progress_interval = t.real("progress_interval", 5.0, above(0), "s");
}

void read_gravity(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "gravity"), "gravity", "[gravity]", "gravity");
  cfg.gravity = t.vec2("g", Vec2(0, -9.81), "m/s^2");
  if (!(cfg.gravity.array().abs() <= 1000.0).all())
    t.fail("g", fmt::format("gravity.g = {} m/s^2 is out of range: each component must be >= -1000 "
                            "m/s^2 and <= 1000 m/s^2",
                            vec(cfg.gravity)));
}

void read_discretisation(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "discretisation"), "discretisation", "[discretisation]",
          "discretisation");
  auto& c = cfg.discretisation;
  const Real extent = (cfg.domain.max - cfg.domain.min).minCoeff();
  c.dx =
      t.real("dx", std::nullopt,
             Range{Bound{0, false, {}}, Bound{extent, false, "(the smallest domain extent)"}}, "m");
  c.h_over_dx = t.real("h_over_dx", 1.3, closed(0.9, 3.0), "");
  c.kernel = t.choice("kernel", {"cubic_spline", "wendland_c2"});
  c.evolving_h = t.boolean("evolving_h", false);
}

void read_numerics(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "numerics"), "numerics", "[numerics]", "numerics");
  auto& c = cfg.numerics;
  c.integrator = t.choice("integrator", {"symplectic"});
  c.time_step = t.choice("time_step", {"adaptive", "fixed"});
  c.dt = t.real("dt", 1e-5, left_open(0, 1), "s");
  c.cfl = t.real("cfl", 0.2, left_open(0, 1), "");
  c.force_factor = t.real("force_factor", 0.25, left_open(0, 1), "");
  c.viscous_factor = t.real("viscous_factor", 0.125, left_open(0, 0.5), "");
  c.density_diffusion = t.choice("density_diffusion", {"fourtakas", "molteni_colagrossi", "none"});
  c.delta = t.real("delta", 0.1, closed(0, 1), "");
  c.artificial_viscosity = t.real("artificial_viscosity", 0.0, closed(0, 10), "");
  c.viscosity_operator = t.choice("viscosity_operator", {"morris", "strain_rate"});
  c.boundary = t.choice("boundary", {"adami", "dynamic"});
  c.viscous_integration =
      t.choice("viscous_integration", {"explicit", "implicit", "implicit_excess"});
  if (c.implicit_viscosity() && c.viscosity_operator != "morris")
    t.fail("viscous_integration",
           "numerics.viscous_integration = \"" + c.viscous_integration +
               "\" needs numerics.viscosity_operator = \"morris\" (the implicit solve is the "
               "Morris operator), got \"" +
               c.viscosity_operator + "\"");
  c.viscous_tolerance =
      t.real("viscous_tolerance", 1e-6, Range{Bound{0, false, {}}, Bound{0.1, true, {}}}, "");
  c.viscous_max_iterations = t.integer("viscous_max_iterations", 500, 1, 100000, "");
  c.viscous_picard_updates = t.integer("viscous_picard_updates", 0, 0, 5, "");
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
    p.rho0 = t.real("rho0", 1000.0, left_open(0, 1e5), "kg/m^3");
    p.c0 = t.real("c0", std::nullopt, left_open(0, 1e5), "m/s");
    p.dynamic_viscosity = t.real("dynamic_viscosity", 1e-3, closed(0, 1e6), "Pa s");
    p.rheology = t.choice("rheology", {"newtonian", "hbp", "carreau"});
    const auto only_for = [&](const char* k, const char* rheologies) {
      if (const toml::node* n = tbl->get(k))
        ctx.fail(n, path + "." + k,
                 fmt::format("{}.{} applies only to rheology = {} (this phase is \"{}\")", path, k,
                             rheologies, p.rheology));
    };
    if (p.rheology == "hbp") {
      p.power_index = t.real("power_index", 1.0, closed(0.2, 2.0), "");
      p.papanastasiou_m = t.real("papanastasiou_m", 100.0, closed(0, 1e6), "s");
      p.viscosity_cap = t.real("viscosity_cap", std::nullopt, left_open(0, 1e9), "Pa s");
      p.yield_criterion = t.choice("yield_criterion", {"drucker_prager", "constant"});
      p.yield_stress = t.real("yield_stress", 0.0, closed(0, 1e7), "Pa");
      p.friction_angle = t.real("friction_angle", 30.0, closed(0, 60), "deg");
      p.cohesion = t.real("cohesion", 0.0, closed(0, 1e7), "Pa");
      p.dp_matching = t.choice("dp_matching", {"plane_strain", "compression_cone", "mohr_coulomb"});
      // Default: half a spacing in scenes with pore water, none in dry scenes (set below).
      p.effective_pressure_floor = t.real("effective_pressure_floor", -1.0, closed(0, 10), "dx");
      p.porosity = t.real("porosity", 0.4, closed(0, 0.9), "");
      p.suspension_viscosity = t.choice("suspension_viscosity", {"vand", "none"});
      p.suspension_fraction = t.real("suspension_fraction", 0.5, closed(0, 1), "");
    } else if (p.rheology == "carreau") {
      p.power_index = t.real("power_index", 0.5, closed(0.2, 1.0), "");
      p.carreau_time = t.real("carreau_time", 1.0, left_open(0, 1e6), "s");
      p.viscosity_infinite =
          t.real("viscosity_infinite", 0.0, closed(0, p.dynamic_viscosity), "Pa s");
      p.effective_pressure_floor = 0;  // no yield stress: p' enters only the p_eff output
    }
    // A key of another rheology is an error (power_index is hbp's and carreau's).
    static const char* const hbp_only[] = {"papanastasiou_m",    "viscosity_cap",
                                           "yield_criterion",    "yield_stress",
                                           "friction_angle",     "cohesion",
                                           "dp_matching",        "effective_pressure_floor",
                                           "porosity",           "suspension_viscosity",
                                           "suspension_fraction"};
    static const char* const carreau_only[] = {"carreau_time", "viscosity_infinite"};
    if (p.rheology != "hbp")
      for (const char* k : hbp_only) only_for(k, "\"hbp\"");
    if (p.rheology != "carreau")
      for (const char* k : carreau_only) only_for(k, "\"carreau\"");
    if (p.rheology == "newtonian") only_for("power_index", "\"hbp\" or \"carreau\"");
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
}

/// Checks that [lo, hi] of entry `t` is inside the domain (tolerance kTol).
void require_inside_domain(const Table& t, const SceneConfig& cfg, const Vec2& lo, const Vec2& hi) {
  if (!(lo.array() >= cfg.domain.min.array() - kTol).all())
    t.fail("min", fmt::format("{} = {} m is outside the domain: must be >= domain.min = {} m "
                              "(tolerance {} m)",
                              t.key_path("min"), vec(lo), vec(cfg.domain.min), kTol));
  if (!(hi.array() <= cfg.domain.max.array() + kTol).all())
    t.fail("max", fmt::format("{} = {} m is outside the domain: must be <= domain.max = {} m "
                              "(tolerance {} m)",
                              t.key_path("max"), vec(hi), vec(cfg.domain.max), kTol));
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
    b.phase = t.string("phase", std::nullopt);
    if (cfg.phase_index(b.phase) < 0)
      t.fail("phase",
             fmt::format("{}.phase = \"{}\" is not one of the phases defined in [phases]: {}", path,
                         b.phase, quoted_list(names)));
    b.min = t.vec2("min", std::nullopt, "m");
    b.max = t.vec2("max", std::nullopt, "m");
    require_max_above_min(t, b.min, b.max);
    require_inside_domain(t, cfg, b.min, b.max);
    b.velocity = t.vec2("velocity", Vec2(0, 0), "m/s");
    b.hydrostatic = t.boolean("hydrostatic", true);
    cfg.blocks.push_back(std::move(b));
  }
}

void read_walls(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  toml::array& arr = table_array(ctx, root, "walls");
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("walls[{}]", k);
    Table t(ctx, *arr.get(k)->as_table(), path, "[[walls]] entry " + path, "walls");
    WallConfig w;
    w.shape = t.choice("shape", {"tank", "rectangle"});
    w.min = t.vec2("min", std::nullopt, "m");
    w.max = t.vec2("max", std::nullopt, "m");
    require_max_above_min(t, w.min, w.max);
    w.layers = t.integer("layers", 0, 0, 20, " (0: enough layers to cover the kernel support 2h)");
    w.open_top = t.boolean("open_top", true);
    w.velocity = t.vec2("velocity", Vec2(0, 0), "m/s");
    if (w.shape == "rectangle") {
      require_inside_domain(t, cfg, w.min, w.max);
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
    g.min = t.vec2("min", std::nullopt, "m");
    g.max = t.vec2("max", std::nullopt, "m");
    require_max_above_min(t, g.min, g.max);
    require_inside_domain(t, cfg, g.min, g.max);
    g.remove_time = t.real("remove_time", 0.0, any_value(), "s");
    cfg.gates.push_back(g);
  }
}

/// [bridge]: the bridge-scour scene of the seed's section 4 as a template. Expands into
/// [domain], [[blocks]] and [[walls]] (refused alongside it) in the paper's coordinates: x = 0 at
/// the deck's upstream edge, y = 0 at the initial bed surface. docs/config.md, docs/bridge.md.
void expand_bridge(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  if (!root.contains("bridge")) return;
  for (const char* k : {"domain", "blocks", "walls", "gates"})
    if (const toml::node* n = root.get(k))
      ctx.fail(n, k,
               fmt::format("[{}] cannot be given together with [bridge]: the bridge template "
                           "generates the domain, blocks and walls (change them through the "
                           "bridge.* keys)",
                           k));
  Table t(ctx, sub_table(ctx, root, "", "bridge"), "bridge", "[bridge]", "bridge");
  BridgeConfig& b = cfg.bridge;
  b.enabled = true;
  b.water_phase = t.string("water_phase", std::string("water"));
  b.sediment_phase = t.string("sediment_phase", std::string("sand"));
  b.reservoir_height = t.real("reservoir_height", 1.5, left_open(0, 100), "m");
  b.reservoir_length = t.real("reservoir_length", 20.0, left_open(0, 1000), "m");
  b.bed_thickness = t.real("bed_thickness", 0.5, left_open(0, 100), "m");
  b.tailwater_depth = t.real("tailwater_depth", 0.25, closed(0, 100), "m");
  b.deck_length = t.real("deck_length", 3.0, left_open(0, 1000), "m");
  b.opening_height = t.real("opening_height", 0.5, left_open(0, 100), "m");
  b.deck_thickness = t.real("deck_thickness", 0.3, left_open(0, 100), "m");
  b.gate_to_deck = t.real("gate_to_deck", 4.0, left_open(0, 1000), "m");
  b.downstream_length = t.real("downstream_length", 4.5, left_open(0, 1000), "m");
  b.freeboard = t.real("freeboard", 0.5, left_open(0, 100), "m");
  if (b.tailwater_depth >= b.reservoir_height)
    t.fail("tailwater_depth",
           fmt::format("bridge.tailwater_depth = {} m is out of range: must be < "
                       "bridge.reservoir_height = {} m (a dam break needs a higher reservoir)",
                       b.tailwater_depth, b.reservoir_height));
  // The bed is a whole number of particle layers, so that its top lies exactly at y = 0 under
  // the water blocks (a lattice fills whole rows of dx from the floor up: 0.5 m at dx = 4 cm
  // would leave a 2 cm gap under the water). dx is validated later with [discretisation].
  if (const toml::node* n = root.at_path("discretisation.dx").node()) {
    const std::optional<double> dx = n->value<double>();
    if (dx && *dx > 0 && std::isfinite(*dx))
      b.bed_thickness = std::max(1.0, std::round(b.bed_thickness / *dx)) * *dx;
  }
  const Real x0 = b.x_start(), x1 = b.x_end();
  const Real top = b.reservoir_height + b.freeboard;
  if (b.opening_height + b.deck_thickness > top)
    t.fail("deck_thickness",
           fmt::format("the deck top at bridge.opening_height + bridge.deck_thickness = {} m is "
                       "above the tank top (reservoir_height + freeboard = {} m)",
                       b.opening_height + b.deck_thickness, top));
  // The domain leaves room for the tank walls: 2h covered, up to 3 h_over_dx layers of dx.
  const Real margin = 0.5 * (b.reservoir_height + b.bed_thickness);
  const auto arr = [](Real x, Real y) { return toml::array{x, y}; };
  root.insert_or_assign("domain", toml::table{{"min", arr(x0 - margin, -b.bed_thickness - margin)},
                                              {"max", arr(x1 + margin, top + margin)}});
  toml::array blocks;
  blocks.push_back(toml::table{
      {"phase", b.sediment_phase}, {"min", arr(x0, -b.bed_thickness)}, {"max", arr(x1, 0.0)}});
  blocks.push_back(toml::table{{"phase", b.water_phase},
                               {"min", arr(x0, 0.0)},
                               {"max", arr(b.x_gate(), b.reservoir_height)}});
  // Tailwater from the gate to the end, except the deck itself when it dips into it.
  if (b.tailwater_depth > 0) {
    if (b.opening_height >= b.tailwater_depth) {
      blocks.push_back(toml::table{{"phase", b.water_phase},
                                   {"min", arr(b.x_gate(), 0.0)},
                                   {"max", arr(x1, b.tailwater_depth)}});
    } else {
      blocks.push_back(toml::table{{"phase", b.water_phase},
                                   {"min", arr(b.x_gate(), 0.0)},
                                   {"max", arr(x1, b.opening_height)}});
      const Real above = std::min(b.tailwater_depth, b.opening_height + b.deck_thickness);
      for (const auto& [lo, hi] : {std::pair{b.x_gate(), 0.0}, std::pair{b.deck_length, x1}})
        blocks.push_back(toml::table{{"phase", b.water_phase},
                                     {"min", arr(lo, b.opening_height)},
                                     {"max", arr(hi, b.tailwater_depth)}});
      if (above < b.tailwater_depth)
        blocks.push_back(toml::table{{"phase", b.water_phase},
                                     {"min", arr(0.0, above)},
                                     {"max", arr(b.deck_length, b.tailwater_depth)}});
    }
  }
  root.insert_or_assign("blocks", std::move(blocks));
  toml::array walls;
  walls.push_back(toml::table{{"shape", "tank"},
                              {"min", arr(x0, -b.bed_thickness)},
                              {"max", arr(x1, top)},
                              {"open_top", true}});
  walls.push_back(toml::table{{"shape", "rectangle"},
                              {"min", arr(0.0, b.opening_height)},
                              {"max", arr(b.deck_length, b.opening_height + b.deck_thickness)}});
  root.insert_or_assign("walls", std::move(walls));
}

void read_output(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "output"), "output", "[output]", "output");
  cfg.output.snapshots = t.boolean("snapshots", true);
}

void read_checkpoint(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "checkpoint"), "checkpoint", "[checkpoint]", "checkpoint");
  auto& c = cfg.checkpoint;
  c.interval = t.real("interval", 0.0, at_least(0), "s");
  c.wall_interval = t.real("wall_interval", 1800.0, at_least(0), "s");
  c.keep = t.integer("keep", 2, 1, 1000, "");
}

void read_checks(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "checks"), "checks", "[checks]", "checks");
  auto& c = cfg.checks;
  c.density_min = t.real("density_min", 0.5, left_open(0, 1), "rho0");
  c.density_max = t.real("density_max", 2.0, closed(1, 100), "rho0");
  c.dt_min = t.real("dt_min", 1e-9, at_least(0), "s");
  c.wall_tolerance = t.real("wall_tolerance", 0.01, left_open(0, 100), "dx");
  c.outside = t.choice("outside", {"stop", "remove"});
  c.max_removed_fraction = t.real("max_removed_fraction", 0.01, closed(0, 1), "-");
}

void read_diagnostics(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "diagnostics"), "diagnostics", "[diagnostics]",
          "diagnostics");
  cfg.diagnostics.front = t.boolean("front", false);
  cfg.diagnostics.front_bin = t.real("front_bin", 2.0, closed(1, 10), "dx");
}

void read_neighbors(const Context& ctx, toml::table& root, SceneConfig& cfg) {
  Table t(ctx, sub_table(ctx, root, "", "neighbors"), "neighbors", "[neighbors]", "neighbors");
  cfg.neighbors.cells_per_support = t.integer(
      "cells_per_support", 1, 1, 3, " (cells of support / k: 1 gives a 3x3 stencil, 2 a 5x5)");
  cfg.neighbors.sort_interval =
      t.integer("sort_interval", 1, 1, 1000, " (steps between Morton re-sorts)");
}

/// No block may overlap a wall rectangle or a tank's wall band.
void check_block_wall_overlaps(const Context& ctx, toml::table& root, const SceneConfig& cfg) {
  const toml::array& blocks = *root.get("blocks")->as_array();
  for (std::size_t b = 0; b < cfg.blocks.size(); ++b) {
    const Box blk{cfg.blocks[b].min, cfg.blocks[b].max};
    for (std::size_t w = 0; w < cfg.walls.size(); ++w) {
      const WallConfig& wall = cfg.walls[w];
      std::vector<std::pair<std::string, Box>> parts;
      if (wall.shape == "rectangle")
        parts.push_back({"rectangle", {wall.min, wall.max}});
      else
        parts = tank_bands(wall, tank_thickness(wall, cfg, nullptr), cfg.domain.periodic_x);
      for (const auto& [what, region] : parts) {
        if (!overlaps(blk, region)) continue;
        const std::string where = wall.shape == "rectangle"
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

SceneConfig build(toml::table& root, const std::string& source,
                  const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) apply_override(root, o);

  const Context ctx(source);
  SceneConfig cfg;
  cfg.source = source;
  Table top(ctx, root, "", "the top level", "");
  cfg.title = top.string("title", std::string());
  expand_bridge(ctx, root, cfg);
  read_domain(ctx, root, cfg);
  read_time(ctx, root, cfg);
  read_gravity(ctx, root, cfg);
  read_discretisation(ctx, root, cfg);
  read_numerics(ctx, root, cfg);
  read_phases(ctx, root, cfg);
  read_blocks(ctx, root, cfg);
  read_walls(ctx, root, cfg);
  read_gates(ctx, root, cfg);
  read_output(ctx, root, cfg);
  read_checkpoint(ctx, root, cfg);
  read_checks(ctx, root, cfg);
  read_diagnostics(ctx, root, cfg);
  read_neighbors(ctx, root, cfg);
  check_block_wall_overlaps(ctx, root, cfg);

  cfg.resolved_json.clear();
  write_config_json(root, 0, cfg.resolved_json, &cfg.phases);
  cfg.resolved_json += "\n";
  toml::table physics = root;
  physics.erase("checkpoint");
  if (auto* time = physics.get_as<toml::table>("time")) {
    time->erase("end");
    time->erase("progress_interval");
  }
  write_config_json(physics, 0, cfg.physics_json, &cfg.phases);
  return cfg;
}

}  // namespace

SceneConfig parse_scene_config(std::string_view text, const std::string& source,
                               const std::vector<std::string>& overrides) {
  toml::table root = config_text::parse_toml(text, source);
  return build(root, source, overrides);
}

SceneConfig load_scene_config(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene_config(config_text::read_text_file(path, "scene file"), path, overrides);
}

}  // namespace sph
