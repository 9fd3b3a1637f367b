// convergence's reports (convergence/report.hpp).
#include "report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <sph/io/text_output.hpp>

#include "common/table.hpp"

namespace convergence {

using sph::apps::Json;

std::string shortest(double v) { return fmt::format("{}", v); }

std::string cell(double v, const char* f) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : "";
}

std::vector<Study> studies(const CaseDef& c, const std::vector<Run>& ladder) {
  std::vector<Study> out;
  const std::size_t n = ladder.size();
  for (std::size_t k = 0; k < c.quantities.size(); ++k) {
    Study st;
    st.quantity = c.quantities[k];
    st.available = true;
    for (int i = 0; i < 3; ++i) {
      const Run& r = ladder[n - 1 - static_cast<std::size_t>(i)];
      st.h[i] = r.dp;
      st.f[i] = r.ok() ? r.q[k] : kNaN;
      if (!r.ok()) {
        st.available = false;
        st.why = fmt::format("the level dp = {} m failed", shortest(r.dp));
      } else if (!std::isfinite(r.q[k]) && st.available) {
        st.available = false;
        st.why = fmt::format("no value at dp = {} m", shortest(r.dp));
      }
    }
    if (st.available)
      st.s = sph::convergence_study(st.h[0], st.h[1], st.h[2], st.f[0], st.f[1], st.f[2]);
    out.push_back(st);
  }
  return out;
}

/// One line per study for the terminal.
std::string describe(const Study& st) {
  if (!st.available) return fmt::format("{}: not available ({})", st.quantity.label, st.why);
  const sph::ConvergenceStudy& s = st.s;
  std::string text = fmt::format(
      "{}: dp = {}, {}, {} m give {:.5g}, {:.5g}, {:.5g} m (r21 = {:.3g}, r32 = {:.3g}{}): ",
      st.quantity.label, shortest(st.h[0]), shortest(st.h[1]), shortest(st.h[2]), st.f[0], st.f[1],
      st.f[2], s.r21, s.r32,
      std::abs(s.r21 - s.r32) < 1e-9 * s.r21 ? ", constant" : ", Celik's iteration");
  if (s.kind != sph::ConvergenceKind::monotone)
    return text + fmt::format(
                      "{}; GCI not defined; the three values lie within +/- {:.3g} m "
                      "(half-range)",
                      sph::explain(s.kind), s.half_range);
  text += fmt::format("observed order p = {:.3g} (monotone convergence{}), GCI_fine = ", s.p,
                      s.bisection ? ", p by bisection" : "");
  text += std::isfinite(s.gci_fine) ? fmt::format("{:.3g} % = ", 100 * s.gci_fine) : "";
  text += fmt::format("+/- {:.3g} m, Richardson extrapolation {:.5g} m", s.gci_fine_abs, s.f_ext);
  return text;
}

sph::apps::Json study_json(const Study& st) {
  Json j = {{"quantity", st.quantity.name}, {"label", st.quantity.label}, {"unit", "m"}};
  j["available"] = st.available;
  if (!st.available) {
    j["why"] = st.why;
    return j;
  }
  const sph::ConvergenceStudy& s = st.s;
  j["dp_m"] = {st.h[0], st.h[1], st.h[2]};
  j["values_m"] = {st.f[0], st.f[1], st.f[2]};
  j["kind"] = sph::to_string(s.kind);
  j["explanation"] = sph::explain(s.kind);
  j["refinement_ratio_21"] = s.r21;
  j["refinement_ratio_32"] = s.r32;
  j["difference_ratio_R"] = s.R;
  j["constant_ratio"] = std::abs(s.r21 - s.r32) < 1e-9 * s.r21;
  if (s.kind == sph::ConvergenceKind::monotone)
    j["observed_order"] = s.p;
  else
    j["observed_order"] = "not defined (" + std::string(sph::to_string(s.kind)) + ")";
  j["celik_iterations"] = s.iterations;
  j["order_by_bisection"] = s.bisection;
  j["richardson_extrapolation_m"] = s.f_ext;
  j["approximate_relative_error_21"] = s.e_a21;
  j["extrapolated_relative_error_21"] = s.e_ext21;
  j["gci_fine_safety_factor"] = 1.25;
  j["gci_fine_relative"] = s.gci_fine;
  j["gci_fine_m"] = s.gci_fine_abs;
  j["half_range_m"] = s.half_range;
  return j;
}

