// --set overrides: "path=value" applied to the parsed TOML table before it is read.
#include "config_override.hpp"

#include <cctype>

#include "config_table.hpp"

namespace sph::config_detail {
namespace {

using config_text::describe;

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

/// The key path of an override, checked strictly. Not toml::path: toml++ 3.3 accepts
/// "blocks[0.max" and "a..b" as paths and reports no reason when it rejects one, and its
/// at_path() lookup is read-only, while --set must create missing tables and name what is wrong.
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

}  // namespace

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

}  // namespace sph::config_detail
