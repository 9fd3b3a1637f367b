// bridge_scour: scour under a submerged bridge deck after a dam break (the seed paper's
// sections 4-5), one case with every diagnostic the paper reports and more.
//   bridge_scour [--config FILE] [--output DIR] [--set key=value ...] [--dx DX] [--threads N]
//                [--end-time T] [--sample-interval S] [--overwrite] [--resume] [--max-steps N]
//                [--record-section X] [-q]
// Writes into DIR: the run folder (snapshots, XDMF, timeseries.csv, run.json, run.log: the
// console), scour_history.csv, profiles.csv, bed_shear.csv, deck_field_tT.csv, summary.json, PNG
// plots (scripts/plot_bridge.py) and, with --record-section X, section.csv. docs/bridge.md
// describes every output.
// Exit codes: sph::exit_code, 0 ... 6, listed by --help (4 also: mass not exact, a particle lost).
#include <fmt/core.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <sph/diag/bed_profile.hpp>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>
#include <sph/diag/wall_force.hpp>
#include <sph/io/text_output.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/builder.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sph/scene/simulation.hpp>

#include "bridge/diagnostics.hpp"
#include "bridge/report_grid.hpp"
#include "bridge/scour_table.hpp"
#include "common/bridge_template.hpp"
#include "common/command_line.hpp"
#include "common/json.hpp"
#include "common/resources.hpp"

