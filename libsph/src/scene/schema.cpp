// The scene schema: every key of every table, once (schema.hpp). docs/config.md's reference
// tables are generated from this table (config_reference_table); the suite checks the doc.
#include "schema.hpp"

#include <stdexcept>

namespace sph::config_detail {
namespace {

using K = KeyType;

/// The label of a schema table in messages.
std::string_view label_of(std::string_view id) {
  if (id.empty()) return "the top level";
  static const std::vector<std::pair<std::string_view, std::string_view>> labels = {
      {"domain", "[domain]"},           {"time", "[time]"},
      {"gravity", "[gravity]"},         {"discretisation", "[discretisation]"},
      {"numerics", "[numerics]"},       {"phases", "[phases.NAME]"},
      {"blocks", "[[blocks]]"},         {"walls", "[[walls]]"},
      {"gates", "[[gates]]"},           {"open_boundaries", "[[open_boundaries]]"},
      {"probes", "[[probes]]"},         {"output", "[output]"},
      {"checkpoint", "[checkpoint]"},   {"checks", "[checks]"},
      {"diagnostics", "[diagnostics]"}, {"neighbors", "[neighbors]"}};
  for (const auto& [k, v] : labels)
    if (k == id) return v;
  throw std::logic_error("libsph: no label for schema table '" + std::string(id) + "'");
}

}  // namespace

const std::vector<KeySpec>& keys() {
  static const std::vector<KeySpec> all = [] {
    std::vector<KeySpec> k = keys_before_phases();
    for (auto* part : {&phase_keys, &keys_after_phases})
      for (KeySpec& spec : part()) k.push_back(std::move(spec));
    return k;
  }();
  return all;
}

const std::vector<SchemaTable>& schema() {
  static const std::vector<SchemaTable> tables = [] {
    std::vector<SchemaTable> t;
    for (const KeySpec& k : keys()) {
      if (t.empty() || t.back().id != k.table) t.push_back({k.table, label_of(k.table), {}});
      auto& names = t.back().keys;
      if (std::find(names.begin(), names.end(), k.name) == names.end()) names.push_back(k.name);
    }
    // The top level also holds the tables.
    for (std::size_t j = 1; j < t.size(); ++j) t.front().keys.push_back(t[j].id);
    return t;
  }();
  return tables;
}

const SchemaTable& schema_table(std::string_view id) {
  for (const auto& t : schema())
    if (t.id == id) return t;
  throw std::logic_error("libsph: no schema table '" + std::string(id) + "'");
}

void read_key(Table& t, const KeySpec& k, void* section, const SceneConfig& cfg) {
  KeyValue v;
  switch (k.type) {
    case K::real: {
      std::optional<Real> def;
      if (k.def) def = std::get<Real>(*k.def);
      v = t.real(k.name, def, k.range_of ? k.range_of(cfg, section) : k.range, k.unit);
      break;
    }
    case K::integer:
      v = t.integer(k.name, std::get<int>(*k.def), k.lo, k.hi, k.note);
      break;
    case K::boolean:
      v = t.boolean(k.name, std::get<bool>(*k.def));
      break;
    case K::string: {
      std::optional<std::string> def;
      if (k.def) def = std::get<std::string>(*k.def);
      v = t.string(k.name, def);
      break;
    }
    case K::choice:
      v = t.choice(k.name, k.choices);
      break;
    case K::vec2: {
      std::optional<Vec2> def;
      if (k.def) def = std::get<Vec2>(*k.def);
      v = t.vec2(k.name, def, k.unit);
      break;
    }
    case K::number_or_word:
      std::visit([&](auto&& x) { v = x; }, t.number_or_word(k.name, k.choices, k.range, k.unit));
      break;
  }
  k.store(section, v);
}

void read_keys(Table& t, std::string_view table, void* section, const SceneConfig& cfg,
               std::string_view rheology) {
  for (const KeySpec& k : keys())
    if (k.table == table && k.rheology == rheology) read_key(t, k, section, cfg);
}

KeySpec spec_of(const TemplateKey& t) {
  KeySpec k{.table = "", .name = t.name};
  k.type = t.is_string ? K::string : K::real;
  k.unit = t.unit;
  if (t.is_string)
    k.def = t.default_string;
  else
    k.def = t.default_number;
  if (std::isfinite(t.lo)) k.range.lo = Bound{t.lo, !t.lo_open, {}};
  if (std::isfinite(t.hi)) k.range.hi = Bound{t.hi, !t.hi_open, {}};
  k.meaning = t.meaning;
  k.doc_allowed = t.doc_allowed;
  // Into the TemplateValues the reader keeps for the template.
  k.store = [name = t.name](void* s, const KeyValue& v) {
    auto& values = *static_cast<TemplateValues*>(s);
    if (const auto* text = std::get_if<std::string>(&v))
      values.strings[name] = *text;
    else
      values.numbers[name] = std::get<Real>(v);
  };
  return k;
}

}  // namespace sph::config_detail
