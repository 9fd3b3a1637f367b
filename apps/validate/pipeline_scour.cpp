// pipeline_scour: scour below a pipeline lying on a sand bed in a steady current, Mao (1986)
// (configs/pipeline_scour.toml, docs/pipeline_scour.md). Measured every 0.1 s: the scour depth S
// below the pipe's bottom (the deepest point of the contiguous bed within 2 D of the pipe) and the
// depth and velocity of the current 2 D inside the inflow; the bed profiles at 11, 18 and 25 s.
// Compared with Mao's S/D(t) curve and bed profiles as digitised by the SedFoam developers.
#include "pipeline_scour.hpp"

#include <filesystem>
#include <sph/io/text_output.hpp>
#include <sph/scene/lattice.hpp>

#include "bridge/diagnostics.hpp"
#include "common/resources.hpp"

namespace validate {

namespace {

const Real kNaN = std::numeric_limits<Real>::quiet_NaN();
const std::vector<Real> kProfileTimes = {11, 18, 25};  // [s] Mao's profiles
const Real kSampleInterval = 0.1;                      // [s]

std::string time_tag(Real t) { return fmt::format("t{}s", shortest(t)); }

/// The value of a discretisation key: --dx, else the last --set of it, else the scene's.
Real setting(const Options& opt, const std::string& key, Real scene_value) {
  Real v = scene_value;
  for (const auto& s : opt.sets)
    if (s.rfind(key + "=", 0) == 0) v = std::strtod(s.c_str() + key.size() + 1, nullptr);
  return v > 0 ? v : scene_value;
}

std::vector<Scene> scenes(const Options& opt) {
  const std::string path = scene_path(opt, "pipeline_scour");
  // The scene as written (its own dx), to fit the walls under the buffers to the dx of the run.
  const sph::SceneConfig as_written = sph::load_scene_config(path);
  const Real dx =
      opt.dx > 0 ? opt.dx : setting(opt, "discretisation.dx", as_written.discretisation.dx);
  const Real h_over_dx =
      setting(opt, "discretisation.h_over_dx", as_written.discretisation.h_over_dx);
  Scene s;
  s.folder = "run";
  s.cfg = load_case_scene(path, opt, fit_walls_to_buffers(as_written, dx, h_over_dx));
  require_phase(s.cfg, "water");
  require_phase(s.cfg, "sand");
  pipe_spec(s.cfg);  // the pipe, the bed and the inflow exist
  return {std::move(s)};
}

/// The profile times of a run: Mao's up to the end, then the end time if it is not one of them.
std::vector<Real> profile_times(Real t_end) {
  std::vector<Real> out;
  for (Real t : kProfileTimes)
    if (t <= t_end + 1e-9) out.push_back(t);
  if (out.empty() || std::abs(out.back() - t_end) > 1e-9) out.push_back(t_end);
  return out;
}

/// What one run measured.
struct PipeRun {
  std::vector<PipeSample> history;
  std::vector<Real> profile_t;
  std::vector<sph::BedProfile> profiles;
  RunResult run;
  PhaseMass m0, m_end;  ///< per phase, at the first and the last sample
};

PipeRun run_pipe(const Scene& scene, const Options& opt, const PipeSpec& spec) {
  const auto& cfg = scene.cfg;
  const int water = require_phase(cfg, "water"), sand = require_phase(cfg, "sand");
  const Real dx = cfg.discretisation.dx;
  const auto times = profile_times(cfg.time.end);
  sph::BedProfileOptions bo;
  bo.y_floor = spec.bed_bottom;
  sph::BedProfile bed;
  sph::BedProfileWorkspace ws;
  PipeRun r;
  bool first = true;
  std::size_t next_profile = 0;
  sph::io::CsvWriter csv(opt.output + "/scour_history.csv",
                         {"time_s", "scour_depth_m", "scour_over_D", "scour_x_m", "section_depth_m",
                          "section_velocity_m_per_s", "sand_particles"});
  r.run = run_sampled(scene, opt, opt.output + "/" + scene.folder, kSampleInterval,
                      [&](Real t, const sph::Particles<2>& p) {
                        r.m_end = phase_mass(p, cfg.phases.size());
                        if (first) r.m0 = r.m_end;
                        first = false;
                        sph::bed_profile(p, sand, spec.bed_from, spec.bed_to, dx, bed, ws, bo);
                        const sph::MaxScour m = pipe_scour(bed, spec);
                        const auto sec = bridge::section(p, water, spec.section_x(), dx);
                        PipeSample q{t, m.depth, m.x, sec.depth, sec.velocity, r.m_end.count[sand]};
                        r.history.push_back(q);
                        csv.row({t, q.scour, q.scour / spec.diameter, q.scour_x, q.section_depth,
                                 q.section_velocity, static_cast<Real>(q.sand_particles)});
                        if (next_profile < times.size() && t >= times[next_profile] - 1e-9) {
                          r.profile_t.push_back(times[next_profile++]);
                          r.profiles.push_back(bed);
                        }
                      });
  return r;
}

/// The model's S/D at time t (the nearest sample within half an interval), NaN if none.
Real model_s_over_d(const PipeRun& r, const PipeSpec& spec, Real t) {
  for (const auto& q : r.history)
    if (std::abs(q.t - t) <= kSampleInterval / 2 + 1e-9) return q.scour / spec.diameter;
  return kNaN;
}

/// rms of model - data S/D at the data's times within the run [-] and how many there were.
std::pair<Real, int> curve_rms(const PipeRun& r, const PipeSpec& spec, const MaoData& mao) {
  std::vector<Real> t, s;
  for (const auto& q : r.history) {
    t.push_back(q.t);
    s.push_back(q.scour / spec.diameter);
  }
  Real sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < mao.t.size(); ++k) {
    const Real m = interpolate(t, s, mao.t[k]);
    if (!std::isfinite(m)) continue;
    sum += (m - mao.s_over_d[k]) * (m - mao.s_over_d[k]);
    ++n;
  }
  return {n ? std::sqrt(sum / n) : kNaN, n};
}

/// Mao's profile at time t: its points (x, y), sorted by x.
std::vector<std::pair<Real, Real>> mao_profile(const MaoData& mao, Real t) {
  std::vector<std::pair<Real, Real>> pts;
  for (std::size_t k = 0; k < mao.profile_t.size(); ++k)
    if (std::abs(mao.profile_t[k] - t) < 1e-9) pts.push_back({mao.profile_x[k], mao.profile_y[k]});
  std::sort(pts.begin(), pts.end());
  return pts;
}

/// rms of model - data bed height [m] at the data's points (the model's columns interpolated),
/// and the deepest data point's S/D.
std::pair<Real, Real> profile_rms(const sph::BedProfile& b, const PipeSpec& spec,
                                  const std::vector<std::pair<Real, Real>>& pts) {
  std::vector<Real> x, y;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.has_bed(k)) {
      x.push_back(b.x[k]);
      y.push_back(b.y_bed[k]);
    }
  Real sum = 0, lowest = kNaN;
  int n = 0;
  for (const auto& [px, py] : pts) {
    if (!(py >= lowest)) lowest = py;
    const Real m = interpolate(x, y, px);
    if (!std::isfinite(m)) continue;
    sum += (m - py) * (m - py);
    ++n;
  }
  return {n ? std::sqrt(sum / n) : kNaN, (spec.pipe_bottom() - lowest) / spec.diameter};
}

