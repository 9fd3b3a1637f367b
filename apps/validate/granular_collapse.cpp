// granular_collapse: dry sand columns of aspect ratio a = H0/L0 = 0.5, 1 and 2 collapsing on a
// rough floor (configs/granular_collapse.toml), run to rest. Measured: the runout
// (L_inf - L0)/L0 and the final height H_inf/L0, against the 2D scaling laws of Lube et al.
// (2005) and Lajeunesse et al. (2005): 1.2 a for short columns, 1.9 a^(2/3) for tall ones.
#include <algorithm>
#include <sph/diag/conservation.hpp>
#include <sph/diag/front.hpp>

#include "validate_case.hpp"

namespace validate {

namespace {

constexpr Real kL0 = 0.1;           // [m] column length
constexpr Real kEnd = 1.2;          // [s] at rest by then (rms speed < 1% of sqrt(g H0))
constexpr Real kCap = 2000;         // [Pa s] viscosity cap: the deposit stops (docs/validation.md)
constexpr Real kDefaultDx = 0.004;  // [m] L0/25: the coarsest with all three inside the laws
const std::vector<Real> kAspect = {0.5, 1.0, 2.0};
constexpr Real kSample = 0.05;   // [s] between rest checks
constexpr Real kRest = 0.0025;   // at rest: rms speed below 0.25% of sqrt(g H0) ...
constexpr int kRestSamples = 3;  // ... at 3 samples in a row (0.1 s)

Real law_short(Real a) { return 1.2 * a; }
Real law_tall(Real a) { return 1.9 * std::pow(a, 2.0 / 3.0); }

std::vector<Scene> scenes(const Options& opt) {
  const std::string path = scene_path(opt, "granular_collapse");
  std::vector<Scene> out;
  for (Real a : kAspect) {
    // The tank reaches 1.5 times the larger law's runout past the column and 2 cm above it, in a
    // domain with room for the wall band (up to 0.1 m thick).
    const Real hi = std::max(law_short(a), law_tall(a));
    const Real tank_x = std::ceil((kL0 * (1 + 1.5 * hi)) / 0.05) * 0.05;
    const Real tank_y = a * kL0 + 0.02;
    Scene s;
    s.label = "a = " + shortest(a);
    s.folder = "a_" + shortest(a);
    s.parameter = a;
    s.cfg = load_case_scene(
        path, opt,
        {fmt::format("title=\"Granular collapse, a = {}\"", shortest(a)),
         fmt::format("blocks[0].max=[{}, {}]", shortest(kL0), shortest(a * kL0)),
         fmt::format("walls[0].max=[{}, {}]", shortest(tank_x), shortest(tank_y)),
         "domain.min=[-0.1, -0.1]",
         fmt::format("domain.max=[{}, {}]", shortest(tank_x + 0.1), shortest(tank_y + 0.1)),
         fmt::format("phases.sand.viscosity_cap={}", shortest(kCap)),
         fmt::format("time.end={}", shortest(kEnd))},
        kDefaultDx);
    require_phase(s.cfg, "sand");
    out.push_back(std::move(s));
  }
  return out;
}

struct Result {
  Real a = 0, runout = 0, H_inf = 0, rms_speed = 0, tank_x = 0;
  bool at_rest = false;
  PhaseMass m0, m1;
  RunResult run;
  std::vector<Real> profile;
};

void run(const Options& opt, const std::vector<Scene>& runs) {
  const Real dx = runs.front().cfg.discretisation.dx;
  const Real bin = 2 * dx;
  Real x_max = 0;
  for (const auto& s : runs) x_max = std::max(x_max, s.cfg.walls.at(0).max[0]);
  const int nbins = static_cast<int>(std::ceil(x_max / bin - 1e-9));
  std::vector<Result> results;
  for (const auto& s : runs) {
    Result r;
    r.a = s.parameter;
    r.tank_x = s.cfg.walls.at(0).max[0];
    const std::size_t phases = s.cfg.phases.size();
    // Sampled every 0.05 s; at rest (and stopped) once the rms speed has stayed below kRest
    // sqrt(g H0) for kRestSamples samples in a row, else at the end time.
    const Real rest_speed = kRest * std::sqrt(-s.cfg.gravity[1] * r.a * kL0);
    int quiet_samples = 0;
    bool first = true;
    r.run = run_sampled(
        s, opt, opt.output + "/" + s.folder, kSample,
        [&](Real t, const sph::Particles<2>& p) {
          r.m1 = phase_mass(p, phases);
          if (first) r.m0 = r.m1;
          first = false;
          r.runout = (sph::leading_particle_x(p, 2 * dx) + dx / 2 - kL0) / kL0;
          r.H_inf = 0;
          for (Index i = 0; i < p.size(); ++i)
            if (p.is_fluid(i) && p.x[i][0] < dx) r.H_inf = std::max(r.H_inf, p.x[i][1] + dx / 2);
          const auto b = sph::fluid_budget(p, phases, sph::Vec2(s.cfg.gravity));
          Real mass = 0;
          for (Real m : b.mass) mass += m;
          r.rms_speed = std::sqrt(2 * b.kinetic / mass);
          quiet_samples = t > s.cfg.time.start && r.rms_speed < rest_speed ? quiet_samples + 1 : 0;
          r.at_rest = quiet_samples >= kRestSamples;
          r.profile = top_profile(p, 0, bin, nbins, dx, [](int) { return true; });
        },
        [&] { return r.at_rest; });
    results.push_back(std::move(r));
  }

  // runout.csv and profiles.csv
  {
    sph::io::CsvWriter csv(opt.output + "/runout.csv", {"a", "runout", "law_1.2a", "law_1.9a23",
                                                        "inside_envelope", "H_inf/L0"});
    for (const auto& r : results) {
      const Real lo = std::min(law_short(r.a), law_tall(r.a)),
                 hi = std::max(law_short(r.a), law_tall(r.a));
      csv.row({r.a, r.runout, law_short(r.a), law_tall(r.a),
               r.runout >= lo && r.runout <= hi ? 1.0 : 0.0, r.H_inf / kL0});
    }
  }
  {
    std::vector<std::string> cols = {"x_m"};
    for (const auto& r : results) cols.push_back("height_a" + shortest(r.a) + "_m");
    sph::io::CsvWriter csv(opt.output + "/profiles.csv", cols);
    for (int k = 0; k < nbins; ++k) {
      std::vector<Real> row = {(k + 0.5) * bin};
      for (const auto& r : results) row.push_back(r.profile[k]);
      csv.row(row);
    }
  }

  // summary.json
  auto summary = summary_head("granular_collapse", opt);
  summary.set("L0_m", kL0).set("dx_m", dx).set("profile_bin_m", bin);
  summary.set("reference",
              "Lube et al. (2005), Lajeunesse et al. (2005): (L_inf - L0)/L0 = 1.2 a (short "
              "columns), 1.9 a^(2/3) (tall columns); envelope = [min, max] of the two laws");
  sph::apps::Json items = sph::apps::Json::array();
  double wall = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const Real lo = std::min(law_short(r.a), law_tall(r.a)),
               hi = std::max(law_short(r.a), law_tall(r.a));
    sph::io::JsonObject o;
    o.set("a", r.a).set("folder", runs[k].folder);
    o.set("runout", r.runout).set("law_1.2a", law_short(r.a)).set("law_1.9a23", law_tall(r.a));
    o.set("envelope_min", lo).set("envelope_max", hi);
    o.set("inside_envelope", r.runout >= lo && r.runout <= hi);
    o.set("H_inf_over_L0", r.H_inf / kL0).set("H_inf_over_H0", r.H_inf / (r.a * kL0));
    o.set("rms_speed_at_end_m_per_s", r.rms_speed).set("at_rest", r.at_rest);
    o.set("rest_criterion", fmt::format("rms speed below {} sqrt(g H0) at {} samples {} s apart",
                                        shortest(kRest), kRestSamples, shortest(kSample)));
    o.set("tank_length_m", r.tank_x);
    o.set("deposit_reached_end_wall", kL0 * (1 + r.runout) > r.tank_x - 2 * dx);
    o.set("sediment_particles_initial", r.m0.count.at(0));
    o.set("sediment_particles_final", r.m1.count.at(0));
    o.set("sediment_mass_initial_kg_per_m", r.m0.mass.at(0));
    o.set("sediment_mass_final_kg_per_m", r.m1.mass.at(0));
    o.set("sediment_mass_conserved", r.m0.mass == r.m1.mass && r.m0.count == r.m1.count);
    o.set("end_time_s", r.run.end_time).set("steps", r.run.steps);
    o.set("particles", static_cast<long>(r.run.particles)).set("wall_time_s", r.run.wall_time);
    o.set_raw("config", runs[k].cfg.resolved_json.empty() ? "{}" : runs[k].cfg.resolved_json);
    items.push_back(sph::apps::json_of(o));
    wall += r.run.wall_time;
  }
  summary.set("wall_time_s", wall);
  sph::apps::set_json(summary, "results", items);
  summary.write(opt.output + "/summary.json");

