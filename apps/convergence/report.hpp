#pragma once
/// convergence's reports: the order-of-convergence study of each quantity over the three finest
/// levels, and the runs as JSON, CSV and the terminal table (apps/convergence.cpp writes them).
#include <sph/diag/convergence.hpp>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "study.hpp"

namespace convergence {

/// "0.04" for 0.04: the shortest text that reads back as the value.
std::string shortest(double v);

/// A number as a CSV cell ("" if not finite), in format `f`.
std::string cell(double v, const char* f = "{:.6g}");

/// One study per quantity, over the three finest ladder levels (all must have run).
struct Study {
  Column quantity;
  bool available = false;
  std::string why;              ///< when not available
  double h[3] = {}, f[3] = {};  ///< fine to coarse
  sph::ConvergenceStudy s;
};

std::vector<Study> studies(const CaseDef& c, const std::vector<Run>& ladder);
/// One line per study for the terminal.
std::string describe(const Study& st);
sph::apps::Json study_json(const Study& st);
sph::apps::Json run_json(const CaseDef& c, const Run& r);
/// convergence.csv or knobs.csv.
void write_csv(const std::string& path, const CaseDef& c, const std::vector<const Run*>& runs,
               bool knobs);
void print_table(const std::vector<std::string>& head,
                 const std::vector<std::vector<std::string>>& rows);
std::vector<std::string> table_row(const CaseDef& c, const Run& r, const std::string& first);
std::vector<std::string> table_head(const CaseDef& c, const std::string& first);

}  // namespace convergence
