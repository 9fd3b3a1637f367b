#pragma once
/// A ladder of particle spacings from the command line (`--dx 0.04,0.02,0.01`; `--dp`, the old
/// spelling, is an alias), shared by `convergence` and `validate flume_case2 --convergence`. CLI11
/// splits the list at the commas and checks each spacing (spacing()); check_ladder() checks the
/// list as a whole.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace convergence {

/// One spacing of `--dx`: a finite positive number [m] (blanks around it are dropped).
inline CLI::Validator spacing() {
  return CLI::Validator(
      [](std::string& item) -> std::string {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
          return fmt::format("'{}' is not a number", item);
        if (!(v > 0)) return fmt::format("{} m is not a positive spacing", item);
        return {};
      },
      "SPACING,...", "spacing");
}

/// A list of spacings on `cli` under `names` (CLI11's "--dx,--dp"): [m], comma-separated, into
/// `dp`.
inline CLI::Option* add_dp_option(CLI::App& cli, std::vector<double>& dp, const std::string& help,
                                  const std::string& names = "--dx,--dp") {
  return cli.add_option(names, dp, help)->delimiter(',')->check(spacing());
}

/// Orders the spacings coarse to fine and checks that they make a ladder: distinct, at least 3.
/// Throws std::invalid_argument with the reason.
inline void check_ladder(std::vector<double>& dp) {
  std::sort(dp.begin(), dp.end(), std::greater<>());
  if (std::adjacent_find(dp.begin(), dp.end()) != dp.end())
    throw std::invalid_argument("a spacing is given twice");
  if (dp.size() < 3)
    throw std::invalid_argument(fmt::format("{} spacing{}: the observed order needs at least 3",
                                            dp.size(), dp.size() == 1 ? "" : "s"));
}

}  // namespace convergence
