#pragma once
/// [bridge]: the bridge-scour scene of the seed's section 4 as a scene template (SceneTemplate),
/// for bridge_scour, scour_sweep, convergence and sph_run. In the paper's coordinates: x = 0 at
/// the deck's upstream edge, y = 0 at the initial bed surface. It generates [domain], [[blocks]]
/// (bed, reservoir, tailwater) and [[walls]] (a flume tank and the deck; walls[1] is the deck);
/// in the near-field mode the flume starts at an inflow ([[open_boundaries]]) in the reservoir.
/// docs/config.md, docs/bridge.md.
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph::apps {

/// The [bridge] table's values, resolved.
struct BridgeConfig {
  bool enabled = false;                 ///< the scene came from a [bridge] table
  std::string water_phase = "water";    ///< phase of the reservoir and the tailwater
  std::string sediment_phase = "sand";  ///< phase of the bed
  Real reservoir_height = 1.5;          ///< [m] Hw: reservoir surface above the initial bed
  Real reservoir_length = 20.0;         ///< [m] Bw
  Real bed_thickness = 0.5;  ///< [m] sediment layer over the whole flume, rounded to whole layers
  Real tailwater_depth = 0.25;   ///< [m] still water over the bed downstream of the gate
  Real deck_length = 3.0;        ///< [m] L, along the flow
  Real opening_height = 0.5;     ///< [m] hb: deck underside above the initial bed
  Real deck_thickness = 0.3;     ///< [m]
  Real gate_to_deck = 4.0;       ///< [m] from the reservoir's end to the deck
  Real downstream_length = 4.5;  ///< [m] from the deck's downstream edge to the end wall
  Real freeboard = 0.5;          ///< [m] tank wall height above the reservoir surface
  /// [m] Near field: the inflow lies this far upstream of the deck, in the reservoir (0: the
  /// whole flume, no inflow).
  Real near_field = 0;
  /// The near field's inflow history: "stoker" (the 1D dam break with tailwater, sampled into
  /// the scene) or a CSV file of time_s, depth_m, velocity_m_per_s (bridge_scour
  /// --record-section), relative to the scene file.
  std::string inflow = "stoker";
  Real x_gate() const noexcept { return -gate_to_deck; }
  Real x_reservoir() const noexcept { return x_gate() - reservoir_length; }
  /// [m] Where the simulated flume starts: the reservoir's back wall, or the near field's inflow.
  Real x_start() const noexcept { return near_field > 0 ? -near_field : x_reservoir(); }
  Real x_end() const noexcept { return deck_length + downstream_length; }
};

/// The depth and velocity history the 1D dam break (Stoker 1957, with tailwater; g = 9.81 m/s^2)
/// gives at x [m] of the bridge flume, as (time [s], depth [m], velocity [m/s]) rows from t = 0
/// to t_end, on a grid that follows the rarefaction (2% steps in time after its head arrives).
/// It knows no back wall: the reflection from the reservoir's end is not in it.
struct SectionRow {
  Real t, depth, velocity;
};
std::vector<SectionRow> stoker_section(const BridgeConfig& b, Real x, Real t_end);

/// A warning (empty if none) for a deck thinner than the kernel reaches across: the water
/// particles above and below it, each dx/2 from its faces, are deck_thickness + dx apart, and
/// closer than the support radius `support` [m] they interact through the solid deck.
std::string deck_thickness_warning(const BridgeConfig& b, Real dx, Real support);

/// The [bridge] template.
const SceneTemplate& bridge_template();

/// The scene templates of the apps ([bridge]): what every app passes to load_scene_config.
const std::vector<SceneTemplate>& app_templates();

/// The scene's [bridge] values (enabled = false if it has no [bridge] table).
BridgeConfig bridge_config(const SceneConfig& cfg);

/// The deck's pressure probes (probes.csv, the paper's figures 13-17): `deck_underside`, every
/// 10 cm along y = hb from x = 0 to L, and `deck_front`, every 5 cm up the upstream face, sampled
/// every `interval` [s]; a probe of the scene with either name is kept instead.
void add_deck_probes(SceneConfig& cfg, const BridgeConfig& b, Real interval);

/// load_scene_config with the apps' templates.
SceneConfig load_app_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace sph::apps
