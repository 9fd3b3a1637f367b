// Sweep-file parser: TOML (toml++) -> validated SweepConfig (apps/sweep/sweep_config.hpp).
// The format is nine top-level keys; docs/bridge.md ("Sweeps") documents them.
#include "sweep_config.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "config_text.hpp"

namespace sph {
namespace {

namespace fs = std::filesystem;

/// The keys of a sweep file, in the order docs/bridge.md lists them.
constexpr std::string_view kKeys[] = {
    "title", "scene", "opening_heights", "sediment_densities", "inflows",
    "axes",  "set",   "ensemble",        "perturbation"};

/// The keys of the scene the sweep sets itself; a `set` entry may not change them (nor
/// bridge.inflow where the sweep has `inflows`).
constexpr std::string_view kAxisKeys[] = {"bridge.opening_height",
                                          "discretisation.perturbation_seed"};
constexpr std::string_view kInflowKey = "bridge.inflow";

std::string allowed_keys() {
  std::string s;
  for (std::size_t k = 0; k < std::size(kKeys); ++k)
    s += (k ? ", '" : "'") + std::string(kKeys[k]) + "'";
  return s;
}

using config_text::closest;
using config_text::describe;
using config_text::num;

/// A number written as a TOML float that reads back exactly (shortest round-trip digits).
std::string toml_float(Real v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s);

class Reader {
 public:
  Reader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& msg) {
    const int line = n ? static_cast<int>(n->source().begin.line) : 0;
    throw ConfigError(source_, key, msg, line);
  }

  void check_unknown_keys() {
    for (auto&& [k, v] : root_) {
      const std::string_view key = k.str();
      if (std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys)) continue;
      std::string msg = fmt::format("unknown key; a sweep file has the keys {}", allowed_keys());
      if (const auto best = closest(key, {std::begin(kKeys), std::end(kKeys)}))
        msg = fmt::format("unknown key (did you mean '{}'?); a sweep file has the keys {}", *best,
                          allowed_keys());
      if (v.is_table())
        msg += " (a sweep file has no tables: put the keys at the top, before any [table])";
      const int line = static_cast<int>(k.source().begin.line > 0 ? k.source().begin.line
                                                                  : v.source().begin.line);
      throw ConfigError(source_, std::string(key), msg, line);
    }
  }

  std::string string(std::string_view key, const std::string& def) {
    const toml::node* n = root_.get(key);
    if (!n) return def;
    if (const auto* s = n->as_string()) return s->get();
    fail(n, std::string(key), fmt::format("wrong type: expected a string, got {}", describe(*n)));
  }

