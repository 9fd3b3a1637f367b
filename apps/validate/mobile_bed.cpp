// Dam breaks over a mobile bed: sampling, CSVs, summary and table (see mobile_bed.hpp).
#include "mobile_bed.hpp"

#include <algorithm>
#include <sph/diag/front.hpp>
#include <sph/scene/run.hpp>

namespace validate {

namespace {

const Real kNaN = std::numeric_limits<Real>::quiet_NaN();

/// The value at x of a binned profile (NaN outside or empty).
Real at(const std::vector<Real>& prof, Real bin, Real x) {
  const int k = static_cast<int>(std::floor(x / bin));
  return k >= 0 && k < static_cast<int>(prof.size()) ? prof[k] : kNaN;
}

/// The lowest finite value of a binned profile over [0, x_max).
Real lowest(const std::vector<Real>& prof, Real bin, Real x_max) {
  Real m = kNaN;
  for (std::size_t k = 0; k < prof.size() && (k + 1) * bin <= x_max + 1e-9; ++k)
    if (std::isfinite(prof[k]) && !(m <= prof[k])) m = prof[k];
  return m;
}

std::string time_tag(Real t) { return fmt::format("t{}s", shortest(t)); }

/// The front at the sample nearest to time t.
Real front_at(const MobileBedRun& r, Real t) {
  Real best = kNaN, dist = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (std::abs(r.t[k] - t) < dist) {
      dist = std::abs(r.t[k] - t);
      best = r.front[k];
    }
  return best;
}

}  // namespace

Real water_front(const sph::Particles<2>& p, Real x_gate, Real bin, int water, int sand,
                 Real lifted_y) {
  std::vector<Real> top;
  return sph::scan_front(
      p, sph::FrontScan{x_gate, bin},
      [&](Index i) { return p.phase[i] == water || (p.phase[i] == sand && p.x[i][1] > lifted_y); },
      top);
}

MobileBedSpec mobile_bed_spec(const sph::SceneConfig& cfg, std::vector<Real> times) {
  const sph::BlockConfig *bed = nullptr, *water = nullptr;
  for (const auto& b : cfg.blocks) {
    if (!bed && b.phase == "sand") bed = &b;
    if (!water && b.phase == "water") water = &b;
  }
  if (!bed || !water)
    throw sph::ConfigError(cfg.source, "blocks",
                           "this validation case needs a [[blocks]] entry of phase \"sand\" (the "
                           "bed) and one of phase \"water\" (the reservoir)");
  MobileBedSpec s;
  s.x_gate = water->max[0];
  s.floor_y = bed->min[1];
  s.hb = bed->max[1] - bed->min[1];
  s.h0 = water->max[1] - bed->max[1];
  s.x_end = cfg.walls.empty() ? cfg.domain.max[0] : cfg.walls[0].max[0];
  s.bed_x_end = bed->max[0];
  s.profile_times = std::move(times);
  return s;
}

std::vector<Real> profile_times(const MobileBedSpec& spec, Real t_end) {
  std::vector<Real> out;
  for (Real t : spec.profile_times)
    if (t <= t_end + 1e-9) out.push_back(t);
  if (out.empty() || std::abs(out.back() - t_end) > 1e-9) out.push_back(t_end);
  return out;
}

MobileBedRun run_mobile_bed(const Scene& scene, const Options& opt, const MobileBedSpec& spec,
                            const std::string& run_dir, const std::string& csv_dir,
                            const Sampler& extra) {
  const auto& cfg = scene.cfg;
  const int water = require_phase(cfg, "water"), sand = require_phase(cfg, "sand");
  const Real dx = cfg.discretisation.dx;
  MobileBedRun r;
  r.bin = spec.bin_dx * dx;
  r.nbins = static_cast<int>(std::ceil(spec.x_end / r.bin - 1e-9));
  const auto times = profile_times(spec, cfg.time.end);
  std::size_t next_profile = 0;
  bool first = true;
  sph::prepare_output_dir(csv_dir, true);  // DIR or a sub-folder of it, checked already
  sph::io::CsvWriter front(csv_dir + "/front.csv", {"time_s", "front_x_m", "ritter_x_m"});
  r.run = run_sampled(scene, opt, run_dir, spec.interval, [&](Real t, const sph::Particles<2>& p) {
    if (first) {
      first = false;
      r.m0 = phase_mass(p, cfg.phases.size());
    }
    r.m1 = phase_mass(p, cfg.phases.size());
    r.t.push_back(t);
    r.front.push_back(
        water_front(p, spec.x_gate, r.bin, water, sand, spec.floor_y + spec.hb + dx / 2));
    front.row({t, r.front.back(), ritter_front(spec, t)});  // as it goes: a killed run keeps it
    if (next_profile < times.size() && t >= times[next_profile] - 1e-9) {
      r.profile_t.push_back(times[next_profile++]);
      r.surface.push_back(
          top_profile(p, 0, r.bin, r.nbins, dx, [&](int ph) { return ph == water || ph == sand; }));
      r.bed.push_back(top_profile(p, 0, r.bin, r.nbins, dx, [&](int ph) { return ph == sand; }));
    }
    if (extra) extra(t, p);
  });
  return r;
}

void write_profiles_csv(const std::string& dir, const MobileBedRun& r) {
  std::vector<std::string> cols = {"x_m"};
  for (Real t : r.profile_t) {
    cols.push_back("surface_" + time_tag(t) + "_m");
    cols.push_back("bed_" + time_tag(t) + "_m");
  }
  sph::io::CsvWriter prof(dir + "/profiles.csv", cols);
  for (int k = 0; k < r.nbins; ++k) {
    std::vector<Real> row = {(k + 0.5) * r.bin};
    for (std::size_t j = 0; j < r.profile_t.size(); ++j) {
      row.push_back(r.surface[j][k]);
      row.push_back(r.bed[j][k]);
    }
    prof.row(row);
  }
}

sph::io::JsonObject mobile_bed_summary(const Scene& scene, const MobileBedSpec& spec,
                                       const MobileBedRun& r) {
  const auto& cfg = scene.cfg;
  sph::io::JsonObject o;
  o.set("dx_m", cfg.discretisation.dx).set("x_gate_m", spec.x_gate).set("h0_m", spec.h0);
  o.set("bed_thickness_m", spec.hb).set("floor_y_m", spec.floor_y);
  o.set("bed_top_m", spec.floor_y + spec.hb).set("profile_bin_m", r.bin);
  o.set("profile_x_end_m", spec.x_end).set("bed_x_end_m", spec.bed_x_end);
  sph::apps::Json profiles = sph::apps::Json::array();
  for (std::size_t j = 0; j < r.profile_t.size(); ++j) {
    const Real t = r.profile_t[j];
    sph::io::JsonObject q;
    q.set("time_s", t);
    q.set("front_x_m", front_at(r, t));
    q.set("ritter_x_m", ritter_front(spec, t));
    q.set("surface_at_gate_m", at(r.surface[j], r.bin, spec.x_gate));
    q.set("bed_at_gate_m", at(r.bed[j], r.bin, spec.x_gate));
    q.set("lowest_bed_m", lowest(r.bed[j], r.bin, spec.bed_x_end));
    q.set("deepest_erosion_m", spec.floor_y + spec.hb - lowest(r.bed[j], r.bin, spec.bed_x_end));
    profiles.push_back(sph::apps::json_of(q));
  }
  sph::apps::set_json(o, "profiles", profiles);
  sph::apps::Json phases = sph::apps::Json::array();
  for (std::size_t k = 0; k < cfg.phases.size(); ++k) {
    sph::io::JsonObject q;
    q.set("phase", cfg.phases[k].name);
    q.set("particles_initial", r.m0.count[k]).set("particles_final", r.m1.count[k]);
    q.set("mass_initial_kg_per_m", r.m0.mass[k]).set("mass_final_kg_per_m", r.m1.mass[k]);
    q.set("mass_conserved", r.m0.mass[k] == r.m1.mass[k] && r.m0.count[k] == r.m1.count[k]);
    phases.push_back(sph::apps::json_of(q));
  }
  sph::apps::set_json(o, "mass", phases);
  o.set("end_time_s", r.run.end_time).set("steps", r.run.steps);
  o.set("particles", static_cast<long>(r.run.particles)).set("wall_time_s", r.run.wall_time);
  o.set("snapshots", r.run.snapshots);
  o.set_raw("config", cfg.resolved_json.empty() ? "{}" : cfg.resolved_json);
  return o;
}

void print_mobile_bed_table(const MobileBedSpec& spec, const MobileBedRun& r) {
  auto num = [](Real v, const char* f = "{:.3f}") {
    return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
  };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t j = 0; j < r.profile_t.size(); ++j) {
    const Real t = r.profile_t[j];
    const Real lo = lowest(r.bed[j], r.bin, spec.bed_x_end);
    rows.push_back({num(t, "{:.2f}"), num(front_at(r, t)), num(ritter_front(spec, t)),
                    num(at(r.surface[j], r.bin, spec.x_gate)),
                    num(at(r.bed[j], r.bin, spec.x_gate)), num(lo),
                    num(spec.floor_y + spec.hb - lo)});
  }
  print_table({"t [s]", "front x_f [m]", "Ritter [m]", "surface at gate [m]", "bed at gate [m]",
               "lowest bed [m]", "deepest erosion [m]"},
              rows);
}

}  // namespace validate
