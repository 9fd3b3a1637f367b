#pragma once
/// scour_sweep's merge: sweep.csv, sweep.json, the table and the trend plots of the finished
/// cases (docs/bridge.md, "Sweeps").
#include <string>
#include <vector>

#include "case_state.hpp"

namespace sweep {

struct MergeInput {
  const std::vector<Case>& cases;
  const std::vector<sph::SweepAxis>& axes;  ///< the further axes (columns after the others)
  std::string output;                       ///< the sweep's folder
  std::string sweep_file;                   ///< for sweep.json
  std::string scene;                        ///< the base scene, for sweep.json
  std::vector<std::string> sets;            ///< every case's overrides, for sweep.json
  bool quiet = false;
};

/// Writes OUT/sweep.csv, OUT/sweep.json and the plots and prints the table (unless quiet).
/// Returns the number of cases that are not "ok".
int merge(const MergeInput& in);

}  // namespace sweep
