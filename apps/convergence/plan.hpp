#pragma once
/// The convergence app's plan (apps/convergence.cpp): its options, the case a scene defines and
/// the runs of the ladder and of the knobs, each scene loaded and checked before anything runs.
#include <string>
#include <vector>

#include "convergence/study.hpp"

namespace convergence {

struct Options {
  std::string case_name, dp_list, output, config, bin_dir;
  std::vector<std::string> sets;
  int threads = 0;
  double end_time = -1, knob_dp = -1, front_time = -1;
  bool knobs = false, overwrite = false, reuse = false, quiet = false;
  std::string command_line;
};

/// The case, its scene checked with the user's overrides. Throws sph::ConfigError.
CaseDef make_case(const Options& opt);

/// Every run with its overrides, each scene loaded and checked; `ladder_size` gets the number of
/// ladder levels (the knobs' runs follow them). Throws sph::ConfigError.
std::vector<Run> make_runs(const CaseDef& c, const Options& opt, const std::vector<double>& dps,
                           std::size_t& ladder_size);

}  // namespace convergence
