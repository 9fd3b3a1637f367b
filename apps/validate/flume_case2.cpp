// flume_case2: the seed paper's laboratory case 2 (configs/flume_case2.toml): a dam break over a
// 60 mm sand bed in a 2.5 m flume with a sediment trap at the downstream end, modelled as a pit.
// Measured: the arrival time of the water front at the trap (paper: about 2.2 s), the eroded sand
// mass per metre width in the trap at 7.2 s, M = dx^2 rho_s N_p (the paper's formula), also
// against time, and the surface and bed profiles at 0.25 ... 1 s; with --convergence for
// dp = 3, 2 and 1.5 mm (or the ladder of --dp), with the observed order and GCI of the trap mass
// and the arrival time over the three finest levels.
#include <sph/diag/convergence.hpp>
#include <sph/scene/run.hpp>

#include "mobile_bed.hpp"

namespace validate {

namespace {

constexpr Real kXTrap = 2.4;             // [m] upstream edge of the trap (the floor's end)
constexpr Real kReferenceArrival = 2.2;  // [s] the paper's front arrival at the end
const std::vector<Real> kConvergenceDx = {0.003, 0.002, 0.0015};

MobileBedSpec spec_of(const sph::SceneConfig& cfg) {
  return mobile_bed_spec(cfg, {0.25, 0.5, 0.75, 1.0});
}

std::vector<Scene> scenes(const Options& opt) {
  const std::string path = scene_path(opt, "flume_case2");
  std::vector<Scene> out;
  std::vector<Real> dxs = {-1};
  if (opt.convergence) dxs = opt.ladder.empty() ? kConvergenceDx : opt.ladder;
  for (Real dx : dxs) {
    Scene s;
    s.cfg = load_case_scene(path, opt, {}, dx);
    require_phase(s.cfg, "water");
    require_phase(s.cfg, "sand");
    spec_of(s.cfg);  // the bed and reservoir blocks exist
    s.parameter = s.cfg.discretisation.dx;
    s.folder = "dx_" + shortest(s.parameter);
    s.label = "dx = " + shortest(s.parameter) + " m";
    out.push_back(std::move(s));
  }
  return out;
}

struct Trap {
  std::vector<Real> t;
  std::vector<long> sand, water;
  Real rho_s = 0, dx = 0;
  Real mass(std::size_t k) const { return dx * dx * rho_s * static_cast<Real>(sand[k]); }
};

/// The observed order and GCI of one quantity over the three finest runs (dp, value pairs in any
/// order), as a JSON object and a line for the terminal.
struct Convergence {
  sph::apps::Json json;
  std::string line;
};
Convergence study_of(const std::string& name, const std::string& unit,
                     std::vector<std::pair<Real, Real>> dp_value) {
  std::sort(dp_value.begin(), dp_value.end());
  const auto& v = dp_value;
  sph::io::JsonObject o;
  o.set("quantity", name).set("unit", unit);
  sph::apps::set_json(o, "dp_m", {v[0].first, v[1].first, v[2].first});
  sph::apps::set_json(o, "values", {v[0].second, v[1].second, v[2].second});
  if (!std::isfinite(v[0].second) || !std::isfinite(v[1].second) || !std::isfinite(v[2].second)) {
    o.set("kind", "not_measured").set("explanation", "not measured at every level");
    return {sph::apps::json_of(o), fmt::format("  {}: not measured at every level", name)};
  }
  const sph::ConvergenceStudy st = sph::convergence_study(v[0].first, v[1].first, v[2].first,
                                                          v[0].second, v[1].second, v[2].second);
  o.set("kind", sph::to_string(st.kind)).set("explanation", sph::explain(st.kind));
  o.set("observed_order", st.p).set("extrapolated", st.f_ext);
  o.set("gci_fine", st.gci_fine).set("gci_fine_abs", st.gci_fine_abs);
  o.set("half_range", st.half_range);
  std::string line =
      fmt::format("  {} [{}] at dp = {:.4g}, {:.4g}, {:.4g} mm: {:.4g}, {:.4g}, {:.4g}: {}", name,
                  unit, v[0].first * 1e3, v[1].first * 1e3, v[2].first * 1e3, v[0].second,
                  v[1].second, v[2].second, sph::explain(st.kind));
  if (st.kind == sph::ConvergenceKind::monotone)
    line += fmt::format(
        "; order p = {:.2f}, extrapolated {:.4g} {}, fine-level GCI {:.1f}% "
        "(+/- {:.3g} {})",
        st.p, st.f_ext, unit, 100 * st.gci_fine, st.gci_fine_abs, unit);
  else
    line += fmt::format("; half-range +/- {:.3g} {}", st.half_range, unit);
  return {sph::apps::json_of(o), line};
}

void run(const Options& opt, const std::vector<Scene>& runs) {
  std::vector<std::pair<Real, Real>> mass_at_dp, arrival_at_dp;
  sph::apps::Json items = sph::apps::Json::array();
  std::vector<std::vector<std::string>> rows;
  sph::io::CsvWriter conv(opt.output + "/convergence.csv",
                          {"dp_m", "trap_mass_kg_per_m", "trap_sand_particles", "arrival_time_s",
                           "end_time_s", "particles", "wall_time_s"});
  double wall = 0;
  for (const auto& s : runs) {
    const MobileBedSpec spec = spec_of(s.cfg);
    const int sand = s.cfg.phase_index("sand"), water = s.cfg.phase_index("water");
    Trap trap;
    trap.dx = s.cfg.discretisation.dx;
    trap.rho_s = s.cfg.phases[sand].rho0;
    const std::string dir = opt.output + "/" + s.folder;
    sph::prepare_output_dir(dir, true);  // a sub-folder of DIR, which was checked already
    sph::io::CsvWriter trap_csv(
        dir + "/trap.csv", {"time_s", "sand_particles", "trap_mass_kg_per_m", "water_particles"});
    const MobileBedRun r =
        run_mobile_bed(s, opt, spec, dir, dir, [&](Real t, const sph::Particles<2>& p) {
          long ns = 0, nw = 0;
          for (Index i = 0; i < p.size(); ++i)
            if (p.is_fluid(i) && p.x[i][0] > kXTrap && p.x[i][1] < spec.floor_y) {
              if (p.phase[i] == sand) ++ns;
              if (p.phase[i] == water) ++nw;
            }
          trap.t.push_back(t);
          trap.sand.push_back(ns);
          trap.water.push_back(nw);
          trap_csv.row(
              {t, static_cast<Real>(ns), trap.mass(trap.t.size() - 1), static_cast<Real>(nw)});
        });
    write_profiles_csv(dir, r);
    Real arrival = std::numeric_limits<Real>::quiet_NaN();
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (r.front[k] >= kXTrap) {
        arrival = r.t[k];
        break;
      }
    const std::size_t last = trap.t.size() - 1;
    const Real ritter_arrival = (kXTrap - spec.x_gate) / (2 * std::sqrt(9.81 * spec.h0));
    mass_at_dp.emplace_back(trap.dx, trap.mass(last));
    arrival_at_dp.emplace_back(trap.dx, arrival);
    conv.row({trap.dx, trap.mass(last), static_cast<Real>(trap.sand[last]), arrival, r.run.end_time,
              static_cast<Real>(r.run.particles), r.run.wall_time});

    auto o = mobile_bed_summary(s, spec, r);
    o.set("folder", s.folder);
    o.set("trap_x_min_m", kXTrap).set("trap_y_max_m", spec.floor_y);
    o.set("trap_floor_y_m", s.cfg.walls.empty() ? spec.floor_y : s.cfg.walls[0].min[1]);
    o.set("trap_sand_particles", trap.sand[last]);
    o.set("trap_mass_kg_per_m", trap.mass(last)).set("trap_mass_time_s", trap.t[last]);
    o.set("arrival_time_s", arrival).set("arrival_time_reference_s", kReferenceArrival);
    o.set("arrival_time_ritter_s", ritter_arrival);
    items.push_back(sph::apps::json_of(o));
    wall += r.run.wall_time;

    fmt::print("flume_case2: dx = {} m, {} particles, {} steps to t = {} s in {:.0f} s wall time\n",
               shortest(trap.dx), r.run.particles, r.run.steps, shortest(r.run.end_time),
               r.run.wall_time);
    print_mobile_bed_table(spec, r);
    auto num = [](Real v, const char* f) {
      return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("not reached");
    };
    rows.push_back({fmt::format("{:.1f}", trap.dx * 1000), num(arrival, "{:.2f}"),
                    fmt::format("{:.2f}", kReferenceArrival), fmt::format("{:.2f}", ritter_arrival),
                    fmt::format("{:.3f}", trap.mass(last)), fmt::format("{}", trap.sand[last]),
                    fmt::format("{:.2f}", trap.t[last]), fmt::format("{:.0f}", r.run.wall_time)});
  }
  auto summary = summary_head("flume_case2", opt);
  summary.set("reference",
              "seed paper case 2: front arrival at the downstream end about 2.2 s; eroded mass "
              "per metre width at 7.2 s in its Fig. 9 (the value is not in the text); Ritter's "
              "dry-bed arrival for comparison");
  summary.set("trap", "pit x > 2.4 m, below the flume floor y = 0 (floor drop 0.1 m)");
  summary.set("wall_time_s", wall);
  sph::apps::set_json(summary, "runs", items);
  std::vector<Convergence> studies;
  if (runs.size() >= 3) {
    // The three finest levels (Celik et al. 2008; sph/diag/convergence.hpp).
    std::sort(mass_at_dp.begin(), mass_at_dp.end());
    std::sort(arrival_at_dp.begin(), arrival_at_dp.end());
    mass_at_dp.resize(3);
    arrival_at_dp.resize(3);
    studies.push_back(study_of("trap_mass", "kg/m", mass_at_dp));
    studies.push_back(study_of("arrival_time", "s", arrival_at_dp));
    sph::apps::Json json = sph::apps::Json::array();
    for (const auto& c : studies) json.push_back(c.json);
    sph::apps::set_json(summary, "convergence", json);
  }
  summary.write(opt.output + "/summary.json");

  print_table({"dp [mm]", "arrival [s]", "paper [s]", "Ritter [s]", "trap mass [kg/m]",
               "trap particles [-]", "at t [s]", "wall [s]"},
              rows);
  if (!studies.empty()) fmt::print("convergence over the three finest levels:\n");
  for (const auto& c : studies) fmt::print("{}\n", c.line);
  plot("flume_case2", opt);
}

}  // namespace

Case flume_case2_case() {
  return {"flume_case2",
          "seed paper case 2: dam break over a 60 mm sand bed with a sediment trap: front "
          "arrival, eroded mass at 7.2 s (--convergence: dp = 3, 2, 1.5 mm or a --dx ladder, order "
          "and GCI)",
          scenes, run};
}

}  // namespace validate
