// The files of a run folder and the progress line (see sph/scene/run_folder.hpp).
#include <fmt/core.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>
#include <sph/io/hdf5_snapshot.hpp>
#include <sph/io/provenance.hpp>
#include <sph/io/xdmf.hpp>
#include <sph/scene/probe_output.hpp>
#include <sph/scene/run_folder.hpp>

namespace sph {

namespace fs = std::filesystem;

std::string format_duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

RunFolder::RunFolder(const SceneConfig& cfg, const std::string& dir,
                     const std::string& command_line, Index particles, const RunFolderState* resume)
    : cfg_(cfg), dir_(dir) {
  run_.set("program", "libsph").set("version", io::version()).set("git_hash", io::git_hash());
  run_.set("scene", cfg.source).set("command_line", command_line);
  run_.set("threads", omp_get_max_threads()).set("particles", static_cast<long>(particles));
  io::set_provenance(run_);  // host, start time, CPU, compiler, build flags
  run_.set("completed", false);
  if (resume) run_.set("resumed", true);
  run_.set_raw("config", cfg.resolved_json.empty() ? "{}" : cfg.resolved_json);
  run_.write((fs::path(dir_) / "run.json").string());

  // Time series: one row per `timeseries_interval` of simulated time (0: every step).
  std::vector<std::string> cols = {"time_s",   "step",      "dt_s",
                                   "dt_limit", "particles", "fluid_particles"};
  for (const auto& ph : cfg.phases) cols.push_back("mass_" + ph.name + "_kg_per_m");
  for (const char* c :
       {"momentum_x_kg_per_s", "momentum_y_kg_per_s", "kinetic_energy_J_per_m",
        "potential_energy_J_per_m", "max_speed_m_per_s", "rho_min_kg_per_m3", "rho_max_kg_per_m3"})
    cols.push_back(c);
  if (cfg.diagnostics.front) cols.push_back("front_x_m");
  if (cfg.numerics.implicit_viscosity())
    for (const char* c : {"viscous_iterations", "viscous_residual", "viscous_unknowns"})
      cols.push_back(c);
  if (cfg.checks.outside == OutsideAction::remove) {
    for (const char* side : {"x_min", "x_max", "y_min", "y_max"})
      cols.push_back(std::string("removed_through_") + side);
    for (const auto& ph : cfg.phases) cols.push_back("removed_mass_" + ph.name + "_kg_per_m");
  }
  if (!cfg.open_boundaries.empty()) {
    for (const char* way : {"in", "out"})
      for (const auto& ph : cfg.phases)
        cols.push_back(fmt::format("mass_{}_{}_kg_per_m", way, ph.name));
    cols.push_back("entered_particles");
    cols.push_back("left_particles");
  }
  removals_.mass.assign(cfg.phases.size(), 0);
  const std::string ts = (fs::path(dir_) / "timeseries.csv").string();
  xdmf_ = std::make_unique<io::XdmfSeries>((fs::path(dir_) / "snapshots.xdmf").string());
  const std::string probes = (fs::path(dir_) / "probes.csv").string();
  if (!resume) {
    ts_ = std::make_unique<io::CsvWriter>(ts, cols);
    if (!cfg.probes.empty()) probes_ = std::make_unique<ProbeOutput>(cfg, probes);
    return;
  }
  if (!cfg.probes.empty())
    probes_ = std::make_unique<ProbeOutput>(cfg, probes, resume->probes_bytes, resume->probe_next);
  ts_ = std::make_unique<io::CsvWriter>(ts, cols, resume->timeseries_bytes);
  snap_ = resume->snapshots;
  started_ = resume->started;
  next_row_ = resume->next_row;
  next_out_ = resume->next_out;
  last_snapshot_time_ = resume->last_snapshot_time;
  snapshot_times_ = resume->snapshot_times;
  snapshot_sizes_ = resume->snapshot_sizes;
  if (resume->removals.mass.size() == removals_.mass.size()) removals_ = resume->removals;
}

RunFolderState RunFolder::state() const {
  RunFolderState s;
  s.snapshots = snap_;
  s.started = started_;
  s.next_row = next_row_;
  s.next_out = next_out_;
  s.last_snapshot_time = last_snapshot_time_;
  s.timeseries_bytes = ts_->bytes();
  s.snapshot_times = snapshot_times_;
  s.snapshot_sizes = snapshot_sizes_;
  s.removals = removals_;
  if (probes_) {
    s.probes_bytes = probes_->bytes();
    s.probe_next = probes_->next();
  }
  return s;
}

void RunFolder::reindex_snapshots(const Particles<2>& p) {
  if (snapshot_times_.empty()) return;
  const auto views = p.registry().output_views();
  for (std::size_t k = 0; k < snapshot_times_.size(); ++k)
    xdmf_->add(fmt::format("snapshot_{:06d}.h5", k), snapshot_times_[k], snapshot_sizes_[k], views,
               k + 1 == snapshot_times_.size());
}

void RunFolder::update_record(const std::function<void(io::JsonObject&)>& add) {
  add(run_);
  run_.write((fs::path(dir_) / "run.json").string());
}

RunFolder::~RunFolder() = default;

void RunFolder::row(const StepState& s, const Particles<2>& p) {
  const auto b = fluid_budget(p, cfg_.phases.size(), Vec2(cfg_.gravity));
  std::vector<std::string> cells = {fmt::format("{:.9g}", s.time), fmt::format("{}", s.step),
                                    fmt::format("{:.6g}", s.dt),   to_string(s.limit),
                                    fmt::format("{}", p.size()),   fmt::format("{}", b.fluid)};
  // With open boundaries the balance inside + out - in = initial is checked to round-off: all
  // the digits.
  const bool open = !cfg_.open_boundaries.empty();
  for (Real m : b.mass)
    cells.push_back(open ? fmt::format("{:.17g}", m) : fmt::format("{:.12g}", m));
  for (Real v :
       {b.momentum[0], b.momentum[1], b.kinetic, b.potential, b.max_speed, b.rho_min, b.rho_max})
    cells.push_back(fmt::format("{:.9g}", v));
  if (cfg_.diagnostics.front) {
    const Real start = cfg_.blocks.empty() ? cfg_.domain.min[0] : cfg_.blocks[0].min[0];
    const Real bin = cfg_.diagnostics.front_bin * cfg_.discretisation.dx;
    cells.push_back(fmt::format("{:.6g}", front_position(p, start, bin)));
  }
  if (cfg_.numerics.implicit_viscosity()) {
    cells.push_back(fmt::format("{}", s.viscous.iterations));
    cells.push_back(fmt::format("{:.3e}", s.viscous.residual));
    cells.push_back(fmt::format("{}", s.viscous.unknowns));
  }
  if (cfg_.checks.outside == OutsideAction::remove) {
    for (long c : removals_.by_side) cells.push_back(fmt::format("{}", c));
    for (Real m : removals_.mass) cells.push_back(fmt::format("{:.17g}", m));
  }
  if (!cfg_.open_boundaries.empty()) {
    for (const auto* masses : {&s.mass_in, &s.mass_out})
      for (std::size_t k = 0; k < cfg_.phases.size(); ++k)
        cells.push_back(fmt::format("{:.17g}", k < masses->size() ? (*masses)[k] : 0.0));
    cells.push_back(fmt::format("{}", s.entered));
    cells.push_back(fmt::format("{}", s.left));
  }
  ts_->row_text(cells);
}

void RunFolder::snapshot(const StepState& s, const Particles<2>& p) {
  if (!cfg_.output.snapshots) return;
  last_snapshot_time_ = s.time;
  const std::string name = fmt::format("snapshot_{:06d}.h5", snap_++);
  const auto views = p.registry().output_views();
  io::write_snapshot((fs::path(dir_) / name).string(), s.time, s.step, p.size(), views,
                     cfg_.phase_names());
  snapshot_times_.push_back(s.time);
  snapshot_sizes_.push_back(p.size());
  xdmf_->add(name, s.time, p.size(), views);
}

bool RunFolder::record(const StepState& s, const Particles<2>& p) {
  if (probes_) probes_->record(s.time, p);
  if (!started_) {  // the initial state: a snapshot and a row, then the cadences start
    started_ = true;
    snapshot(s, p);
    row(s, p);
    next_out_ = cfg_.time.start + cfg_.time.output_interval;
    next_row_ = cfg_.time.start + cfg_.time.timeseries_interval;
    return true;
  }
  if (s.time >= next_row_ - 1e-12) {  // timeseries_interval = 0: every step
    row(s, p);
    const Real every = cfg_.time.timeseries_interval;
    if (every > 0)
      while (next_row_ <= s.time + 1e-12) next_row_ += every;
  }
  if (s.time >= next_out_ - 1e-12) {
    snapshot(s, p);
    while (next_out_ <= s.time + 1e-12) next_out_ += cfg_.time.output_interval;
    return true;
  }
  return false;
}

void RunFolder::finish(const StepState& s, const Particles<2>& p,
                       const std::function<void(io::JsonObject&)>& add) {
  if (last_snapshot_time_ != s.time) snapshot(s, p);  // the final state is always on disk
  run_.set("completed", true);
  if (cfg_.numerics.implicit_viscosity()) {
    const ViscousTotals& v = s.viscous_totals;
    run_.set("viscous_solves", v.solves).set("viscous_iterations", v.iterations);
    run_.set("viscous_iterations_max", static_cast<long>(v.max_iterations));
    run_.set(
        "viscous_iterations_per_step",
        v.solves > 0 ? static_cast<double>(v.iterations) / static_cast<double>(v.solves) : 0.0);
  }
  if (add) add(run_);
  run_.write((fs::path(dir_) / "run.json").string());
}

ProgressLine::ProgressLine(Real t_start, Real t_end, double interval, bool enabled,
                           std::string label, bool wall_time)
    : t_start_(t_start),
      t_end_(t_end),
      interval_(interval),
      enabled_(enabled),
      label_(std::move(label)),
      wall_time_(wall_time),
      t0_(clock::now()),
      last_(t0_) {}

void ProgressLine::update(const StepState& s) {
  if (!enabled_) return;
  if (step0_ < 0) step0_ = s.step - 1;  // the first update follows the first step
  const auto now = clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  const double el = std::chrono::duration<double>(now - t0_).count();
  // The share done is the run's (from t = 0, whatever leg this is); the ETA extrapolates this
  // leg's rate, so a resumed run neither shows 0% at 12 s nor counts the legs before it.
  const double frac = (s.time - t_start_) / (t_end_ - t_start_);
  const double done = t_end_ > 0 ? s.time / t_end_ : frac;
  fmt::print(stderr,
             "  {}t = {:.4f} s of {:.4f} s ({:4.1f}%)  step {}  dt = {:.2e} s ({})  {:.0f} "
             "steps/s  {}ETA {}\n",
             label_, s.time, t_end_, 100 * done, s.step, s.dt, to_string(s.limit),
             (s.step - step0_) / el, wall_time_ ? "wall " + format_duration(el) + "  " : "",
             format_duration(el * (1 - frac) / std::max(frac, 1e-9)));
}

}  // namespace sph
