// scour_sweep's merge (sweep/merge.hpp).
#include "merge.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sph/io/text_output.hpp>
#include <sph/scene/run.hpp>

#include "common/json.hpp"
#include "common/resources.hpp"
#include "common/table.hpp"
#include "subprocess.hpp"

namespace sweep {

namespace {

/// Reporting-time columns: the keys of max_scour_depth_m_at_time_s over all finished cases,
/// ordered by time.
std::vector<std::string> report_times(const std::vector<CaseState>& states) {
  std::vector<std::string> keys;
  for (const auto& s : states) {
    const auto* at = sph::apps::member(s.summary.get(), "max_scour_depth_m_at_time_s");
    if (!at || !at->is_object()) continue;
    for (const auto& [t, v] : at->items())
      if (std::find(keys.begin(), keys.end(), t) == keys.end()) keys.push_back(t);
  }
  std::sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
    return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
  });
  return keys;
}

/// sweep.csv's under-deck columns and the summary.json keys they come from.
constexpr const char* kUnderDeck[] = {"under_deck_max_scour", "under_deck_mean_scour",
                                      "under_deck_time_averaged_scour", "time_averaged_scour"};
constexpr const char* kUnderDeckKeys[] = {
    "max_scour_under_deck_m_at_time_s", "mean_scour_under_deck_m_before_time_s",
    "time_averaged_scour_under_deck_m_at_time_s", "time_averaged_scour_depth_m_at_time_s"};

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

/// A CSV field: quoted if it holds a comma or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

/// The label of case `k`'s value on further axis `q`.
const std::string& axis_label(const MergeInput& in, const Case& k, std::size_t q) {
  return in.axes[q].labels[static_cast<std::size_t>(k.c.axis_value[q])];
}

/// ",LABEL" for each further axis: the columns after the others in sweep.csv and ensemble.csv.
std::string axis_cells(const MergeInput& in, const Case& k) {
  std::string s;
  for (std::size_t q = 0; q < in.axes.size(); ++q) s += "," + csv_field(axis_label(in, k, q));
  return s;
}

std::string axis_header(const MergeInput& in) {
  std::string s;
  for (const auto& a : in.axes) s += "," + csv_field(a.key);
  return s;
}