sph::apps::Json run_json(const CaseDef& c, const Run& r) {
  Json j = Json::object();
  if (r.knob != "dp") {
    j["knob"] = r.knob;
    j["value"] = r.value;
  }
  j["dp_m"] = r.dp;
  j["folder"] = r.folder;
  j["status"] = r.status;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["particles"] = r.cost.particles;
  j["steps"] = r.cost.steps;
  j["end_time_s"] = r.cost.end_time;
  j["wall_time_s"] = r.cost.wall_time;
  j["particle_steps_per_s"] = r.cost.particle_steps_per_second();
  for (std::size_t k = 0; k < c.quantities.size(); ++k)
    j[c.quantities[k].name] = k < r.q.size() ? r.q[k] : kNaN;
  for (std::size_t k = 0; k < c.errors.size(); ++k)
    j[c.errors[k].name] = k < r.err.size() ? r.err[k] : kNaN;
  return j;
}

void write_csv(const std::string& path, const CaseDef& c, const std::vector<const Run*>& runs,
               bool knobs) {
  std::string csv = knobs ? "knob,value,dp_m" : "level,dp_m";
  csv += ",particles,steps,end_time_s,wall_time_s,particle_steps_per_s";
  for (const auto& q : c.quantities) csv += "," + q.name;
  for (const auto& e : c.errors) csv += "," + e.name;
  csv += ",status,folder\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = *runs[i];
    csv += knobs ? fmt::format("{},\"{}\",{}", r.knob, r.value, r.dp)
                 : fmt::format("{},{}", i + 1, r.dp);
    csv += fmt::format(",{},{},{},{},{}", r.ok() ? std::to_string(r.cost.particles) : "",
                       r.ok() ? std::to_string(r.cost.steps) : "", cell(r.cost.end_time),
                       cell(r.cost.wall_time), cell(r.cost.particle_steps_per_second()));
    for (std::size_t k = 0; k < c.quantities.size(); ++k)
      csv += fmt::format(",{}", k < r.q.size() ? cell(r.q[k], "{:.9g}") : "");
    for (std::size_t k = 0; k < c.errors.size(); ++k)
      csv += fmt::format(",{}", k < r.err.size() ? cell(r.err[k], "{:.9g}") : "");
    csv += fmt::format(",{},{}\n", r.status, r.folder);
  }
  sph::io::write_text_atomic(path, csv);
}

void print_table(const std::vector<std::string>& head,
                 const std::vector<std::vector<std::string>>& rows) {
  apps::print_table(head, rows, {.right = true});
}

std::vector<std::string> table_row(const CaseDef& c, const Run& r, const std::string& first) {
  std::vector<std::string> row = {first, shortest(r.dp)};
  if (!r.ok()) {
    row.insert(row.end(), {"-", "-", "-", "-"});
    for (std::size_t k = 0; k < c.quantities.size() + c.errors.size(); ++k) row.push_back("-");
    row.push_back(r.status);
    return row;
  }
  row.push_back(std::to_string(r.cost.particles));
  row.push_back(std::to_string(r.cost.steps));
  row.push_back(fmt::format("{:.1f}", r.cost.wall_time));
  row.push_back(fmt::format("{:.3g}", r.cost.particle_steps_per_second()));
  for (double v : r.q) row.push_back(std::isfinite(v) ? fmt::format("{:.4f}", v) : "-");
  for (double v : r.err) row.push_back(std::isfinite(v) ? fmt::format("{:.4f}", v) : "-");
  row.push_back(r.status);
  return row;
}

std::vector<std::string> table_head(const CaseDef& c, const std::string& first) {
  std::vector<std::string> head = {first,   "dp [m]",   "particles",
                                   "steps", "wall [s]", "particle-steps/s"};
  for (const auto& q : c.quantities) head.push_back(q.label);
  for (const auto& e : c.errors) head.push_back(e.label);
  head.push_back("status");
  return head;
}

}  // namespace convergence
