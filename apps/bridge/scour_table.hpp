#pragma once
// bridge_scour's terminal table: the scour at each reporting time under the deck (the paper's
// measure) and in the window, beside the paper's figures (docs/bridge.md, "Outputs").
#include <fmt/core.h>

#include <cstddef>
#include <string>
#include <vector>

#include "bridge/diagnostics.hpp"
#include "bridge/report_grid.hpp"

namespace bridge {

/// Prints the table of `rs` (one row per reporting time in `report`, the paper's first, then
/// the end of the run if it is none of them) and where the deepest points lie at the end.
inline void print_scour_table(const Window& deck_x, const Window& win, Real mean_window,
                              const std::vector<Real>& report, std::size_t paper_reports,
                              const std::vector<ReportScour>& rs, const Sample& last) {
  fmt::print(
      "  scour depth [cm] under the deck (x = {:g} ... {:g} m, the paper's measure) and in the "
      "window ({:g} ... {:g} m); means over the {:g} s before t\n",
      deck_x.from, deck_x.to, win.from, win.to, mean_window);
  fmt::print("  {:>7}  {:>8} {:>8} {:>8}  {:>8} {:>8} {:>8}  {:>6}\n", "", "deck:max", "mean",
             "mean bed", "win:max", "mean", "mean bed", "paper");
  const Real paper[] = {0.9, 3.0, 3.8, 3.8, 3.9};  // [cm] the paper's table at kReportTimes
  const auto row = [](const std::string& t, const ReportScour& x, const std::string& ref) {
    fmt::print("  {:>7}  {:>8.2f} {:>8.2f} {:>8.2f}  {:>8.2f} {:>8.2f} {:>8.2f}  {:>6}\n", t,
               100 * x.deck_max, 100 * x.deck_mean, 100 * x.deck_profile, 100 * x.window_max,
               100 * x.window_mean, 100 * x.window_profile, ref);
  };
  for (std::size_t r = 0; r < paper_reports && report[r] == kReportTimes[r]; ++r)
    row(fmt::format("{:.1f} s", report[r]), rs[r], fmt::format("{:.1f}", paper[r]));
  if (report.size() > paper_reports || report.back() != kReportTimes[paper_reports - 1])
    row(fmt::format("{:.2f} s", last.t), rs.back(), "");
  fmt::print("  deepest point at the end: x = {:.2f} m under the deck, {:.2f} m in the window\n",
             last.x_deck_scour, last.x_max_scour);
}

}  // namespace bridge