/// ensemble.csv: per (hb, rho_s), the members' mean and sample standard deviation of each scour
/// measure at each reporting time and of the deck's drag peak (finished members only), and the
/// table of the under-deck figures. Nothing if the sweep has no ensemble.
void write_ensemble(const MergeInput& in, const std::vector<CaseState>& states,
                    const std::vector<std::string>& times, const Folders& f) {
  using sph::apps::member, sph::apps::number_or_nan;
  if (in.cases.empty() || in.cases.front().c.member < 0) {
    std::error_code ec;  // an earlier ensemble's table in this folder is not this sweep's
    fs::remove(f.out / "ensemble.csv", ec);
    return;
  }
  struct Measure {
    std::string column, key, time;  ///< time "": a scalar key
  };
  std::vector<Measure> measures;
  for (std::size_t q = 0; q < std::size(kUnderDeck); ++q)
    for (const auto& t : times)
      measures.push_back({fmt::format("{}_t{}s_m", kUnderDeck[q], t), kUnderDeckKeys[q], t});
  for (const auto& t : times) {
    measures.push_back(
        {fmt::format("max_scour_depth_t{}s_m", t), "max_scour_depth_m_at_time_s", t});
    measures.push_back(
        {fmt::format("mean_scour_depth_t{}s_m", t), "mean_scour_depth_m_before_time_s", t});
  }
  measures.push_back({"deck_drag_peak_N_per_m", "deck_drag_peak_N_per_m", ""});
  std::string csv = "hb_m,rho_s_kg_per_m3,members,members_ok";
  for (const auto& m : measures) csv += fmt::format(",{}_mean,{}_std", m.column, m.column);
  csv += axis_header(in) + "\n";
  std::vector<std::string> head = {"hb [m]", "rho_s [kg/m^3]"};
  for (const auto& a : in.axes) head.push_back(a.key);
  head.push_back("members ok");
  for (const auto& t : times) head.push_back(fmt::format("t = {} s: 1 s mean [cm]", t));
  std::vector<std::vector<std::string>> table;
  for (std::size_t i = 0; i < in.cases.size();) {
    std::size_t e = i;  // the group: consecutive members of one (hb, rho_s, further axes)
    while (e < in.cases.size() && in.cases[e].c.same_point(in.cases[i].c)) ++e;
    int ok = 0;
    for (std::size_t k = i; k < e; ++k) ok += states[k].status == "ok";
    csv += fmt::format("{},{},{},{}", in.cases[i].c.opening_height, in.cases[i].c.sediment_density,
                       e - i, ok);
    std::vector<std::string> row = {fmt::format("{:.3g}", in.cases[i].c.opening_height),
                                    fmt::format("{}", in.cases[i].c.sediment_density)};
    for (std::size_t q = 0; q < in.axes.size(); ++q) row.push_back(axis_label(in, in.cases[i], q));
    row.push_back(fmt::format("{} of {}", ok, e - i));
    for (const auto& m : measures) {
      std::vector<double> v;
      for (std::size_t k = i; k < e; ++k) {
        const sph::apps::Json* sum = states[k].status == "ok" ? states[k].summary.get() : nullptr;
        const double x = number_or_nan(m.time.empty() ? member(sum, m.key.c_str())
                                                      : member(member(sum, m.key.c_str()), m.time));
        if (std::isfinite(x)) v.push_back(x);
      }
      double mean = NAN, sd = NAN;
      if (!v.empty()) {
        mean = 0;
        for (double x : v) mean += x / static_cast<double>(v.size());
      }
      if (v.size() > 1) {
        double ss = 0;
        for (double x : v) ss += (x - mean) * (x - mean);
        sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
      }
      csv += "," + cell(mean) + "," + cell(sd);
      if (m.key == kUnderDeckKeys[1])
        row.push_back(std::isfinite(mean) ? fmt::format("{:.2f} +- {:.2f}", 100 * mean,
                                                        std::isfinite(sd) ? 100 * sd : 0.0)
                                          : "-");
    }
    csv += axis_cells(in, in.cases[i]) + "\n";
    table.push_back(std::move(row));
    i = e;
  }
  sph::io::write_text_atomic((f.out / "ensemble.csv").string(), csv);
  if (!in.quiet) {
    fmt::print(
        "scour_sweep: ensemble of {} members per case: scour under the deck, 1 s mean, mean +- "
        "standard deviation ({})\n",
        in.cases.size() / table.size(), (f.out / "ensemble.csv").string());
    apps::print_table(head, table, {.right = true});
  }
}

}  // namespace

