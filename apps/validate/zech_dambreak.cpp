// zech_dambreak: the flat-bed dam break of Spinewine & Zech (2007) / Zech et al. (2008), case 1
// of the seed paper (configs/zech_dambreak.toml). Measured: the water front x_f(t) every 0.01 s
// against Ritter's dry-bed front, and the water surface and bed profiles at t = 0.25 ... 1.25 s
// (the experimental profiles exist only as figures: the comparison with them is by eye).
#include "mobile_bed.hpp"

namespace validate {

namespace {

MobileBedSpec spec_of(const sph::SceneConfig& cfg) {
  return mobile_bed_spec(cfg, {0.25, 0.5, 0.75, 1.0, 1.25});
}

std::vector<Scene> scenes(const Options& opt) {
  Scene s;
  s.label = "";
  s.folder = "run";
  s.cfg = load_case_scene(scene_path(opt, "zech_dambreak"), opt, {});
  require_phase(s.cfg, "water");
  require_phase(s.cfg, "sand");
  spec_of(s.cfg);  // the bed and reservoir blocks exist
  return {std::move(s)};
}

void run(const Options& opt, const std::vector<Scene>& runs) {
  const Scene& s = runs.at(0);
  const MobileBedSpec spec = spec_of(s.cfg);
  const MobileBedRun r = run_mobile_bed(s, opt, spec, opt.output + "/" + s.folder, opt.output);
  write_profiles_csv(opt.output, r);

  // The first sample at which the front is within one bin of the downstream wall.
  Real reached = std::numeric_limits<Real>::quiet_NaN();
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.front[k] >= spec.x_end - r.bin) {
      reached = r.t[k];
      break;
    }
  auto summary = summary_head("zech_dambreak", opt);
  summary.set("reference",
              "Spinewine & Zech (2007), Zech et al. (2008): profiles as figures only (seed paper "
              "Fig. 3-4); front against Ritter's dry-bed solution x_gate + 2 t sqrt(g h0), an "
              "upper bound");
  summary.set("front_reached_end_wall_s", reached);
  const auto body = mobile_bed_summary(s, spec, r);
  sph::apps::set_json(summary, "run", sph::apps::json_of(body));
  summary.set("run_folder", s.folder);
  summary.write(opt.output + "/summary.json");

  fmt::print("zech_dambreak: dx = {} m, {} particles, {} steps to t = {} s in {:.0f} s wall time\n",
             shortest(s.cfg.discretisation.dx), r.run.particles, r.run.steps,
             shortest(r.run.end_time), r.run.wall_time);
  print_mobile_bed_table(spec, r);
  if (std::isfinite(reached))
    fmt::print("the front reached the downstream wall (x = {} m) at t = {:.2f} s\n",
               shortest(spec.x_end), reached);
  plot("zech_dambreak", opt);
}

}  // namespace

Case zech_dambreak_case() {
  return {"zech_dambreak",
          "Spinewine & Zech (2007) flat-bed dam break over saturated sand: front against Ritter, "
          "surface and bed profiles at 0.25 ... 1.25 s",
          scenes, run};
}

}  // namespace validate
