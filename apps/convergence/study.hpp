#pragma once
/// What a convergence study is made of (apps/convergence.cpp): the case, its measured columns and
/// its runs, each a subprocess at one spacing.
#include <string>
#include <vector>

#include "convergence/measure.hpp"

namespace convergence {

/// A quantity recorded per run: its column in the CSV files and its label with unit.
struct Column {
  std::string name, label;
};

/// The case: which app runs it, on which scene, what it measures and against what.
struct CaseDef {
  std::string name, app, scene;
  std::vector<Column> quantities;  ///< the convergence study's quantities [m]
  std::vector<Column> errors;      ///< the error columns (the plot's y axes)
  std::string reference_kind;      ///< "experiment" or "finest_run"
  std::string reference;           ///< one line for the table and summary.json
  double front_time = kNaN;        ///< when the front is compared [s]
  double front_gap = 2;            ///< [dx] the largest gap followed along the front
  // dam_break: the column (x0, a), gravity and the experiment.
  double x0 = 0, a = 0, g = 0;
  convergence::FrontReference experiment;
  // bridge_scour: the gate [m], the tailwater depth and the reservoir head [m], the water phase.
  double x_gate = 0, tailwater = 0, head = 0;
  int water = 0;
};

/// One subprocess: a level of the ladder or a knob at one spacing, and what it measured.
struct Run {
  std::string knob = "dp", value;  ///< "dp" for the ladder; "kernel", "cfl" or "baseline"
  double dp = 0;
  std::vector<std::string> sets;  ///< every override of this run
  std::string folder;             ///< under OUT
  std::string config_json;        ///< the resolved scene, to recognise a finished run (--reuse)
  std::string status = "not run";
  std::string reason;
  convergence::Cost cost;
  std::vector<double> q, err;
  int ladder_level = -1;  ///< a knob baseline that is a ladder level: its index
  bool ok() const { return status == "ok"; }
};

}  // namespace convergence
