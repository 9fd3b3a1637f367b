#pragma once
/// The apps' one table printer: a header row and rows of text cells, columns as wide as their
/// widest cell, to stdout. validate prints left-aligned columns under a rule; convergence and
/// scour_sweep right-aligned numbers (scour_sweep with its status column left-aligned).
#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace apps {

struct TableStyle {
  bool right = false;      ///< right-aligned columns (indented by one space), else left-aligned
  bool last_left = false;  ///< with `right`: the last column left-aligned and not padded
  bool rule = false;       ///< a rule of dashes under the header
};

inline std::string format_table(const std::vector<std::string>& header,
                                const std::vector<std::vector<std::string>>& rows,
                                const TableStyle& style = {}) {
  for (const auto& r : rows)
    if (r.size() != header.size())
      throw std::logic_error(
          fmt::format("print_table: a row of {} cells under {} columns", r.size(), header.size()));
  std::vector<std::size_t> w(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    w[c] = header[c].size();
    for (const auto& r : rows) w[c] = std::max(w[c], r[c].size());
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string s = style.right ? " " : "";
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const bool last = c + 1 == cells.size();
      if (!style.right)
        s += fmt::format("{:<{}}", cells[c], w[c]) + (last ? "" : "  ");
      else if (last && style.last_left)
        s += "  " + cells[c];
      else
        s += fmt::format(" {:>{}}", cells[c], w[c]);
    }
    return s + "\n";
  };
  std::string out = line(header);
  if (style.rule) {
    std::size_t total = 0;
    for (auto x : w) total += x + 2;
    out += std::string(total - 2, '-') + "\n";
  }
  for (const auto& r : rows) out += line(r);
  return out;
}

inline void print_table(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const TableStyle& style = {}) {
  fmt::print("{}", format_table(header, rows, style));
}

}  // namespace apps
