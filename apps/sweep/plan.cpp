// scour_sweep's plan (sweep/plan.hpp): the sweep file and every case's scene, checked.
#include "plan.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sph/scene/builder.hpp>

#include "app_helpers.hpp"
#include "common/bridge_template.hpp"
#include "common/resources.hpp"

namespace sweep {

namespace {

namespace fs = std::filesystem;

/// 64-bit FNV-1a, as 16 hex digits: stable across runs, builds and machines.
std::string fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : s) h = (h ^ ch) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}

/// The base scene with the sweep's and the command line's overrides. An error caused by one of
/// the sweep file's `set` entries, or a scene file that cannot be opened, names the sweep file.
sph::SceneConfig load_base_scene(const Plan& plan, std::size_t n_file_sets) {
  try {
    return sph::apps::load_app_scene(plan.scene, plan.sets);
  } catch (const sph::ConfigError& e) {
    if (e.file() != "--set") {
      if (e.line() == 0 && e.key().empty() && !fs::exists(plan.scene))
        throw sph::ConfigError(plan.sweep.source, "scene", e.what());
      throw;
    }
    for (std::size_t k = plan.sets.size(); k-- > 0;) {
      const std::string path = override_path(plan.sets[k]);
      if (e.key().rfind(path, 0) != 0 && path.rfind(e.key(), 0) != 0) continue;
      if (k >= n_file_sets) break;  // the command line's: the error says "--set" already
      throw sph::ConfigError(plan.sweep.source, fmt::format("set[{}]", k),
                             fmt::format("\"{}\": {}", plan.sets[k], message_of(e)));
    }
    throw;
  }
}

/// "inflows[I]": the place of case k's inflow section in the sweep file.
std::string inflow_place(const Plan& plan, const Case& k) {
  const auto& hb = plan.sweep.opening_heights;
  const auto i = std::find(hb.begin(), hb.end(), k.c.opening_height) - hb.begin();
  return fmt::format("inflows[{}]", i);
}

/// The scene of one case. The base scene is valid, so an error is one of the case's own
/// overrides (hb, rho_s, a further axis's value, the hb's inflow): it names the sweep file's
/// list that holds the first culprit.
sph::SceneConfig load_case_scene(const Plan& plan, const Case& k) {
  try {
    return sph::apps::load_app_scene(plan.scene, k.sets);
  } catch (const sph::ConfigError& e) {
    const std::size_t own = plan.sets.size();  // k.sets: plan.sets, hb, rho_s, axes, inflow
    std::string where = "sediment_densities";
    for (std::size_t j = own; j < k.sets.size(); ++j) {
      std::vector<std::string> one = plan.sets;
      one.push_back(k.sets[j]);
      try {
        sph::apps::load_app_scene(plan.scene, one);
      } catch (const sph::ConfigError& one_error) {
        const std::size_t q = j - own;
        const bool key_bad = std::string(one_error.what()).find("unknown key") != std::string::npos;
        const std::size_t n_axes = plan.sweep.axes.size();
        where = q == 0   ? "opening_heights"
                : q == 1 ? "sediment_densities"
                : q - 2 < n_axes
                    ? (key_bad ? fmt::format("axes[{}].key", q - 2)
                               : fmt::format("axes[{}].values[{}]", q - 2, k.c.axis_value[q - 2]))
                : q - 2 == n_axes && !k.c.inflow.empty() ? inflow_place(plan, k)
                                                         : "ensemble";
        break;
      }
    }
    throw sph::ConfigError(plan.sweep.source, where,
                           fmt::format("{} is not a valid scene: {}", describe(plan, k), e.what()));
  }
}

}  // namespace

std::string describe(const Plan& plan, const Case& k) {
  std::string s = fmt::format("case {} (hb = {} m, rho_s = {} kg/m^3", k.c.index,
                              k.c.opening_height, k.c.sediment_density);
  for (std::size_t q = 0; q < plan.sweep.axes.size() && q < k.c.axis_value.size(); ++q)
    s += fmt::format(", {} = {}", plan.sweep.axes[q].name,
                     plan.sweep.axes[q].labels[static_cast<std::size_t>(k.c.axis_value[q])]);
  if (k.c.member >= 0) s += fmt::format(", ensemble member {}", k.c.member);
  return s + ")";
}

