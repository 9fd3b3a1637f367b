// rough_channel: uniform open-channel flow over a fixed rough bed (configs/rough_channel.toml),
// periodic in x and driven by the body force g S, from rest to steady state, at H / dx = 10, 20
// and 40 with each eddy-viscosity closure; then the same channel over a sand bed held at rest
// (configs/rough_channel_sand.toml: k_s = 2.5 d50, the bed's log-law stress) with the mixing
// length. Measured over the last quarter of the run: the
// depth-mean velocity against Keulegan's U = u* (6.25 + 5.75 log10(H / k_s)), u* = sqrt(g H S),
// the velocity profile against the log law u = u*/kappa ln(30 z / k_s) between 0.1 H and 0.6 H,
// and the bed shear stress of the wall function against rho g H S (the momentum balance of a
// uniform flow). A closure whose flow runs past 1.5 U (no equilibrium near Keulegan's) is stopped
// there and reported so.
#include <algorithm>
#include <cmath>
#include <sph/rheology/log_law.hpp>

#include "../common/resources.hpp"
#include "validate_case.hpp"

namespace validate {

namespace {

const std::vector<int> kDepthOverDx = {10, 20, 40};
const std::vector<std::string> kClosures = {"mixing_length", "sps", "none"};
constexpr Real kSample = 0.5;                       // [s] between samples
constexpr Real kAverageShare = 0.25;                // the last quarter of the run is averaged
constexpr Real kRunaway = 1.5;                      // stop once U > 1.5 U_Keulegan
constexpr Real kProfileLo = 0.1, kProfileHi = 0.6;  // [H] the log-law band

struct Geometry {
  Real H = 0, L = 0, ks = 0, gS = 0, rho = 0;
  bool sand = false;  ///< a sand bed (the water is blocks[1]) instead of a rough floor
  Real u_star() const { return std::sqrt(gS * H); }
  Real keulegan() const { return sph::keulegan_velocity(u_star(), H, ks); }
};

Geometry geometry(const sph::SceneConfig& cfg) {
  Geometry g;
  const int water = cfg.phase_index("water"), sand = cfg.phase_index("sand");
  g.sand = sand >= 0;
  for (const auto& b : cfg.blocks)
    if (b.phase == "water") g.H = b.max[1] - b.min[1];
  g.L = cfg.domain.max[0] - cfg.domain.min[0];
  g.ks = g.sand ? 2.5 * cfg.phases.at(sand).grain_diameter : cfg.walls.at(0).roughness;
  g.gS = cfg.gravity[0];
  g.rho = water >= 0 ? cfg.phases.at(water).rho0 : 1000;
  return g;
}

std::vector<Scene> scenes(const Options& opt) {
  const std::string path = scene_path(opt, "rough_channel");
  std::vector<Scene> out;
  // The depth H of the scene file sets the spacings H / 10, 20, 40 (or --dx alone).
  const sph::SceneConfig base = load_case_scene(path, opt, {});
  const Geometry g = geometry(base);
  if (!(g.ks > 0) || !(g.gS > 0) || !base.domain.periodic_x)
    throw sph::ConfigError(base.source, "walls[0].roughness",
                           "rough_channel needs a periodic channel (domain.periodic_x = true) "
                           "driven along +x (gravity.g x > 0) over a rough floor "
                           "(walls[0].roughness > 0)");
  std::vector<Real> spacings;
  if (opt.dx > 0)
    spacings = {opt.dx};
  else
    for (int n : kDepthOverDx) spacings.push_back(g.H / n);
  for (Real dx : spacings)
    for (const auto& closure : kClosures) {
      Scene s;
      const long n = std::lround(g.H / dx);
      s.label = fmt::format("H/dx = {}, {}", n, closure);
      s.folder = fmt::format("H{}_{}", n, closure);
      s.parameter = dx;
      s.cfg = load_case_scene(
          path, opt,
          {"numerics.turbulence=\"" + closure + "\"", "discretisation.dx=" + shortest(dx)});
      require_phase(s.cfg, "water");
      out.push_back(std::move(s));
    }
  // The sand bed (its own scene file, next to the rough floor's), with the mixing length.
  const std::string sand_path = sph::apps::resource_path("configs/rough_channel_sand.toml");
  for (Real dx : spacings) {
    Scene s;
    const long n = std::lround(g.H / dx);
    s.label = fmt::format("H/dx = {}, sand bed", n);
    s.folder = fmt::format("H{}_sand", n);
    s.parameter = dx;
    s.cfg = load_case_scene(sand_path, opt, {"discretisation.dx=" + shortest(dx)});
    require_phase(s.cfg, "water");
    require_phase(s.cfg, "sand");
    out.push_back(std::move(s));
  }
  return out;
}

struct Result {
  std::string closure, bed;
  Real dx = 0, U = 0, tau_b = 0, profile_error = 0, end_time = 0, runaway_time = -1;
  long averaged = 0;
  bool ran_away = false;
  std::vector<Real> z, u;            // the averaged profile: bin centres above the bed [m], speed
  std::vector<Real> t_hist, U_hist;  // depth-mean velocity history
  RunResult run;
};

/// Depth-mean velocity [m/s] of the water, phase 0 (its mass-weighted mean speed along x).
Real depth_mean(const sph::Particles<2>& p) {
  Real mu = 0, m = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == 0) {
      mu += p.m[i] * p.v[i][0];
      m += p.m[i];
    }
  return m > 0 ? mu / m : 0;
}

/// The bed's mean shear stress [Pa]: the wall function's stress summed over the surface
/// particles (one per dx of bed: a rough floor's first layer, a sand bed's surface grains), per
/// length of bed.
Real bed_shear(const sph::Particles<2>& p, Real dx, Real L) {
  if (!p.has_bed_shear()) return 0;
  Real s = 0;
  for (Index i = 0; i < p.size(); ++i) s += p.tau_b[i];
  return s * dx / L;
}

void run(const Options& opt, const std::vector<Scene>& runs) {
  std::vector<Result> results;
  const Geometry g = geometry(runs.front().cfg);
  const sph::RoughLogLaw law{g.ks};
  for (const auto& s : runs) {
    Result r;
    r.closure = sph::to_string(s.cfg.numerics.turbulence);
    r.bed = geometry(s.cfg).sand ? "sand" : "rough_wall";
    r.dx = s.cfg.discretisation.dx;
    const Real end = s.cfg.time.end;
    const Real t_avg = end * (1 - kAverageShare);
    const int bins = static_cast<int>(std::lround(g.H / r.dx));
    std::vector<Real> su(bins, 0), sm(bins, 0);
    Real sU = 0, sT = 0;
    r.run = run_sampled(
        s, opt, opt.output + "/" + s.folder, kSample,
        [&](Real t, const sph::Particles<2>& p) {
          const Real U = depth_mean(p);
          r.t_hist.push_back(t);
          r.U_hist.push_back(U);
          r.end_time = t;
          if (U > kRunaway * g.keulegan()) {
            r.ran_away = true;
            if (r.runaway_time < 0) r.runaway_time = t;
          }
          if (t < t_avg - 1e-9) return;
          sU += U;
          sT += bed_shear(p, r.dx, g.L);
          ++r.averaged;
          for (Index i = 0; i < p.size(); ++i) {
            if (!p.is_fluid(i) || p.phase[i] != 0) continue;
            const int b = static_cast<int>(std::floor(p.x[i][1] / r.dx));
            if (b < 0 || b >= bins) continue;
            su[b] += p.m[i] * p.v[i][0];
            sm[b] += p.m[i];
          }
        },
        [&] { return r.ran_away; });
    if (r.averaged > 0) {
      r.U = sU / r.averaged;
      r.tau_b = sT / r.averaged;
    } else {  // ran away before the averaging window: its last state
      r.U = r.U_hist.empty() ? 0 : r.U_hist.back();
    }
    for (int b = 0; b < bins; ++b) {
      if (sm[b] <= 0) continue;
      const Real z = (b + 0.5) * r.dx;
      r.z.push_back(z);
      r.u.push_back(su[b] / sm[b]);
      if (z >= kProfileLo * g.H && z <= kProfileHi * g.H)
        r.profile_error =
            std::max(r.profile_error, std::abs(su[b] / sm[b] / law.velocity(g.u_star(), z) - 1));
    }
    if (r.averaged == 0) r.profile_error = std::numeric_limits<Real>::quiet_NaN();
    results.push_back(std::move(r));
  }

  // profiles.csv (one column pair per run) and history.csv
  {
    sph::io::CsvWriter csv(opt.output + "/profiles.csv",
                           {"run", "dx_m", "z_m", "u_m_per_s", "log_law_m_per_s"});
    for (std::size_t k = 0; k < results.size(); ++k)
      for (std::size_t b = 0; b < results[k].z.size(); ++b)
        csv.row({static_cast<Real>(k), results[k].dx, results[k].z[b], results[k].u[b],
                 law.velocity(g.u_star(), results[k].z[b])});
  }
  {
    sph::io::CsvWriter csv(opt.output + "/history.csv", {"run", "dx_m", "t_s", "U_m_per_s"});
    for (std::size_t k = 0; k < results.size(); ++k)
      for (std::size_t j = 0; j < results[k].t_hist.size(); ++j)
        csv.row({static_cast<Real>(k), results[k].dx, results[k].t_hist[j], results[k].U_hist[j]});
  }

  auto summary = summary_head("rough_channel", opt);
  summary.set("depth_m", g.H).set("roughness_m", g.ks).set("slope_times_g_m_per_s2", g.gS);
  summary.set("friction_velocity_m_per_s", g.u_star());
  summary.set("keulegan_velocity_m_per_s", g.keulegan());
  summary.set("bed_shear_momentum_balance_Pa", g.rho * g.gS * g.H);
  summary.set("reference",
              "Keulegan (1938): U / u* = 6.25 + 5.75 log10(H / k_s); the rough-wall log law u / u* "
              "= ln(30 z / k_s) / 0.41; tau_b = rho g H S (uniform flow)");
  sph::apps::Json items = sph::apps::Json::array();
  double wall = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const Result& r = results[k];
    sph::io::JsonObject o;
    o.set("folder", runs[k].folder).set("bed", r.bed).set("turbulence", r.closure);
    o.set("dx_m", r.dx);
    o.set("depth_over_dx", g.H / r.dx);
    o.set("depth_mean_velocity_m_per_s", r.U);
    o.set("keulegan_velocity_m_per_s", g.keulegan());
    o.set("velocity_error", r.U / g.keulegan() - 1);
    o.set("profile_max_error_0.1H_0.6H", r.profile_error);
    o.set("bed_shear_Pa", r.tau_b);
    o.set("bed_shear_error", r.tau_b / (g.rho * g.gS * g.H) - 1);
    o.set("averaged_samples", r.averaged);
    o.set("ran_away", r.ran_away).set("runaway_time_s", r.runaway_time);
    o.set("end_time_s", r.end_time).set("steps", r.run.steps);
    o.set("particles", static_cast<long>(r.run.particles)).set("wall_time_s", r.run.wall_time);
    o.set_raw("config", runs[k].cfg.resolved_json.empty() ? "{}" : runs[k].cfg.resolved_json);
    items.push_back(sph::apps::json_of(o));
    wall += r.run.wall_time;
  }
  summary.set("wall_time_s", wall);
  sph::apps::set_json(summary, "results", items);
  summary.write(opt.output + "/summary.json");

