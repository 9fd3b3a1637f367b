// flume_case2: the seed paper's laboratory case 2 (configs/flume_case2.toml): a dam break over a
// 60 mm sand bed in a 2.5 m flume with a sediment trap at the downstream end, modelled as a pit.
// Measured: the arrival time of the water front at the trap (paper: about 2.2 s), the eroded sand
// mass per metre width in the trap at 7.2 s, M = dx^2 rho_s N_p (the paper's formula), also
// against time, and the surface and bed profiles at 0.25 ... 1 s; with --convergence for
// dp = 3, 2 and 1.5 mm.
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
  if (opt.convergence) dxs = kConvergenceDx;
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

void run(const Options& opt, const std::vector<Scene>& runs) {
  std::vector<std::string> items;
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
    const MobileBedRun r =
        run_mobile_bed(s, opt, spec, dir, [&](Real t, const sph::Particles<2>& p) {
          long ns = 0, nw = 0;
          for (Index i = 0; i < p.size(); ++i)
            if (p.is_fluid(i) && p.x[i][0] > kXTrap && p.x[i][1] < spec.floor_y) {
              if (p.phase[i] == sand) ++ns;
              if (p.phase[i] == water) ++nw;
            }
          trap.t.push_back(t);
          trap.sand.push_back(ns);
          trap.water.push_back(nw);
        });
    write_mobile_bed_csvs(dir, spec, r);
    {
      sph::io::CsvWriter csv(dir + "/trap.csv",
                             {"time_s", "sand_particles", "trap_mass_kg_per_m", "water_particles"});
      for (std::size_t k = 0; k < trap.t.size(); ++k)
        csv.row({trap.t[k], static_cast<Real>(trap.sand[k]), trap.mass(k),
                 static_cast<Real>(trap.water[k])});
    }
    Real arrival = std::numeric_limits<Real>::quiet_NaN();
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (r.front[k] >= kXTrap) {
        arrival = r.t[k];
        break;
      }
    const std::size_t last = trap.t.size() - 1;
    const Real ritter_arrival = (kXTrap - spec.x_gate) / (2 * std::sqrt(9.81 * spec.h0));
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
    items.push_back(o.str());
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
  summary.set_raw("runs", nest(json_array(items)));
  summary.write(opt.output + "/summary.json");

  print_table({"dp [mm]", "arrival [s]", "paper [s]", "Ritter [s]", "trap mass [kg/m]",
               "trap particles [-]", "at t [s]", "wall [s]"},
              rows);
  plot("flume_case2", opt);
}

}  // namespace

Case flume_case2_case() {
  return {"flume_case2",
          "seed paper case 2: dam break over a 60 mm sand bed with a sediment trap: front "
          "arrival, eroded mass at 7.2 s (--convergence: dp = 3, 2, 1.5 mm)",
          scenes, run};
}

}  // namespace validate