void write_profiles_csv(const std::string& dir, const PipeRun& r) {
  std::vector<std::string> cols = {"x_m"};
  for (Real t : r.profile_t) cols.push_back("bed_" + time_tag(t) + "_m");
  sph::io::CsvWriter csv(dir + "/bed_profiles.csv", cols);
  if (r.profiles.empty()) return;
  for (std::size_t k = 0; k < r.profiles[0].size(); ++k) {
    std::vector<Real> row = {r.profiles[0].x[k]};
    for (const auto& b : r.profiles) row.push_back(b.y_bed[k]);
    csv.row(row);
  }
}

/// Mean section velocity and depth over the second half of the run.
std::pair<Real, Real> section_mean(const PipeRun& r) {
  Real u = 0, h = 0;
  int n = 0;
  const Real t_end = r.history.empty() ? 0 : r.history.back().t;
  for (const auto& q : r.history)
    if (q.t >= t_end / 2) {
      u += q.section_velocity;
      h += q.section_depth;
      ++n;
    }
  return {n ? u / n : kNaN, n ? h / n : kNaN};
}

void run(const Options& opt, const std::vector<Scene>& runs) {
  const Scene& s = runs.at(0);
  const auto& cfg = s.cfg;
  const PipeSpec spec = pipe_spec(cfg);
  const MaoData mao = read_mao_data(sph::apps::resource_path("data/reference"));
  if (mao.t.empty())
    fmt::print(stderr, "validate: warning: Mao's data {}: no comparison\n", mao.source);
  const PipeRun r = run_pipe(s, opt, spec);
  write_profiles_csv(opt.output, r);

  // Mass: inside + out + removed - in = initial, per phase (the run's open-boundary and removal
  // totals; inside at the first and the last sample, which is the end of the run).
  auto summary = summary_head("pipeline_scour", opt);
  summary.set("reference",
              "Mao (1986), PhD thesis, Tech. Univ. Denmark (ISVA Series Paper 39): S/D(t) and bed "
              "profiles at 11, 18, 25 s, digitised by the SedFoam developers "
              "(data/reference/README.md)");
  summary.set("reference_data", mao.source);
  summary.set("dx_m", cfg.discretisation.dx).set("pipe_diameter_m", spec.diameter);
  summary.set("pipe_center_x_m", spec.x_pipe).set("pipe_center_y_m", spec.y_pipe);
  summary.set("initial_bed_m", spec.bed_top).set("scour_window_half_width_m", spec.window());
  summary.set("inflow_velocity_m_per_s", spec.inflow_velocity);
  summary.set("inflow_depth_m", spec.inflow_depth).set("section_x_m", spec.section_x());
  const auto [u_mean, h_mean] = section_mean(r);
  summary.set("section_velocity_second_half_mean_m_per_s", u_mean);
  summary.set("section_depth_second_half_mean_m", h_mean);
  sph::apps::Json mass = sph::apps::Json::array();
  // Per-phase totals of the run; empty when nothing crossed a boundary or was removed.
  const auto total = [](const std::vector<Real>& v, std::size_t k) {
    return k < v.size() ? v[k] : Real(0);
  };
  for (std::size_t k = 0; k < cfg.phases.size(); ++k) {
    const std::string n = cfg.phases[k].name;
    sph::io::JsonObject q;
    const Real m0 = r.m0.mass.at(k), inside = r.m_end.mass.at(k);
    const Real in = total(r.run.mass_in, k), out = total(r.run.mass_out, k);
    const Real removed = total(r.run.removed_mass, k);
    q.set("phase", n).set("initial_kg_per_m", m0).set("final_kg_per_m", inside);
    q.set("in_kg_per_m", in).set("out_kg_per_m", out).set("removed_kg_per_m", removed);
    q.set("balance_relative_error", (inside + out + removed - in - m0) / m0);
    mass.push_back(sph::apps::json_of(q));
  }
  sph::apps::set_json(summary, "mass", mass);
  const int sand = cfg.phase_index("sand");
  summary.set("sand_particles_initial", r.m0.count.empty() ? 0L : r.m0.count[sand]);
  summary.set("sand_particles_final", r.m_end.count.empty() ? 0L : r.m_end.count[sand]);

  const auto [rms, n_rms] = curve_rms(r, spec, mao);
  summary.set("s_over_d_rms_error", rms).set("s_over_d_rms_points", n_rms);
  sph::apps::Json at_times = sph::apps::Json::array();
  std::vector<std::vector<std::string>> rows;
  auto num = [](Real v, const char* f = "{:.3f}") {
    return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
  };
  for (std::size_t j = 0; j < r.profile_t.size(); ++j) {
    const Real t = r.profile_t[j];
    const Real model = model_s_over_d(r, spec, t), curve = interpolate(mao.t, mao.s_over_d, t);
    const auto [prms, deepest] = profile_rms(r.profiles[j], spec, mao_profile(mao, t));
    sph::io::JsonObject q;
    q.set("time_s", t).set("s_over_d", model).set("mao_curve_s_over_d", curve);
    q.set("mao_profile_deepest_s_over_d", deepest).set("profile_rms_error_m", prms);
    q.set("profile_rms_error_over_D", prms / spec.diameter);
    at_times.push_back(sph::apps::json_of(q));
    rows.push_back(
        {num(t, "{:.1f}"), num(model), num(curve), num(deepest), num(prms * 1000, "{:.1f}")});
  }
  sph::apps::set_json(summary, "at_times", at_times);
  const Real sim = r.run.end_time - cfg.time.start;
  summary.set("end_time_s", r.run.end_time).set("steps", r.run.steps);
  summary.set("particles", static_cast<long>(r.run.particles)).set("wall_time_s", r.run.wall_time);
  summary.set("wall_s_per_simulated_s", sim > 0 ? r.run.wall_time / sim : kNaN);
  summary.set("run_folder", s.folder);
  summary.set_raw("config", cfg.resolved_json.empty() ? "{}" : cfg.resolved_json);
  summary.write(opt.output + "/summary.json");

  fmt::print(
      "pipeline_scour: dx = {} m, {} particles, {} steps to t = {} s in {:.0f} s wall time "
      "({:.0f} s per simulated s)\n",
      shortest(cfg.discretisation.dx), r.run.particles, r.run.steps, shortest(r.run.end_time),
      r.run.wall_time, sim > 0 ? r.run.wall_time / sim : kNaN);
  print_table({"t [s]", "S/D model", "S/D Mao curve", "S/D Mao profile", "profile rms [mm]"}, rows);
  fmt::print(
      "S/D rms error against Mao's curve: {} over {} points; current at x = {} m: {} m/s, "
      "{} m deep (set {} m/s, {} m)\n",
      num(rms), n_rms, shortest(spec.section_x()), num(u_mean), num(h_mean),
      shortest(spec.inflow_velocity), shortest(spec.inflow_depth));
  plot("pipeline_scour", opt);
}

}  // namespace

Case pipeline_scour_case() {
  return {"pipeline_scour",
          "Mao (1986) scour below a pipeline on a sand bed in a steady current: S/D(t) and bed "
          "profiles at 11, 18, 25 s",
          scenes, run};
}

}  // namespace validate