  fmt::print(
      "rough_channel: H = {} m, k_s = {} m, u* = {:.4f} m/s; Keulegan U = {:.3f} m/s, rho g H S = "
      "{:.2f} Pa; means over the last {:.0f}% of each run\n",
      shortest(g.H), shortest(g.ks), g.u_star(), g.keulegan(), g.rho * g.gS * g.H,
      100 * kAverageShare);
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : results)
    rows.push_back({fmt::format("{:.0f}", g.H / r.dx), r.bed, r.closure, fmt::format("{:.3f}", r.U),
                    fmt::format("{:+.1f}", 100 * (r.U / g.keulegan() - 1)),
                    fmt::format("{:.1f}", 100 * r.profile_error), fmt::format("{:.2f}", r.tau_b),
                    r.ran_away ? fmt::format("past 1.5 U at {:.1f} s", r.runaway_time) : "no",
                    fmt::format("{:.0f}", r.run.wall_time)});
  print_table({"H/dx", "bed", "turbulence", "U [m/s]", "vs Keulegan [%]", "profile max err [%]",
               "tau_b [Pa]", "ran away", "wall [s]"},
              rows);
  plot("rough_channel", opt);
}

}  // namespace

Case rough_channel_case() {
  return {"rough_channel",
          "uniform flow over a fixed rough bed, H/dx = 10, 20, 40, three closures: depth-mean "
          "velocity against Keulegan (1938), profile against the log law, bed shear against "
          "rho g H S",
          scenes, run};
}

}  // namespace validate