int merge(const MergeInput& in) {
  Folders f{fs::path(in.output)};
  std::vector<CaseState> states;
  for (const Case& k : in.cases) states.push_back(case_state(f, k));
  const std::vector<std::string> times = report_times(states);

  std::string csv = "case,hb_m,rho_s_kg_per_m3";
  for (const auto& t : times) csv += fmt::format(",max_scour_depth_t{}s_m", t);
  csv += ",max_scour_depth_final_m,runtime_s,status,exit_code,folder";
  // The 1 s means before each reporting time, after the columns of earlier versions.
  for (const auto& t : times) csv += fmt::format(",mean_scour_depth_t{}s_m", t);
  // Under the deck (x = 0 ... L), the paper's measure: the maximum, its 1 s mean and the deepest
  // point of the 1 s time-averaged bed; then the window's time-averaged bed.
  for (const char* name : kUnderDeck)
    for (const auto& t : times) csv += fmt::format(",{}_t{}s_m", name, t);
  csv += ",ensemble_member";      // m of an ensemble's member, else empty
  csv += axis_header(in) + "\n";  // the further axes' values, by their scene keys
  int not_ok = 0;
  std::vector<std::vector<std::string>> table;
  for (std::size_t i = 0; i < in.cases.size(); ++i) {
    const Case& k = in.cases[i];
    const CaseState& s = states[i];
    if (s.status != "ok") ++not_ok;
    using sph::apps::member, sph::apps::number_or_nan;
    const sph::apps::Json* sum = s.status == "ok" ? s.summary.get() : nullptr;
    const sph::apps::Json* at = member(sum, "max_scour_depth_m_at_time_s");
    const sph::apps::Json* deck = member(sum, "max_scour_under_deck_m_at_time_s");
    csv += fmt::format("{},{},{}", k.c.index, k.c.opening_height, k.c.sediment_density);
    std::vector<std::string> row = {fmt::format("{}", k.c.index),
                                    fmt::format("{:.3g}", k.c.opening_height),
                                    fmt::format("{}", k.c.sediment_density)};
    for (std::size_t q = 0; q < in.axes.size(); ++q) row.push_back(axis_label(in, k, q));
    for (const auto& t : times) {
      const double v = number_or_nan(member(at, t)), d = number_or_nan(member(deck, t));
      csv += "," + cell(v);
      row.push_back(std::isfinite(d) ? fmt::format("{:.2f}", 100 * d) : "-");
    }
    const double fin = number_or_nan(member(sum, "max_scour_depth_final_m"));
    csv += fmt::format(",{},{},{},{},{}", cell(fin), cell(s.runtime_s), s.status,
                       s.exit_code >= 0 ? fmt::format("{}", s.exit_code) : "", k.c.folder);
    const sph::apps::Json* mean = member(sum, "mean_scour_depth_m_before_time_s");
    for (const auto& t : times) csv += "," + cell(number_or_nan(member(mean, t)));
    for (const char* key : kUnderDeckKeys)
      for (const auto& t : times) csv += "," + cell(number_or_nan(member(member(sum, key), t)));
    csv += (k.c.member >= 0 ? fmt::format(",{}", k.c.member) : ",") + axis_cells(in, k) + "\n";
    row.push_back(std::isfinite(fin) ? fmt::format("{:.2f}", 100 * fin) : "-");
    row.push_back(std::isfinite(s.runtime_s) ? sph::format_duration(s.runtime_s) : "-");
    row.push_back(s.status == "failed" ? fmt::format("failed (exit {}), log {}", s.exit_code,
                                                     (f.final_dir(k) / "bridge_scour.log").string())
                                       : s.status);
    table.push_back(std::move(row));
  }
  sph::io::write_text_atomic((f.out / "sweep.csv").string(), csv);

  // sweep.json: what the sweep was, for the record (the cases' own folders hold the rest).
  sph::io::JsonObject sj;
  sj.set("program", "scour_sweep")
      .set("version", sph::io::version())
      .set("git_hash", sph::io::git_hash())
      .set("sweep_file", in.sweep_file)
      .set("scene", in.scene)
      .set("cases", static_cast<int>(in.cases.size()))
      .set("cases_ok", static_cast<int>(in.cases.size()) - not_ok);
  sph::apps::set_json(sj, "set", in.sets);
  sph::apps::Json axes = sph::apps::Json::array();
  for (const auto& a : in.axes) axes.push_back({{"key", a.key}, {"values", a.labels}});
  sph::apps::set_json(sj, "axes", axes);
  sph::apps::Json inflows = sph::apps::Json::object();  // the sweep file's 'inflows', by hb
  for (const Case& k : in.cases)
    if (!k.c.inflow.empty()) inflows[fmt::format("{}", k.c.opening_height)] = k.c.inflow;
  if (!inflows.empty()) sph::apps::set_json(sj, "inflows", inflows);
  sj.write((f.out / "sweep.json").string());

  std::vector<std::string> head = {"case", "hb [m]", "rho_s [kg/m^3]"};
  for (const auto& a : in.axes) head.push_back(a.key);
  for (const auto& t : times) head.push_back(fmt::format("t = {} s [cm]", t));
  head.insert(head.end(), {"final, window [cm]", "runtime", "status"});
  if (!in.quiet) {
    fmt::print(
        "scour_sweep: max scour depth under the deck (x = 0 ... L, the paper's measure; final: in "
        "the window -L ... 2L), {} of {} cases done ({})\n",
        in.cases.size() - static_cast<std::size_t>(not_ok), in.cases.size(),
        (f.out / "sweep.csv").string());
    // Right-aligned columns, the status (last) left-aligned.
    apps::print_table(head, table, {.right = true, .last_left = true});
  }
  write_ensemble(in, states, times, f);
  const std::vector<std::string> plot = {
      "/usr/bin/python3", sph::apps::resource_path("scripts/plot_sweep.py"), f.out.string()};
  if (sweep::run_quietly(plot) != 0)
    fmt::print(stderr, "scour_sweep: warning: plotting failed ({} {} {}); sweep.csv is written\n",
               plot[0], plot[1], plot[2]);
  else if (!in.quiet)
    fmt::print("  plots: {}, {}\n", (f.out / "scour_vs_hb.png").string(),
               (f.out / "scour_vs_rho.png").string());
  std::fflush(stdout);
  return not_ok;
}

}  // namespace sweep
