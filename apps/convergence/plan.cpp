// The convergence app's plan: the case and its runs (plan.hpp).
#include "convergence/plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <sph/scene/builder.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/run.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/bridge_template.hpp"
#include "common/resources.hpp"
#include "convergence/report.hpp"
#include "sweep/app_helpers.hpp"

namespace convergence {

namespace {

constexpr double kBridgeFrontTime = 0.6;  ///< [s] the paper's wave-front comparison time
constexpr double kCfls[] = {0.1, 0.2, 0.3};
constexpr const char* kKernels[] = {"cubic_spline", "wendland_c2"};
constexpr const char* kIntegrators[] = {"symplectic", "leapfrog"};
constexpr int kCellsPerSupport = 2;  ///< [neighbors] cells of half a support: a 5x5 stencil
constexpr int kSortInterval = 10;    ///< [neighbors] Morton re-sort every 10 steps

using sweep::message_of;

}  // namespace

CaseDef make_case(const Options& opt) {
  CaseDef c;
  c.name = opt.case_name;
  c.app = c.name == "dam_break" ? "sph_run" : "bridge_scour";
  c.scene =
      opt.config.empty() ? sph::apps::resource_path("configs/" + c.name + ".toml") : opt.config;
  std::vector<std::string> sets = opt.sets;
  if (opt.end_time > 0) sets.push_back("time.end=" + shortest(opt.end_time));
  const sph::SceneConfig cfg = sph::apps::load_app_scene(c.scene, sets);
  const sph::apps::BridgeConfig bridge = sph::apps::bridge_config(cfg);
  const double t_end = cfg.time.end;
  if (!cfg.output.snapshots)
    throw sph::ConfigError(
        cfg.source, "output.snapshots",
        "the convergence cases read the fronts from the snapshots: keep it true");
  if (c.name == "dam_break") {
    if (cfg.blocks.empty())
      throw sph::ConfigError(cfg.source, "blocks",
                             "the dam_break case needs the water column as blocks[0]");
    const auto& b = cfg.blocks[0];
    c.x0 = b.min[0];
    c.a = b.max[0] - b.min[0];
    c.g = std::abs(cfg.gravity[1]);
    c.front_gap = cfg.diagnostics.front_bin;
    if (!(c.g > 0))
      throw sph::ConfigError(cfg.source, "gravity.g",
                             "the dam_break case compares with an experiment under gravity: "
                             "g_y must be < 0 m/s^2");
    const std::string data = sph::apps::resource_path("tests/data/lethe_martin_moyce_n2eq2.txt");
    try {
      c.experiment = convergence::read_front_reference(data);
    } catch (const std::runtime_error& e) {
      throw sph::ConfigError(data, "", e.what());
    }
    c.front_time = opt.front_time > 0 ? opt.front_time : t_end;
    const std::string ft = shortest(c.front_time);
    c.quantities = {
        {fmt::format("front_x_t{}s_m", ft), fmt::format("front x at t = {} s [m]", ft)}};
    c.errors = {{"front_error_rms_m", "front rms error [m]"},
                {"front_error_rms_over_a", "front rms error / a [-]"}};
    c.reference_kind = "experiment";
    c.reference = fmt::format(
        "experiment: Martin & Moyce (1952), tests/data/lethe_martin_moyce_n2eq2.txt; error = rms "
        "over its times within the run of (x_front_sim - x_front_exp), in m and over a = {} m",
        shortest(c.a));
  } else {
    if (!bridge.enabled)
      throw sph::ConfigError(cfg.source, "bridge",
                             "the bridge_scour case needs a scene with a [bridge] table (see "
                             "configs/bridge_scour.toml)");
    c.front_time = opt.front_time > 0 ? opt.front_time : std::min(kBridgeFrontTime, t_end);
    c.x_gate = bridge.x_gate();
    c.tailwater = bridge.tailwater_depth;
    c.head = bridge.reservoir_height;
    c.water = cfg.phase_index(bridge.water_phase);
    if (c.water < 0)
      throw sph::ConfigError(
          cfg.source, "bridge.water_phase",
          "names phase \"" + bridge.water_phase + "\", which is not in [phases]");
    const std::string ft = shortest(c.front_time);
    c.quantities = {{fmt::format("front_x_t{}s_m", ft), fmt::format("front x at t = {} s [m]", ft)},
                    {"max_scour_end_m", fmt::format("max scour at t = {} s [m]", shortest(t_end))}};
    c.errors = {
        {fmt::format("front_error_t{}s_m", ft), fmt::format("front error, t = {} s [m]", ft)},
        {"max_scour_error_m", "max scour error [m]"}};
    c.reference_kind = "finest_run";
    c.reference =
        "the finest run of the ladder: error = |value - value at the finest dp| (0 there)";
  }
  if (c.front_time > t_end * (1 + 1e-12))
    throw sph::ConfigError("--front-time", "",
                           fmt::format("{} s is after the end time of the runs, {} s",
                                       shortest(c.front_time), shortest(t_end)));
  return c;
}

std::vector<Run> make_runs(const CaseDef& c, const Options& opt, const std::vector<double>& dps,
                           std::size_t& ladder_size) {
  std::vector<std::string> base = opt.sets;
  if (opt.end_time > 0) base.push_back("time.end=" + shortest(opt.end_time));
  // The scene of the run at `dp` with `extra` overrides; an error says which run it is.
  const auto load = [&](double dp, const std::vector<std::string>& extra,
                        std::vector<std::string>& sets) {
    sets = base;
    sets.push_back("discretisation.dx=" + shortest(dp));
    sets.insert(sets.end(), extra.begin(), extra.end());
    try {
      sph::SceneConfig s = sph::apps::load_app_scene(c.scene, sets);
      // Too large for this machine: an error of the study, before any run starts.
      sph::check_scene_fits(s);
      return s;
    } catch (const sph::ConfigError& e) {
      std::string what = message_of(e);
      const bool ladder = std::find(dps.begin(), dps.end(), dp) != dps.end();
      what += fmt::format(" (the run at dp = {} m of {}{})", shortest(dp),
                          ladder ? "--dx" : "--knob-dx", extra.empty() ? "" : ", " + extra.front());
      throw sph::ConfigError(e.file(), e.key(), what, e.line());
    }
  };
  std::vector<Run> runs;
  const auto add = [&](Run r, const std::vector<std::string>& extra) {
    const sph::SceneConfig s = load(r.dp, extra, r.sets);
    r.config_json = s.resolved_json;
    r.cost.evaluations_per_step = sph::evaluations_per_step(s.numerics.integrator);
    runs.push_back(std::move(r));
  };
  for (double dp : dps) {
    Run r;
    r.dp = dp;
    r.value = shortest(dp);
    r.folder = "dp_" + shortest(dp);
    add(r, {});
  }
  ladder_size = runs.size();
  if (!opt.knobs) return runs;
  const double kdp = opt.knob_dp > 0 ? opt.knob_dp : dps.back();
  std::vector<std::string> kset;
  const sph::SceneConfig cfg = load(kdp, {}, kset);
  const auto in_ladder = std::find(dps.begin(), dps.end(), kdp);
  Run baseline;
  baseline.knob = "baseline";
  baseline.dp = kdp;
  baseline.value = fmt::format("{}, cfl {}", cfg.discretisation.kernel, shortest(cfg.numerics.cfl));
  if (in_ladder != dps.end()) {
    baseline.ladder_level = static_cast<int>(in_ladder - dps.begin());
    const Run& level = runs[static_cast<std::size_t>(baseline.ladder_level)];
    baseline.folder = level.folder;
    baseline.sets = level.sets;
    baseline.config_json = level.config_json;
    baseline.cost = level.cost;  // its evaluations per step
    runs.push_back(baseline);
  } else {
    baseline.folder = "knob_baseline_dp_" + shortest(kdp);
    add(baseline, {});
  }
  // One run per knob value other than the scene's, in folder knob_FOLDER_VALUE_dp_DP.
  const auto knob = [&](const char* name, const char* folder, const std::string& value,
                        std::vector<std::string> sets) {
    Run r;
    r.knob = name;
    r.value = value;
    r.dp = kdp;
    r.folder = fmt::format("knob_{}_{}_dp_{}", folder, value, shortest(kdp));
    add(r, std::move(sets));
  };
  for (const char* k : kKernels)
    if (cfg.discretisation.kernel != k)
      knob("kernel", "kernel", k, {fmt::format("discretisation.kernel=\"{}\"", k)});
  for (double cfl : kCfls)
    if (std::abs(cfl - cfg.numerics.cfl) >= 1e-12)
      knob("cfl", "cfl", shortest(cfl), {"numerics.cfl=" + shortest(cfl)});
  // The neighbour-search knobs of [neighbors]: speed only, the same pairs in another order (the
  // re-sort interval is the cell grid's, without the Verlet list, as is the skin = 0 row).
  if (kCellsPerSupport != cfg.neighbors.cells_per_support)
    knob("cells_per_support", "cells", std::to_string(kCellsPerSupport),
         {fmt::format("neighbors.cells_per_support={}", kCellsPerSupport)});
  if (kSortInterval != cfg.neighbors.sort_interval)
    knob("sort_interval", "sort", std::to_string(kSortInterval),
         {fmt::format("neighbors.sort_interval={}", kSortInterval), "neighbors.skin=0"});
  if (cfg.neighbors.skin > 0) knob("skin", "skin", "0", {"neighbors.skin=0"});
  // The integrator: the leapfrog's one force evaluation per step against the symplectic two.
  for (const char* it : kIntegrators)
    if (sph::to_string(cfg.numerics.integrator) != it)
      knob("integrator", "integrator", it, {fmt::format("numerics.integrator=\"{}\"", it)});
  return runs;
}

}  // namespace convergence