  /// An optional (empty if absent), non-empty array of distinct finite numbers, each > 0 (and
  /// <= hi if hi > 0).
  std::vector<Real> numbers(std::string_view key, std::string_view unit, Real hi) {
    const std::string k(key);
    const std::string range = hi > 0 ? fmt::format("> 0 {} and <= {} {}", unit, num(hi), unit)
                                     : fmt::format("> 0 {}", unit);
    const std::string what = fmt::format("a non-empty array of distinct numbers, each {}", range);
    const toml::node* n = root_.get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(n, k, fmt::format("wrong type: expected {}, got {}", what, describe(*n)));
    if (a->empty()) fail(n, k, fmt::format("empty list; expected {}", what));
    std::vector<Real> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string ek = fmt::format("{}[{}]", k, i);
      std::optional<Real> v;
      if (const auto* f = e.as_floating_point()) v = f->get();
      if (const auto* d = e.as_integer()) v = static_cast<Real>(d->get());
      if (!v)
        fail(&e, ek, fmt::format("wrong type: expected a number {}, got {}", range, describe(e)));
      if (!(std::isfinite(*v) && *v > 0 && (hi <= 0 || *v <= hi)))
        fail(&e, ek, fmt::format("{} {} is out of range: must be {}", num(*v), unit, range));
      for (std::size_t j = 0; j < out.size(); ++j)
        if (out[j] == *v)
          fail(&e, ek,
               fmt::format("{} {} repeats {}[{}]: each value must be distinct", num(*v), unit, k,
                           j));
      out.push_back(*v);
    }
    return out;
  }

  /// An optional integer in [lo, hi].
  int integer(std::string_view key, int def, int lo, int hi) {
    const toml::node* n = root_.get(key);
    if (!n) return def;
    const auto* i = n->as_integer();
    const std::string range = fmt::format("an integer in [{}, {}]", lo, hi);
    if (!i)
      fail(n, std::string(key),
           fmt::format("wrong type: expected {}, got {}", range, describe(*n)));
    if (i->get() < lo || i->get() > hi)
      fail(n, std::string(key), fmt::format("{} is out of range: must be {}", i->get(), range));
    return static_cast<int>(i->get());
  }

  /// An optional number in (lo, hi].
  Real number(std::string_view key, Real def, Real lo, Real hi, std::string_view unit) {
    const toml::node* n = root_.get(key);
    if (!n) return def;
    std::optional<Real> v;
    if (const auto* f = n->as_floating_point()) v = f->get();
    if (const auto* d = n->as_integer()) v = static_cast<Real>(d->get());
    const std::string range = fmt::format("> {} and <= {} {}", num(lo), num(hi), unit);
    if (!v)
      fail(n, std::string(key),
           fmt::format("wrong type: expected a number {}, got {}", range, describe(*n)));
    if (!(*v > lo && *v <= hi))
      fail(n, std::string(key),
           fmt::format("{} {} is out of range: must be {}", num(*v), unit, range));
    return *v;
  }

  /// The optional array of "key=value" strings; none may set a key of `axes`.
  std::vector<std::string> sets(std::string_view key, const std::vector<SweepAxis>& axes) {
    const std::string k(key);
    const std::string what = "an array of \"key=value\" strings, e.g. [\"time.end=2.0\"]";
    const toml::node* n = root_.get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(n, k, fmt::format("wrong type: expected {}, got {}", what, describe(*n)));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string ek = fmt::format("{}[{}]", k, i);
      const auto* s = e.as_string();
      if (!s) fail(&e, ek, fmt::format("wrong type: expected {}, got {}", what, describe(e)));
      const std::string& text = s->get();
      const std::size_t eq = text.find('=');
      std::string path = eq == std::string::npos ? "" : text.substr(0, eq);
      path.erase(0, path.find_first_not_of(" \t"));
      path.erase(path.find_last_not_of(" \t") + 1);
      if (eq == std::string::npos || path.empty() || eq + 1 >= text.size())
        fail(&e, ek, fmt::format("malformed override \"{}\"; expected {}", text, what));
      for (auto axis : kAxisKeys)
        if (path == axis)
          fail(&e, ek,
               fmt::format("\"{}\" sets the sweep's own axis; list the values in "
                           "'opening_heights' instead",
                           text));
      for (std::size_t q = 0; q < axes.size(); ++q)
        if (path == axes[q].key)
          fail(&e, ek,
               fmt::format("\"{}\" sets the key of axes[{}]; list its values there instead", text,
                           q));
      if (path == kInflowKey && root_.get("inflows"))
        fail(&e, ek,
             fmt::format("\"{}\" sets the inflow that 'inflows' gives per opening height", text));
      out.push_back(text);
    }
    return out;
  }

  /// The optional inflow sections, one per opening height (`n_hb` of them), each an existing
  /// file; relative paths resolved against the sweep file's folder.
  std::vector<std::string> inflows(std::size_t n_hb) {
    const toml::node* n = root_.get("inflows");
    if (!n) return {};
    if (n_hb == 0)
      fail(n, "inflows",
           "needs 'opening_heights': each inflow section belongs to the opening height at its "
           "place in that list");
    const std::string what = fmt::format(
        "an array of {} section.csv paths, one per opening height (bridge_scour "
        "--record-section of a full run with that hb)",
        n_hb);
    const toml::array* a = n->as_array();
    if (!a) fail(n, "inflows", fmt::format("wrong type: expected {}, got {}", what, describe(*n)));
    if (a->size() != n_hb)
      fail(n, "inflows",
           fmt::format("{} paths for {} opening heights; expected {}", a->size(), n_hb, what));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string ek = fmt::format("inflows[{}]", i);
      const auto* s = e.as_string();
      if (!s || s->get().empty())
        fail(&e, ek, fmt::format("expected a section.csv path, got {}", describe(e)));
      // Absolute: the scene reads a relative bridge.inflow from its own folder, not this one's.
      fs::path path = s->get();
      if (path.is_relative()) path = fs::absolute(fs::path(source_).parent_path() / path);
      path = path.lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        fail(&e, ek,
             fmt::format("no such file '{}' (record it with bridge_scour --record-section X on "
                         "a full run with this opening height)",
                         path.string()));
      out.push_back(path.string());
    }
    return out;
  }

  /// The optional further axes: [[axes]] tables, each a scene key and its values.
  std::vector<SweepAxis> axes() {
    const std::string what =
        "an array of tables, each [[axes]] with key = \"a.scene.key\" and values = [...]";
    const toml::node* n = root_.get("axes");
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables())
      fail(n, "axes", fmt::format("wrong type: expected {}, got {}", what, describe(*n)));
    std::vector<SweepAxis> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& t = *a->get(i)->as_table();
      const std::string ak = fmt::format("axes[{}]", i);
      for (auto&& [k, v] : t)
        if (k.str() != "key" && k.str() != "values")
          fail(&v, ak + "." + std::string(k.str()),
               "unknown key; an axis has the keys 'key' (the scene key) and 'values'");
      SweepAxis axis;
      axis.key = axis_key(t, ak, out);
      axis.name = axis.key.substr(axis.key.rfind('.') + 1);
      axis_values(t, ak, axis);
      out.push_back(std::move(axis));
    }
    return out;
  }

  /// An axis's scene key: a dotted path that no other axis, and not the sweep itself, sets.
  std::string axis_key(const toml::table& t, const std::string& ak,
                       const std::vector<SweepAxis>& earlier) {
    const toml::node* n = t.get("key");
    const std::string where = ak + ".key";
    if (!n) fail(t.get("values"), where, "required key 'key' is missing; expected a scene key");
    const auto* s = n->as_string();
    if (!s)
      fail(n, where,
           fmt::format("wrong type: expected a scene key such as "
                       "\"phases.sand.friction_angle\", got {}",
                       describe(*n)));
    const std::string key = s->get();
    const bool path = !key.empty() && key.front() != '.' && key.back() != '.' &&
                      key.find("..") == std::string::npos &&
                      key.find_first_not_of(
                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                          "0123456789_.") == std::string::npos;
    if (!path)
      fail(n, where,
           fmt::format("\"{}\" is not a scene key; expected a dotted path such as "
                       "\"phases.sand.friction_angle\" (docs/config.md lists them)",
                       key));
    if (key == "bridge.opening_height")
      fail(n, where, "the opening height is the sweep's own axis: list it in 'opening_heights'");
    if (key == kInflowKey && root_.get("inflows"))
      fail(n, where, "the inflow is given per opening height in 'inflows'");
    if (key.rfind("discretisation.perturbation", 0) == 0)
      fail(n, where, "the perturbation is the ensemble's: use 'ensemble' and 'perturbation'");
    for (std::size_t j = 0; j < earlier.size(); ++j)
      if (earlier[j].key == key)
        fail(n, where, fmt::format("\"{}\" repeats axes[{}]: each axis a different key", key, j));
    return key;
  }

  /// An axis's values: a non-empty array of distinct numbers, strings or booleans, one kind.
  void axis_values(const toml::table& t, const std::string& ak, SweepAxis& axis) {
    const std::string where = ak + ".values";
    const std::string what = "a non-empty array of distinct numbers, strings or booleans";
    const toml::node* n = t.get("values");
    if (!n)
      fail(t.get("key"), where, fmt::format("required key 'values' is missing; expected {}", what));
    const toml::array* a = n->as_array();
    if (!a) fail(n, where, fmt::format("wrong type: expected {}, got {}", what, describe(*n)));
    if (a->empty()) fail(n, where, fmt::format("empty list; expected {}", what));
    auto kind = [](const toml::node& e) {
      return e.is_number() ? 0 : e.is_string() ? 1 : e.is_boolean() ? 2 : -1;
    };
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string ek = fmt::format("{}[{}]", where, i);
      if (kind(e) < 0)
        fail(&e, ek,
             fmt::format("wrong type: expected a number, a string or a boolean, got {}",
                         describe(e)));
      if (kind(e) != kind(*a->get(0)))
        fail(&e, ek,
             fmt::format("{}, where {}[0] is {}: the values of an axis are of one kind",
                         describe(e), where, describe(*a->get(0))));
      std::string value, label;
      if (const auto* f = e.as_floating_point()) {
        if (!std::isfinite(f->get()))
          fail(&e, ek, fmt::format("{} is not a finite number", num(f->get())));
        value = toml_float(f->get());
        label = num(f->get());
      } else if (const auto* d = e.as_integer()) {
        value = label = fmt::format("{}", d->get());
      } else if (const auto* b = e.as_boolean()) {
        value = label = b->get() ? "true" : "false";
      } else {
        label = e.as_string()->get();
        value = toml_string(label);
      }
      for (std::size_t j = 0; j < axis.labels.size(); ++j)
        if (axis.labels[j] == label)
          fail(&e, ek,
               fmt::format("{} repeats {}[{}]: each value must be distinct", label, where, j));
      axis.values.push_back(value);
      axis.labels.push_back(label);
    }
  }

  const toml::table& root_;
  std::string source_;
};

