#pragma once
/// A ladder of particle spacings from the command line (`--dp 0.04,0.02,0.01`), shared by
/// `convergence` and `validate flume_case2 --convergence`.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace convergence {

/// The spacings of `--dp`, coarse to fine. Throws std::invalid_argument with the reason.
inline std::vector<double> parse_dp_list(const std::string& text) {
  std::vector<double> dp;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("'{}' is not a number", item));
    if (!(v > 0)) throw std::invalid_argument(fmt::format("{} m is not a positive spacing", item));
    dp.push_back(v);
  }
  std::sort(dp.begin(), dp.end(), std::greater<>());
  if (std::adjacent_find(dp.begin(), dp.end()) != dp.end())
    throw std::invalid_argument("a spacing is given twice");
  if (dp.size() < 3)
    throw std::invalid_argument(fmt::format("{} spacing{}: the observed order needs at least 3",
                                            dp.size(), dp.size() == 1 ? "" : "s"));
  return dp;
}

}  // namespace convergence
