// The resolved scene as JSON (SceneConfig::resolved_json, run.json's "config").
#include "config_json.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <sph/io/text_output.hpp>
#include <sstream>
#include <string>

namespace sph {

namespace {

// ---------------------------------------------------------------------------------------------
// JSON of the resolved table. Written here rather than with toml::json_formatter, which prints
// doubles with 17 digits (0.1 -> 0.10000000000000001); fmt gives the shortest exact form.

/// One JSON string escaper for the library: io::json_quote.
std::string json_string(std::string_view s) { return io::json_quote(std::string(s)); }

}  // namespace

/// `phase_order`: for the top level, write [phases] in this order (the file's) rather than sorted.
void write_config_json(const toml::node& n, int indent, std::string& out,
                       const std::vector<PhaseConfig>* phase_order) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close_pad(static_cast<std::size_t>(indent), ' ');
  if (const auto* t = n.as_table()) {
    if (t->empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out += (first ? "" : ",\n") + pad + json_string(k.str()) + ": ";
      first = false;
      if (phase_order && k.str() == "phases" && v.is_table()) {
        // The phases object in file order (= phase index) rather than sorted by name.
        const toml::table& phases = *v.as_table();
        const std::string ppad(static_cast<std::size_t>(indent + 4), ' ');
        out += "{\n";
        for (std::size_t p = 0; p < phase_order->size(); ++p) {
          const std::string& name = (*phase_order)[p].name;
          out += (p ? ",\n" : "") + ppad + json_string(name) + ": ";
          write_config_json(*phases.get(name), indent + 4, out);
        }
        out += "\n" + pad + "}";
      } else {
        write_config_json(v, indent + 2, out);
      }
    }
    out += "\n" + close_pad + "}";
  } else if (const auto* a = n.as_array()) {
    // Arrays of numbers (vectors) on one line, arrays of tables one element per line.
    const bool flat = std::all_of(
        a->begin(), a->end(), [](const toml::node& e) { return !e.is_table() && !e.is_array(); });
    if (a->empty()) {
      out += "[]";
      return;
    }
    out += flat ? "[" : "[\n";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i) out += flat ? ", " : ",\n";
      if (!flat) out += pad;
      write_config_json(*a->get(i), indent + 2, out);
    }
    out += flat ? "]" : "\n" + close_pad + "]";
  } else if (const auto* s = n.as_string()) {
    out += json_string(s->get());
  } else if (const auto* i = n.as_integer()) {
    out += fmt::format("{}", i->get());
  } else if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    // Finite after validation; keep a decimal point so that readers see a float.
    std::string num = std::isfinite(v) ? fmt::format("{}", v) : std::string("null");
    if (std::isfinite(v) && num.find_first_of(".eEn") == std::string::npos) num += ".0";
    out += num;
  } else if (const auto* b = n.as_boolean()) {
    out += b->get() ? "true" : "false";
  } else {
    // Dates and times cannot pass validation; written as TOML text for completeness.
    std::ostringstream os;
    n.visit([&](auto&& v) {
      if constexpr (toml::is_date<decltype(v)> || toml::is_time<decltype(v)> ||
                    toml::is_date_time<decltype(v)>)
        os << v;
    });
    out += json_string(os.str());
  }
}

}  // namespace sph