  fmt::print("granular_collapse: dx = {} m (L0/{:.0f}); each run to rest or {} s\n", shortest(dx),
             kL0 / dx, shortest(runs.front().cfg.time.end));
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : results) {
    const Real lo = std::min(law_short(r.a), law_tall(r.a)),
               hi = std::max(law_short(r.a), law_tall(r.a));
    rows.push_back(
        {shortest(r.a), fmt::format("{:.3f}", r.runout), fmt::format("{:.3f}", law_short(r.a)),
         fmt::format("{:.3f}", law_tall(r.a)), fmt::format("[{:.2f}, {:.2f}]", lo, hi),
         r.runout >= lo && r.runout <= hi ? "yes" : "no", fmt::format("{:.3f}", r.H_inf / kL0),
         fmt::format("{:.2f}", r.run.end_time), r.at_rest ? "yes" : "no",
         fmt::format("{:.1e}", r.rms_speed), fmt::format("{:.0f}", r.run.wall_time)});
  }
  print_table({"a [-]", "runout [-]", "1.2 a [-]", "1.9 a^(2/3) [-]", "envelope [-]", "inside",
               "H_inf/L0 [-]", "t [s]", "at rest", "rms speed [m/s]", "wall [s]"},
              rows);
  plot("granular_collapse", opt);
}

}  // namespace

Case granular_collapse_case() {
  return {"granular_collapse",
          "dry sand columns a = 0.5, 1, 2 to rest: runout and final height against Lube et al. "
          "(2005) / Lajeunesse et al. (2005)",
          scenes, run};
}

}  // namespace validate