Plan make_plan(const std::string& config, int ensemble, const std::vector<std::string>& cli_sets,
               bool check_fits) {
  Plan plan;
  plan.sweep = sph::load_sweep_config(config);
  if (ensemble > 0) plan.sweep.ensemble = ensemble;
  const std::string scene = plan.sweep.scene.empty()
                                ? sph::apps::resource_path("configs/bridge_scour.toml")
                                : plan.sweep.scene;
  plan.scene = fs::absolute(scene).lexically_normal().string();
  std::vector<std::string> sets = plan.sweep.sets;
  for (const std::string& s : cli_sets) {
    if (s.find('=') == std::string::npos || override_path(s).empty())
      throw sph::ConfigError("--set", s,
                             "malformed override; expected key=value, e.g. time.end=0.5");
    if (override_path(s) == "bridge.opening_height")
      throw sph::ConfigError(
          "--set", "bridge.opening_height",
          "the sweep sets it: list the values in 'opening_heights' of " + config);
    for (std::size_t q = 0; q < plan.sweep.axes.size(); ++q)
      if (override_path(s) == plan.sweep.axes[q].key)
        throw sph::ConfigError(
            "--set", override_path(s),
            fmt::format("the sweep sets it: list the values in axes[{}] of {}", q, config));
    if (override_path(s) == "bridge.inflow" && !plan.sweep.inflows.empty())
      throw sph::ConfigError("--set", "bridge.inflow",
                             "the sweep sets it per opening height: 'inflows' of " + config);
    sets.push_back(s);
  }
  plan.sets = sets;
  const std::size_t n_file = plan.sweep.sets.size();
  const sph::SceneConfig base = load_base_scene(plan, n_file);
  if (!sph::apps::bridge_config(base).enabled)
    throw sph::ConfigError(plan.sweep.source, "scene",
                           fmt::format("{} has no [bridge] table: scour_sweep runs bridge_scour, "
                                       "whose scenes do (see configs/bridge_scour.toml)",
                                       plan.scene));
  plan.sediment_phase = sph::apps::bridge_config(base).sediment_phase;
  const int sed = base.phase_index(plan.sediment_phase);
  if (sed < 0)
    throw sph::ConfigError(plan.scene, "bridge.sediment_phase",
                           "names phase \"" + plan.sediment_phase + "\", which is not in [phases]");
  const std::string rho_key = "phases." + plan.sediment_phase + ".rho0";
  for (std::size_t k = 0; k < sets.size(); ++k)
    if (override_path(sets[k]) == rho_key)
      throw k < n_file
          ? sph::ConfigError(plan.sweep.source, fmt::format("set[{}]", k),
                             "\"" + sets[k] +
                                 "\" sets the sweep's own axis; list the values in "
                                 "'sediment_densities' instead")
          : sph::ConfigError(
                "--set", rho_key,
                "the sweep sets it: list the values in 'sediment_densities' of " + config);
  for (std::size_t q = 0; q < plan.sweep.axes.size(); ++q)
    if (plan.sweep.axes[q].key == rho_key)
      throw sph::ConfigError(plan.sweep.source, fmt::format("axes[{}].key", q),
                             "the sediment density is the sweep's own axis: list it in "
                             "'sediment_densities'");
  // Lists the file leaves out: the base scene's one value.
  if (plan.sweep.opening_heights.empty())
    plan.sweep.opening_heights = {sph::apps::bridge_config(base).opening_height};
  if (plan.sweep.sediment_densities.empty())
    plan.sweep.sediment_densities = {base.phases[static_cast<std::size_t>(sed)].rho0};
  for (const sph::SweepCase& c : plan.sweep.cases()) {
    Case k{c, sets, {}};
    for (const std::string& s : sph::sweep_case_overrides(c, plan.sediment_phase,
                                                          plan.sweep.perturbation, plan.sweep.axes))
      k.sets.push_back(s);
    const sph::SceneConfig scene = load_case_scene(plan, k);
    // Too large for this machine: an error of the sweep, before any case runs.
    if (check_fits) sph::check_scene_fits(scene);
    k.config_hash = fnv1a(scene.resolved_json);
    k.end_time = scene.time.end;
    k.extend_hash = fnv1a(scene.physics_json);  // what a --resume may not change
    plan.cases.push_back(std::move(k));
  }
  return plan;
}

}  // namespace sweep