/// A string as a TOML basic string.
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

/// A value as a folder name's part: letters, digits and . + - kept, anything else '_'.
std::string folder_part(const std::string& s) {
  std::string out = s;
  for (char& ch : out)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '+' && ch != '-')
      ch = '_';
  return out;
}

}  // namespace

std::vector<SweepCase> SweepConfig::cases() const {
  if (opening_heights.empty() || sediment_densities.empty())
    throw std::logic_error("SweepConfig::cases: opening_heights and sediment_densities unset");
  std::size_t points = 1;  // combinations of the further axes' values
  for (const SweepAxis& a : axes) points *= a.values.size();
  std::vector<SweepCase> out;
  for (Real rho : sediment_densities)
    for (std::size_t i_hb = 0; i_hb < opening_heights.size(); ++i_hb)
      for (std::size_t p = 0; p < points; ++p) {
        const Real hb = opening_heights[i_hb];
        SweepCase c;
        c.opening_height = hb;
        if (!inflows.empty()) c.inflow = inflows[i_hb];
        c.sediment_density = rho;
        c.axis_value.assign(axes.size(), 0);
        for (std::size_t q = axes.size(), rest = p; q-- > 0; rest /= axes[q].values.size())
          c.axis_value[q] = static_cast<int>(rest % axes[q].values.size());
        for (int m = 0; m < ensemble; ++m) {
          c.index = static_cast<int>(out.size());
          c.member = ensemble > 1 ? m : -1;
          c.folder = fmt::format("case_{}_hb{}_rho{}", c.index, num(hb), num(rho));
          for (std::size_t q = 0; q < axes.size(); ++q)
            c.folder += "_" + axes[q].name +
                        folder_part(axes[q].labels[static_cast<std::size_t>(c.axis_value[q])]);
          if (ensemble > 1) c.folder += fmt::format("_m{}", m);
          out.push_back(c);
        }
      }
  return out;
}