namespace {

using sph::Index;
using sph::Real;
using sph::Vec2;

/// [s] The window of the mean scour before each reporting time: the instantaneous maximum
/// jumps by centimetres between samples (single bed columns under the surge).
constexpr Real kMeanWindow = 1.0;

struct Options {
  std::string config = sph::apps::resource_path("configs/bridge_scour.toml");
  std::string output = "out/bridge_scour";
  std::vector<std::string> sets;
  int threads = 0;
  double end_time = -1, dx = -1;  ///< [s], [m]; < 0: the scene's
  double sample = 0.05;           ///< [s] between diagnostic samples
  bool overwrite = false, quiet = false;
  bool resume = false;  ///< continue the run in `output` from its newest valid checkpoint
  long max_steps = -1;  ///< stop with a checkpoint once this many steps are taken (-1: no limit)
  /// [m] --record-section: the section whose depth and velocity history is written to
  /// section.csv, the inflow table of a near-field run (NaN: none)
  double record_section = std::nan("");
  std::string command_line;
};

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void request_stop(int) { stop_requested = 1; }

using bridge::extend_report;
using bridge::initial_bed_level;
using bridge::kReportTimes;
using bridge::kSlots;
using bridge::ReportGrid;
using bridge::Sample;
using bridge::scour_window;
using bridge::section;
using bridge::SectionState;
using bridge::wave_front;
using bridge::Window;
using sph::phase_mass;  // sorted sum, independent of the particle order

template <class K>
int run(const sph::SceneConfig& cfg, const Options& opt, const K& kernel) {
  using clock = std::chrono::steady_clock;
  const auto t_wall0 = clock::now();
  const sph::apps::BridgeConfig b = sph::apps::bridge_config(cfg);
  const int water = cfg.phase_index(b.water_phase), sand = cfg.phase_index(b.sediment_phase);
  const Real dx = cfg.discretisation.dx;
  sph::Simulation<2, K> sim(cfg, kernel);
  auto& p = sim.particles();
  const std::int32_t deck = sph::wall_group(cfg, 1);
  Index n0 = p.size(), fluid0 = 0;
  for (Index i = 0; i < p.size(); ++i) fluid0 += p.is_fluid(i);
  // The sections: half a deck length upstream of the deck, under its middle, and the recorded.
  const Real x_upstream = -b.deck_length / 2, x_under = b.deck_length / 2;
  const bool recording = std::isfinite(opt.record_section);
  std::vector<Real> scratch;
  Real m_water0 = phase_mass(p, water, scratch), m_sand0 = phase_mass(p, sand, scratch);

  const Window win = scour_window(b), deck_x = bridge::deck_range(b);
  sph::BedProfileOptions bopt;
  bopt.y_floor = -b.bed_thickness;
  sph::BedProfile bed;
  sph::BedProfileWorkspace ws;
  std::vector<Real> front_top;
  // The scour reference: the initial bed surface as measured (the template's bed top is y = 0,
  // but the lattice fills only whole rows of dx: the measured top is then lower by the remainder).
  Real y0 = 0;
  // Bed shear: the traction of the water on the sediment per 2 dx column, averaged over the
  // samples of each window between reporting times.
  const Real shear_bin = 2 * dx;
  const auto shear_n = static_cast<std::size_t>(std::ceil((b.x_end() - b.x_start()) / shear_bin));
  std::vector<Vec2> traction(shear_n);
  // Reporting times: the paper's within the run, and the end of the run if it is not one.
  const ReportGrid grid(cfg.time.start, cfg.time.end);
  const std::vector<Real>& report = grid.times;
  const std::size_t paper_reports = std::min(report.size(), std::size(kReportTimes));
  // The time-averaged diagnostics accumulate in a slot per paper time, whether the run reaches
  // it or not, and one for the end of the run: the same slots for every time.end, so that a run
  // extended with --resume to a later time.end continues exactly as the longer run.
  std::vector<std::vector<Real>> shear_avg(kSlots, std::vector<Real>(shear_n, 0));
  std::vector<int> shear_samples(kSlots, 0);
  std::vector<std::vector<Real>> profiles;  // y_bed at t = 0 and at each reporting time
  // The bed profile averaged over the kMeanWindow before each reporting time.
  std::vector<sph::BedProfileMean> bed_mean(kSlots);
  std::vector<Sample> history;

  const std::vector<std::string> hist_cols = {"time_s",
                                              "max_scour_m",
                                              "x_max_scour_m",
                                              "columns_without_bed",
                                              "deck_drag_N_per_m",
                                              "deck_lift_N_per_m",
                                              "front_x_m",
                                              "mass_water_kg_per_m",
                                              "mass_sand_kg_per_m",
                                              "depth_upstream_m",
                                              "velocity_upstream_m_per_s",
                                              "depth_under_deck_m",
                                              "velocity_under_deck_m_per_s",
                                              "max_scour_under_deck_m",
                                              "x_max_scour_under_deck_m"};
  const std::string hist_path = opt.output + "/scour_history.csv";
  std::unique_ptr<sph::io::CsvWriter> hist;

  const auto sample = [&]() {
    sim.compute_rates();  // the state's pressure, wall state and viscosity at exactly this time
    sph::bed_profile(p, sand, b.x_start(), b.x_end(), dx, bed, ws, bopt);
    if (history.empty()) {
      y0 = initial_bed_level(bed, win);
      for (auto& m : bed_mean) m.sum.assign(bed.size(), 0);  // one grid for the checkpoint
    }
    const sph::MaxScour ms = sph::max_scour(bed, y0, win.from, win.to);
    const sph::MaxScour md = sph::max_scour(bed, y0, deck_x.from, deck_x.to);
    // The wall function of the evaluation just made (rough walls, the bed's log-law stress).
    const auto* wf = sim.model().wall_function() ? &sim.wall_function() : nullptr;
    const Vec2 f = sph::wall_force(sim.grid(), p, sim.kernel(), sim.model(), deck, wf);
    const Sample s{sim.time(),
                   ms.depth,
                   ms.x,
                   f[0],
                   f[1],
                   wave_front(p, b, dx, water, front_top),
                   phase_mass(p, water, scratch),
                   phase_mass(p, sand, scratch),
                   ms.no_bed,
                   section(p, water, x_upstream, dx),
                   section(p, water, x_under, dx),
                   recording ? section(p, water, opt.record_section, dx) : SectionState{},
                   md.depth,
                   md.x};
    history.push_back(s);
    hist->row({s.t, s.max_scour, s.x_max_scour, static_cast<double>(s.no_bed), s.drag, s.lift,
               s.front, s.mass_water, s.mass_sand, s.upstream.depth, s.upstream.velocity,
               s.under_deck.depth, s.under_deck.velocity, s.deck_scour, s.x_deck_scour});
    // Time-averaged bed shear over the window that ends at the next reporting time.
    sph::interphase_traction(sim.grid(), p, sim.kernel(), sim.model(), water, sand, b.x_start(),
                             shear_bin, traction, wf);
    for (std::size_t j = 0; j < kSlots; ++j) {
      if (!grid.used(j)) continue;
      if (s.t > grid.from[j] + 1e-9 && s.t <= grid.to[j] + 1e-9) {
        for (std::size_t k = 0; k < shear_n; ++k) shear_avg[j][k] += traction[k][0];
        ++shear_samples[j];
      }
      if (s.t >= grid.to[j] - kMeanWindow - 1e-9 && s.t <= grid.to[j] + 1e-9)
        bed_mean[j].add(bed, bopt.y_floor);
    }
    if (history.size() == 1) profiles.push_back(bed.y_bed);  // the initial bed
    for (Real t : report)
      if (std::abs(s.t - t) < 1e-9) {
        profiles.push_back(bed.y_bed);
        bridge::write_deck_field(opt.output + fmt::format("/deck_field_t{}.csv", t), p, b);
      }
  };

  // Checkpoints: the driver's (particles, run folder) and the time-averaged diagnostics and the
  // history, so a resumed run continues every output bit for bit.
  using Sim = sph::Simulation<2, K>;
  sph::Observer<Sim> obs;
  obs.sample = [&](Sim&) { sample(); };
  obs.save = [&](sph::io::CheckpointData& d) {
    d.put("bridge.n0", n0);
    d.put("bridge.fluid0", fluid0);
    d.put("bridge.m_water0", m_water0);
    d.put("bridge.m_sand0", m_sand0);
    d.put("bridge.y0", y0);
    d.put_vector("bridge.history", history);
    std::vector<Real> flat;
    for (const auto& pr : profiles) flat.insert(flat.end(), pr.begin(), pr.end());
    d.put("bridge.profiles", profiles.size());
    d.put_vector("bridge.profiles_flat", flat);
    flat.clear();
    for (const auto& a : shear_avg) flat.insert(flat.end(), a.begin(), a.end());
    d.put_vector("bridge.shear_avg", flat);
    d.put_vector("bridge.shear_samples", shear_samples);
    flat.clear();
    std::vector<int> mean_samples;
    for (const auto& m : bed_mean) {
      flat.insert(flat.end(), m.sum.begin(), m.sum.end());
      mean_samples.push_back(m.samples);
    }
    d.put_vector("bridge.bed_mean_flat", flat);
    d.put_vector("bridge.bed_mean_samples", mean_samples);
    d.put("bridge.history_bytes", hist->bytes());
    d.put("bridge.end_time", cfg.time.end);
  };
  obs.restore = [&](const sph::io::CheckpointData& d) {
    n0 = d.get<Index>("bridge.n0");
    fluid0 = d.get<Index>("bridge.fluid0");
    m_water0 = d.get<Real>("bridge.m_water0");
    m_sand0 = d.get<Real>("bridge.m_sand0");
    y0 = d.get<Real>("bridge.y0");
    history = d.get_vector<Sample>("bridge.history");
    const auto np = d.get<std::size_t>("bridge.profiles");
    const auto flat = d.get_vector<Real>("bridge.profiles_flat");
    const std::size_t cols = np ? flat.size() / np : 0;
    for (std::size_t r = 0; r < np; ++r)
      profiles.emplace_back(flat.begin() + static_cast<long>(r * cols),
                            flat.begin() + static_cast<long>((r + 1) * cols));
    const auto avg = d.get_vector<Real>("bridge.shear_avg");
    if (avg.size() != shear_avg.size() * shear_n)
      throw std::runtime_error("checkpoint '" + d.source + "': bed shear of another report grid");
    for (std::size_t r = 0; r < shear_avg.size(); ++r)
      std::copy_n(avg.begin() + static_cast<long>(r * shear_n), shear_n, shear_avg[r].begin());
    shear_samples = d.get_vector<int>("bridge.shear_samples");
    const auto mean_flat = d.get_vector<Real>("bridge.bed_mean_flat");
    const auto mean_samples = d.get_vector<int>("bridge.bed_mean_samples");
    if (mean_samples.size() != bed_mean.size())
      throw std::runtime_error("checkpoint '" + d.source + "': mean bed of another report grid");
    const std::size_t mean_cols = mean_flat.size() / bed_mean.size();
    for (std::size_t r = 0; r < bed_mean.size(); ++r) {
      bed_mean[r].sum.assign(mean_flat.begin() + static_cast<long>(r * mean_cols),
                             mean_flat.begin() + static_cast<long>((r + 1) * mean_cols));
      bed_mean[r].samples = mean_samples[r];
    }
    // A longer time.end: checked (and the end slot set) before any output is touched.
    extend_report(d, grid, sim.time(), kMeanWindow, profiles, shear_avg.back(),
                  shear_samples.back(), bed_mean.back(), opt.output);
    hist = std::make_unique<sph::io::CsvWriter>(hist_path, hist_cols,
                                                d.get<long>("bridge.history_bytes"));
  };
  if (!opt.resume) hist = std::make_unique<sph::io::CsvWriter>(hist_path, hist_cols);
  sph::DriveOptions dopt;
  dopt.program = "bridge_scour";
  dopt.output_dir = opt.output;
  dopt.command_line = opt.command_line;
  dopt.resume = opt.resume;
  dopt.max_steps = opt.max_steps;
  dopt.stop = &stop_requested;
  dopt.progress = !opt.quiet;
  dopt.progress_label = "bridge_scour: ";
  dopt.sample_interval = opt.sample;
  dopt.exact_times = report;     // the samples land exactly on the reporting times
  dopt.final_checkpoint = true;  // a run to extend with --resume --end-time
  const sph::RunSummary run = sph::drive(sim, cfg, dopt, {obs});
  if (run.stopped) {
    fmt::print(stderr,
               "bridge_scour: stopped at step {}, t = {:.9g} s ({}); checkpoint {}; continue "
               "with --resume\n",
               run.steps, run.end_time, stop_requested ? "signal" : "--max-steps", run.checkpoint);
    return sph::exit_code::stopped;
  }
  const double wall = std::chrono::duration<double>(clock::now() - t_wall0).count();
  // Cost of this call: a resumed run counts the simulated time since the resume.
  const Real per_sim_s = wall / std::max(sim.time() - Real(run.start_time), Real(1e-12));

  // profiles.csv: bed surface and scour depth at each reporting time.
  {
    std::vector<std::string> cols{"x_m", "y_bed_t0s_m"};
    for (std::size_t r = 0; r + 1 < profiles.size(); ++r)
      cols.push_back(fmt::format("y_bed_t{}s_m", report[r]));
    for (std::size_t r = 0; r + 1 < profiles.size(); ++r)  // the time-averaged beds after them
      cols.push_back(fmt::format("y_bed_mean_to_t{}s_m", report[r]));
    sph::io::CsvWriter f(opt.output + "/profiles.csv", cols);
    for (std::size_t c = 0; c < bed.size(); ++c) {
      std::vector<double> row{bed.x[c]};
      for (const auto& pr : profiles) row.push_back(pr[c]);
      for (std::size_t r = 0; r + 1 < profiles.size(); ++r) {
        const sph::BedProfileMean& m = bed_mean[grid.slot[r]];
        row.push_back(m.samples ? m.sum[c] / m.samples : NAN);
      }
      f.row(row);
    }
  }
  // section.csv (--record-section): the inflow table of a near-field run. An inflow takes no
  // backward velocity: negative values (a reflected wave) are written as 0.
  if (recording) {
    sph::io::CsvWriter f(opt.output + "/section.csv", {"time_s", "depth_m", "velocity_m_per_s"});
    for (const Sample& h : history)
      f.row({h.t, std::max(h.recorded.depth, 1e-6), std::max(h.recorded.velocity, 0.0)});
  }
  // bed_shear.csv: the traction's x component averaged over each window [Pa].
  {
    std::vector<std::string> cols{"x_m"};
    for (std::size_t r = 0; r < report.size(); ++r)
      cols.push_back(fmt::format("tau_bed_mean_to_t{}s_Pa", report[r]));
    sph::io::CsvWriter f(opt.output + "/bed_shear.csv", cols);
    for (std::size_t c = 0; c < shear_n; ++c) {
      std::vector<double> row{b.x_start() + (static_cast<Real>(c) + 0.5) * shear_bin};
      for (std::size_t r = 0; r < report.size(); ++r) {
        const std::size_t j = grid.slot[r];
        row.push_back(shear_samples[j] ? shear_avg[j][c] / shear_samples[j] : std::nan(""));
      }
      f.row(row);
    }
  }

  // summary.json and the table.
  const auto at = [&](Real t) -> const Sample* {
    for (const auto& s : history)
      if (std::abs(s.t - t) < 1e-9) return &s;
    return nullptr;
  };
  Real drag_max = 0, lift_max = -1e300, lift_min = 1e300, t_drag = 0;
  for (const auto& s : history) {
    if (std::abs(s.drag) > std::abs(drag_max)) {
      drag_max = s.drag;
      t_drag = s.t;
    }
    lift_max = std::max(lift_max, s.lift);
    lift_min = std::min(lift_min, s.lift);
  }
  // Mass and particles: what is inside, plus what left (open boundaries, [checks] removals),
  // minus what entered, is what there was. Without open boundaries or removals, exactly.
  const Real m_water = phase_mass(p, water, scratch), m_sand = phase_mass(p, sand, scratch);
  std::vector<Real> m_in(cfg.phases.size(), 0), m_out(cfg.phases.size(), 0);
  long entered = 0, left = 0;
  for (const auto& c : sim.open_boundaries().counters()) {
    for (std::size_t k = 0; k < m_in.size(); ++k) {
      m_in[k] += c.mass_in[k];
      m_out[k] += c.mass_out[k];
    }
    entered += c.entered;
    left += c.left;
  }
  for (std::size_t k = 0; k < run.removed_mass.size(); ++k) m_out[k] += run.removed_mass[k];
  const bool through = entered + left + run.removed > 0;
  const Real balance_water = m_water + m_out[water] - m_in[water] - m_water0,
             balance_sand = m_sand + m_out[sand] - m_in[sand] - m_sand0;
  const Real balance = std::max(std::abs(balance_water), std::abs(balance_sand)) /
                       (m_water0 + m_sand0 + m_in[water]);
  const bool mass_exact = through ? balance <= 1e-12 : m_water == m_water0 && m_sand == m_sand0;
  Index fluid = 0;
  for (Index i = 0; i < p.size(); ++i) fluid += p.is_fluid(i);
  const Index lost = fluid0 + entered - left - run.removed - fluid;
  sph::io::JsonObject j;
  j.set("program", "bridge_scour")
      .set("completed", true)
      .set("version", sph::io::version())
      .set("git_hash", sph::io::git_hash())
      .set("command_line", opt.command_line)
      .set("scene", cfg.source)
      .set("dx_m", dx)
      .set("particles", static_cast<long>(n0))
      .set("particles_lost", static_cast<long>(lost))
      .set("end_time_s", sim.time())
      .set("steps", sim.steps())
      .set("wall_time_s", wall)
      .set("wall_time_total_s", run.wall_time_before + wall)  // NaN (null): an old checkpoint's
      .set("threads", omp_get_max_threads())
      .set("wall_time_per_simulated_second_s", per_sim_s)
      .set("resumed_from_time_s", run.resumed_from >= 0 ? run.start_time : 0.0)
      .set("opening_height_m", b.opening_height)
      .set("sediment_density_kg_per_m3", cfg.phases[sand].rho0)
      .set("scour_window_m", fmt::format("[{}, {}]", win.from, win.to))
      .set("initial_bed_level_m", y0)
      .set("near_field_m", b.near_field)
      .set("inflow", b.near_field > 0 ? b.inflow : std::string("none"))
      .set("mass_conserved_exactly", mass_exact)
      .set("mass_balance_relative_error", balance)
      .set("mass_in_water_kg_per_m", m_in[water])
      .set("mass_out_water_kg_per_m", m_out[water])
      .set("mass_out_sand_kg_per_m", m_out[sand])
      .set("particles_entered", entered)
      .set("particles_left", left)
      .set("particles_removed", run.removed)
      .set("section_upstream_x_m", x_upstream)
      .set("section_under_deck_x_m", x_under)
      .set("mass_water_kg_per_m", m_water)
      .set("mass_sand_kg_per_m", m_sand)
      .set("deck_drag_peak_N_per_m", drag_max)
      .set("deck_drag_peak_time_s", t_drag)
      .set("deck_lift_max_N_per_m", lift_max)
      .set("deck_lift_min_N_per_m", lift_min);
  // The scour at each reporting time: under the deck (the paper's quantity) and in the window.
  sph::BedProfile mean_bed;
  std::vector<bridge::ReportScour> rs(report.size());
  for (std::size_t r = 0; r < report.size(); ++r) {
    const Sample* s = at(report[r]);
    bed_mean[grid.slot[r]].mean(bed, mean_bed);
    rs[r] = {s ? s->deck_scour : Real(NAN),
             bridge::mean_before(history, report[r], kMeanWindow,
                                 [](const Sample& h) { return h.deck_scour; }),
             sph::max_scour(mean_bed, y0, deck_x.from, deck_x.to).depth,
             s ? s->max_scour : Real(NAN),
             bridge::mean_before(history, report[r], kMeanWindow,
                                 [](const Sample& h) { return h.max_scour; }),
             sph::max_scour(mean_bed, y0, win.from, win.to).depth};
  }
  // Keyed by the report time as written in the paper ("1.8", "5"); NaN is written as null.
  const auto by_time = [&](const char* key, auto value) {
    sph::apps::Json o = sph::apps::Json::object();
    for (std::size_t r = 0; r < paper_reports && report[r] == kReportTimes[r]; ++r)
      o[fmt::format("{}", report[r])] = value(rs[r]);
    sph::apps::set_json(j, key, o);
  };
  by_time("max_scour_depth_m_at_time_s", [](const auto& x) { return x.window_max; });
  j.set("mean_scour_window_s", kMeanWindow);
  by_time("mean_scour_depth_m_before_time_s", [](const auto& x) { return x.window_mean; });
  by_time("time_averaged_scour_depth_m_at_time_s", [](const auto& x) { return x.window_profile; });
  j.set("scour_under_deck_m", fmt::format("[{}, {}]", deck_x.from, deck_x.to));
  by_time("max_scour_under_deck_m_at_time_s", [](const auto& x) { return x.deck_max; });
  by_time("mean_scour_under_deck_m_before_time_s", [](const auto& x) { return x.deck_mean; });
  by_time("time_averaged_scour_under_deck_m_at_time_s",
          [](const auto& x) { return x.deck_profile; });
  const Sample& last = history.back();
  const bridge::ReportScour& fin = rs.back();  // the last report is the end of the run
  j.set("max_scour_depth_final_m", last.max_scour).set("x_max_scour_final_m", last.x_max_scour);
  j.set("mean_scour_depth_final_m", fin.window_mean);
  j.set("max_scour_under_deck_final_m", last.deck_scour)
      .set("x_max_scour_under_deck_final_m", last.x_deck_scour)
      .set("mean_scour_under_deck_final_m", fin.deck_mean)
      .set("time_averaged_scour_under_deck_final_m", fin.deck_profile)
      .set("time_averaged_scour_depth_final_m", fin.window_profile);
  j.write(opt.output + "/summary.json");

  fmt::print(
      "bridge_scour: {} particles (dx = {} m), {} steps to t = {:.3g} s in {}{} ({:.3g} s "
      "of wall time per simulated second)\n",
      n0, dx, sim.steps(), sim.time(), sph::format_duration(wall),
      run.resumed_from < 0 ? std::string()
      : std::isfinite(run.wall_time_before)
          ? fmt::format(" since the resume at t = {:.3g} s, {} in all", run.start_time,
                        sph::format_duration(run.wall_time_before + wall))
          : fmt::format(" since the resume at t = {:.3g} s", run.start_time),
      per_sim_s);
  bridge::print_scour_table(deck_x, win, kMeanWindow, report, paper_reports, rs, last);
  fmt::print("  deck drag peak {:.3g} N/m at t = {:.2f} s; lift {:.3g} ... {:.3g} N/m\n", drag_max,
             t_drag, lift_min, lift_max);
  if (through)
    fmt::print(
        "  mass balance (inside + out - in - initial): {:.1e} of the mass ({}); particles lost: "
        "{} (entered {}, left {}, removed {})\n",
        balance, mass_exact ? "round-off" : "NOT round-off", lost, entered, left, run.removed);
  else
    fmt::print("  mass conserved exactly: {}; particles lost: {}\n", mass_exact ? "yes" : "NO",
               lost);
  if (recording)
    fmt::print(
        "  section x = {} m recorded: {}/section.csv (the inflow table of a near field: "
        "--set bridge.inflow=...)\n",
        opt.record_section, opt.output);
  fmt::print("  outputs in {}\n", opt.output);
  if (cfg.time.end < kReportTimes[std::size(kReportTimes) - 1])
    fmt::print(
        "  (the paper reports up to 20 s: --set time.end=20; docs/bridge.md gives the "
        "cost)\n");
  return mass_exact && lost == 0 ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"libsph: scour under a submerged bridge deck after a dam break (seed section 4)"};
  Options opt;
  app.add_option("--config,-c", opt.config, "scene file with a [bridge] table")
      ->capture_default_str();
  app.add_option("--output,-o", opt.output, "output folder")->capture_default_str();
  app.add_option("--set", opt.sets, "override a scene key, e.g. --set bridge.opening_height=0.3");
  app.add_option("--threads", opt.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--end-time", opt.end_time, "override time.end [s]");
  app.add_option("--sample-interval", opt.sample, "time between diagnostic samples [s]")
      ->check(CLI::Range(1e-4, 100.0))
      ->capture_default_str();
  auto* over = app.add_flag("--overwrite", opt.overwrite, "write into a non-empty output folder");
  app.add_flag("--resume", opt.resume,
               "continue the run in --output from its newest valid checkpoint, appending to "
               "every output")
      ->excludes(over);
  app.add_option("--max-steps", opt.max_steps,
                 "stop with a checkpoint once the run has taken N steps (exit code 5)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--record-section", opt.record_section,
                 "write the water depth and velocity history at x [m] to section.csv, the inflow "
                 "table of a near-field run (bridge.near_field, bridge.inflow)")
      ->check(CLI::Range(-1e4, 1e4));
  app.add_flag("--quiet,-q", opt.quiet, "no progress lines");
  sph::add_dx_shorthand(app, opt.dx);
  sph::add_version_flag(app);
  app.footer(sph::exit_code_footer());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(app, e, "bridge_scour");
  }
  opt.command_line = sph::joined_command_line(argc, argv);
  sph::add_dx_override(opt.sets, opt.dx);
  if (opt.end_time >= 0) opt.sets.push_back(fmt::format("time.end={:.17g}", opt.end_time));
  sph::SceneConfig cfg;
  sph::apps::BridgeConfig bridge;
  try {
    cfg = sph::apps::load_app_scene(opt.config, opt.sets);
    bridge = sph::apps::bridge_config(cfg);
    if (!bridge.enabled)
      throw sph::ConfigError(cfg.source, "bridge",
                             "bridge_scour needs a scene with a [bridge] table (see "
                             "configs/bridge_scour.toml)");
    sph::apps::add_deck_probes(cfg, bridge, opt.sample);
    // A scene too large for this machine is a scene error, before the output folder exists.
    sph::check_scene_fits(cfg);
    for (const std::string& ph : {bridge.water_phase, bridge.sediment_phase})
      if (cfg.phase_index(ph) < 0)
        throw sph::ConfigError(
            cfg.source, "bridge",
            "the [bridge] table names phase \"" + ph + "\", which is not defined in [phases]");
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "bridge_scour: error: {}\n", e.what());
    return sph::exit_code::scene;
  }
  try {
    if (opt.resume)
      sph::check_resume_dir(opt.output);
    else
      sph::prepare_output_dir(opt.output, opt.overwrite);
  } catch (const std::exception& e) {
    fmt::print(stderr, "bridge_scour: error: {}\n", e.what());
    return sph::exit_code::output;
  }
  const auto log = sph::start_run_log(opt.output, opt.resume, "bridge_scour");  // until the end
  if (!log) return sph::exit_code::output;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  int rc = 0;
  try {
    fmt::print("bridge_scour: {} -> {} (hb = {} m, rho_s = {} kg/m^3, dx = {} m, to t = {} s)\n",
               opt.config, opt.output, bridge.opening_height,
               cfg.phases[cfg.phase_index(bridge.sediment_phase)].rho0, cfg.discretisation.dx,
               cfg.time.end);
    const auto thin = sph::apps::deck_thickness_warning(bridge, cfg.discretisation.dx, 2 * cfg.h());
    if (!thin.empty()) fmt::print(stderr, "bridge_scour: warning: {}\n", thin);
    rc = sph::with_kernel<2>(cfg.discretisation.kernel, cfg.h(),
                             [&](const auto& W) { return run(cfg, opt, W); });
  } catch (const sph::NumericalFailure& e) {
    fmt::print(stderr, "bridge_scour: error: {}\n", e.what());
    return sph::exit_code::numerical;
  } catch (const std::exception& e) {
    fmt::print(stderr, "bridge_scour: error: {}\n", e.what());
    return sph::exit_code::run;
  }
  if (rc == 0) {
    const std::string cmd = fmt::format("/usr/bin/python3 {}/scripts/plot_bridge.py {} > /dev/null",
                                        sph::apps::resource_dir().string(), opt.output);
    if (std::system(cmd.c_str()) != 0)
      fmt::print(stderr, "bridge_scour: warning: plotting failed ({}); the data are written\n",
                 cmd);
    else
      fmt::print(
          "  plots: {}/scour_profiles.png, scour_history.png, bed_shear.png, "
          "deck_field_t*.png, deck_force.png, deck_pressure.png\n",
          opt.output);
  }
  return rc;
}
