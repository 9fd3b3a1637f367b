// Shared pieces of the validation cases (see validate_case.hpp).
#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sph/diag/conservation.hpp>
#include <sph/io/console_log.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/simulation.hpp>

#include "../common/resources.hpp"
#include "../common/table.hpp"
#include "validate_case.hpp"

namespace validate {

namespace fs = std::filesystem;

std::string shortest(double v) { return fmt::format("{}", v); }

std::string scene_path(const Options& opt, const std::string& name) {
  if (!opt.scene.empty()) return opt.scene;
  return sph::apps::resource_path("configs/" + name + ".toml");
}

sph::SceneConfig load_case_scene(const std::string& path, const Options& opt,
                                 const std::vector<std::string>& case_overrides, Real default_dx) {
  std::vector<std::string> sets = case_overrides;
  if (default_dx > 0) sets.push_back("discretisation.dx=" + shortest(default_dx));
  sets.insert(sets.end(), opt.sets.begin(), opt.sets.end());
  if (opt.dx > 0) sets.push_back("discretisation.dx=" + shortest(opt.dx));
  if (opt.end_time > 0) sets.push_back("time.end=" + shortest(opt.end_time));
  return sph::load_scene_config(path, sets);
}

int require_phase(const sph::SceneConfig& cfg, const std::string& name) {
  const int k = cfg.phase_index(name);
  if (k < 0)
    throw sph::ConfigError(cfg.source, "phases." + name,
                           "this validation case needs a phase [phases." + name + "]");
  return k;
}

namespace {

template <class K>
RunResult run_with(const Scene& scene, const Options& opt, const std::string& dir, Real interval,
                   const Sampler& sample, const std::function<bool()>& done, const K& kernel) {
  using Sim = sph::Simulation<2, K>;
  Sim sim(scene.cfg, kernel);
  sph::DriveOptions d;
  d.program = "validate";
  d.output_dir = dir;
  d.command_line = opt.command_line;
  d.progress = !opt.quiet;
  d.progress_label = scene.label.empty() ? "" : scene.label + ": ";
  d.progress_wall_time = true;
  d.sample_interval = interval;
  d.checkpoints = false;  // a case is minutes long; its measurements are not checkpointed
  sph::Observer<Sim> o;
  o.sample = [&](Sim& s) { sample(s.time(), s.particles()); };
  if (done) o.done = [&](const Sim&) { return done(); };
  return sph::drive(sim, scene.cfg, d, {o});
}

}  // namespace

RunResult run_sampled(const Scene& scene, const Options& opt, const std::string& dir, Real interval,
                      const Sampler& sample, const std::function<bool()>& done) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  sph::prepare_output_dir(dir, true);  // a sub-folder of DIR, which was checked already
  const sph::io::ConsoleLog log(dir + "/run.log", false);  // within DIR/run.log
  return sph::with_kernel<2>(scene.cfg.discretisation.kernel, scene.cfg.h(), [&](const auto& W) {
    return run_with(scene, opt, dir, interval, sample, done, W);
  });
}

std::vector<Real> top_profile(const sph::Particles<2>& p, Real x0, Real bin, int n, Real dx,
                              const std::function<bool(int phase)>& selected) {
  std::vector<Real> top(n, std::numeric_limits<Real>::quiet_NaN());
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) || !selected(p.phase[i])) continue;
    const Real s = (p.x[i][0] - x0) / bin;
    if (!(s >= 0 && s < n)) continue;
    Real& t = top[static_cast<int>(s)];
    const Real y = p.x[i][1] + dx / 2;
    if (std::isnan(t) || y > t) t = y;
  }
  return top;
}

PhaseMass phase_mass(const sph::Particles<2>& p, std::size_t phases) {
  PhaseMass out;
  std::vector<Real> scratch;
  for (std::size_t k = 0; k < phases; ++k) {
    out.mass.push_back(sph::phase_mass(p, static_cast<int>(k), scratch));
    out.count.push_back(static_cast<long>(scratch.size()));  // the phase's particles
  }
  return out;
}

sph::io::JsonObject summary_head(const std::string& name, const Options& opt) {
  sph::io::JsonObject s;
  s.set("case", name).set("program", "libsph validate").set("version", sph::io::version());
  s.set("git_hash", sph::io::git_hash()).set("command_line", opt.command_line);
  s.set("threads", omp_get_max_threads());
  return s;
}

bool plot(const std::string& name, const Options& opt) {
  const std::string python = "/usr/bin/python3";
  const std::string script = sph::apps::resource_path("scripts/plot_validation.py");
  auto warn = [&](const std::string& why) {
    fmt::print(stderr, "validate: warning: no plots: {} (the data are written)\n", why);
    return false;
  };
  if (!fs::exists(python)) return warn(python + " not found");
  if (!fs::exists(script)) return warn(script + " not found");
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string cmd = python + " " + quote(script) + " " + name + " " + quote(opt.output) +
                          (opt.quiet ? " -q" : "");
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return warn(fmt::format("{} exited with status {}", script, rc));
  return true;
}

void print_table(const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows) {
  apps::print_table(header, rows, {.rule = true});
}

}  // namespace validate