std::vector<std::string> sweep_case_overrides(const SweepCase& c, const std::string& sediment_phase,
                                              Real perturbation,
                                              const std::vector<SweepAxis>& axes) {
  std::vector<std::string> out = {
      "bridge.opening_height=" + toml_float(c.opening_height),
      "phases." + sediment_phase + ".rho0=" + toml_float(c.sediment_density)};
  for (std::size_t q = 0; q < axes.size() && q < c.axis_value.size(); ++q)
    out.push_back(axes[q].key + "=" + axes[q].values[static_cast<std::size_t>(c.axis_value[q])]);
  if (!c.inflow.empty()) out.push_back(std::string(kInflowKey) + "=" + toml_string(c.inflow));
  if (c.member >= 0) {
    out.push_back("discretisation.perturbation=" + toml_float(perturbation));
    out.push_back(fmt::format("discretisation.perturbation_seed={}", c.member + 1));
  }
  return out;
}

SweepConfig parse_sweep_config(std::string_view text, const std::string& source) {
  const toml::table root = config_text::parse_toml(text, source);
  Reader r(root, source);
  r.check_unknown_keys();
  SweepConfig cfg;
  cfg.source = source;
  cfg.title = r.string("title", "");
  cfg.scene = r.string("scene", "");
  if (root.get("scene") && cfg.scene.empty())
    r.fail(root.get("scene"), "scene",
           "empty path; expected the base scene file, e.g. "
           "\"bridge_scour.toml\" (relative to this file's folder)");
  if (!cfg.scene.empty() && fs::path(cfg.scene).is_relative())
    cfg.scene = (fs::path(source).parent_path() / cfg.scene).lexically_normal().string();
  cfg.opening_heights = r.numbers("opening_heights", "m", 0);
  cfg.sediment_densities = r.numbers("sediment_densities", "kg/m^3", 1e5);
  cfg.inflows = r.inflows(cfg.opening_heights.size());
  cfg.axes = r.axes();
  cfg.sets = r.sets("set", cfg.axes);
  cfg.ensemble = r.integer("ensemble", 1, 1, 1000);
  cfg.perturbation = r.number("perturbation", cfg.perturbation, 0, 0.1, "dx");
  return cfg;
}

SweepConfig load_sweep_config(const std::string& path) {
  return parse_sweep_config(config_text::read_text_file(path, "sweep file"), path);
}

}  // namespace sph
