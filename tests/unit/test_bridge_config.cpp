// The [bridge] scene template (configs/bridge_scour.toml): the geometry it generates in the
// paper's coordinates, its near field, and the errors that protect it.
#include <catch2/catch.hpp>
#include <cmath>
#include <common/bridge_template.hpp>
#include <fstream>
#include <sph/scene/config.hpp>
#include <sstream>
#include <string>

using namespace sph;

namespace {

const std::string kBridge = std::string(SPH_SOURCE_DIR) + "/configs/bridge_scour.toml";

std::string error_of(const std::vector<std::string>& set, const std::string& text = "") {
  try {
    if (text.empty())
      apps::load_app_scene(kBridge, set);
    else
      parse_scene_config(text, "inline", set, apps::app_templates());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Real area(const BlockConfig& b) { return (b.max - b.min).prod(); }

}  // namespace

TEST_CASE("bridge template: bed, reservoir, tailwater and deck in the paper's coordinates",
          "[config][bridge]") {
  const auto cfg = apps::load_app_scene(kBridge);
  const apps::BridgeConfig b = apps::bridge_config(cfg);
  REQUIRE(b.enabled);
  CHECK(b.opening_height == 0.5);
  CHECK(b.x_start() == -24.0);
  CHECK(b.x_end() == 7.5);
  REQUIRE(cfg.blocks.size() == 3);
  CHECK(cfg.blocks[0].phase == "sand");
  // 0.5 m of bed is 12.5 layers at dx = 4 cm: rounded to 13, so that the top is at y = 0.
  CHECK(cfg.blocks[0].min[0] == -24.0);
  CHECK(cfg.blocks[0].min[1] == Approx(-0.52).epsilon(1e-12));
  CHECK(cfg.blocks[0].max == Vec2(7.5, 0.0));
  CHECK(cfg.blocks[1].max == Vec2(-4.0, 1.5));  // reservoir: Bw = 20 m, Hw = 1.5 m
  CHECK(cfg.blocks[2].min == Vec2(-4.0, 0.0));
  CHECK(cfg.blocks[2].max == Vec2(7.5, 0.25));
  // The paper's particle counts imply ~48.6 m^2 of fluid: ours is 30 + 31.5 x 0.52 + 2.875 m^2.
  Real total = 0;
  for (const auto& blk : cfg.blocks) total += area(blk);
  CHECK(total == Approx(30 + 31.5 * 0.52 + 2.875));
  const auto fine = apps::load_app_scene(kBridge, {"discretisation.dx=0.005"});
  CHECK(fine.blocks[0].min[1] == Approx(-0.5).epsilon(1e-12));  // a whole number of layers
  REQUIRE(cfg.walls.size() == 2);
  CHECK(to_string(cfg.walls[1].shape) == "rectangle");
  CHECK(cfg.walls[1].min == Vec2(0.0, 0.5));
  CHECK(cfg.walls[1].max == Vec2(3.0, 0.8));
}

TEST_CASE("bridge template: a deck dipping into the tailwater splits the water around it",
          "[config][bridge]") {
  const auto cfg =
      apps::load_app_scene(kBridge, {"bridge.opening_height=0.1", "bridge.deck_thickness=0.1"});
  // bed, reservoir, water under the deck, upstream and downstream of the deck, above the deck
  REQUIRE(cfg.blocks.size() == 6);
  Real water = 0;
  for (const auto& blk : cfg.blocks)
    if (blk.phase == "water") water += area(blk);
  CHECK(water == Approx(30 + 11.5 * 0.25 - 3.0 * 0.1));  // the deck's volume is not water
}

TEST_CASE("bridge template: a deck thinner than the kernel reaches across is warned of",
          "[config][bridge]") {
  // The water particles nearest the deck sit dx/2 from its faces, so those above and below a
  // deck of thickness t are t + dx apart; the cubic spline reaches 2h = 2.6 dx (h_over_dx 1.3).
  const auto warning = [](const char* thickness, Real dx) {
    const auto cfg =
        apps::load_app_scene(kBridge, {std::string("bridge.deck_thickness=") + thickness,
                                       "discretisation.dx=" + std::to_string(dx)});
    return apps::deck_thickness_warning(apps::bridge_config(cfg), cfg.discretisation.dx,
                                        2 * cfg.h());
  };
  CHECK(warning("0.3", 0.04).empty());  // the default: 0.34 m apart, support 0.104 m
  CHECK(warning("0.3", 0.16).empty());  // 0.46 m against 0.416 m
  CHECK(warning("0.1", 0.04).empty());  // 0.14 m against 0.104 m
  // 0.18 m apart against a support of 0.208 m: the thin deck at dx = 8 cm lets the water through
  const std::string w = warning("0.1", 0.08);
  CHECK(w.find("bridge.deck_thickness = 0.1 m") != std::string::npos);
  CHECK(w.find("dx <= 0.0625 m") != std::string::npos);  // t + dx = 2.6 dx at dx = t / 1.6
  CHECK_FALSE(warning("0.3", 0.2).empty());              // 0.5 m against 0.52 m
}

TEST_CASE("bridge template: errors name the key and the allowed range", "[config][bridge]") {
  SECTION("opening height") {
    const auto e = error_of({"bridge.opening_height=-0.1"});
    CHECK(e.find("bridge.opening_height") != std::string::npos);
    CHECK(e.find("> 0 m") != std::string::npos);
  }
  SECTION("tailwater above the reservoir") {
    const auto e = error_of({"bridge.tailwater_depth=2.0"});
    CHECK(e.find("bridge.tailwater_depth") != std::string::npos);
    CHECK(e.find("reservoir_height") != std::string::npos);
  }
  SECTION("deck above the tank") {
    const auto e = error_of({"bridge.deck_thickness=5.0"});
    CHECK(e.find("bridge.deck_thickness") != std::string::npos);
  }
  SECTION("unknown key with a hint") {
    const auto e = error_of({"bridge.opening_heigth=0.3"});
    CHECK(e.find("opening_height") != std::string::npos);
  }
  SECTION("explicit geometry alongside the template") {
    const auto e = error_of({}, R"(
[bridge]
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[time]
end = 1.0
[discretisation]
dx = 0.05
[phases.water]
c0 = 10.0
[phases.sand]
c0 = 10.0
rheology = "hbp"
viscosity_cap = 10.0
)");
    CHECK(e.find("[domain] cannot be given together with [bridge]") != std::string::npos);
  }
}

TEST_CASE("bridge template: docs/config.md's [bridge] table is the template's", "[config][docs]") {
  std::ifstream in(std::string(SPH_SOURCE_DIR) + "/docs/config.md");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  REQUIRE(doc.find("<!-- schema: bridge -->") != std::string::npos);
  const std::string fresh = refresh_config_reference(doc, apps::app_templates());
  if (fresh != doc) {
    const std::string expected = std::string(SPH_BIN_DIR) + "/config.md.expected";
    std::ofstream(expected) << fresh;
    FAIL("docs/config.md's [bridge] table is not the template's: cp " + expected +
         " docs/config.md");
  }
  CHECK(template_reference_table(apps::bridge_template())
            .find("| `opening_height` | float | m | `0.5` | (0, 100] | hb: deck underside") !=
        std::string::npos);
}

TEST_CASE("bridge template: the near field starts at an inflow fed by the 1D dam break",
          "[config][bridge]") {
  const auto cfg =
      apps::load_app_scene(std::string(SPH_SOURCE_DIR) + "/configs/bridge_scour_nearfield.toml");
  const apps::BridgeConfig b = apps::bridge_config(cfg);
  CHECK(b.near_field == 6.0);
  CHECK(b.x_start() == -6.0);
  CHECK(cfg.domain.min[0] == -6.0);  // the inflow's side
  // Bed from the inflow, reservoir from the inflow to the gate: 2 m of the 20 m.
  CHECK(cfg.blocks[0].min[0] == -6.0);
  CHECK(cfg.blocks[1].min == Vec2(-6.0, 0.0));
  CHECK(cfg.blocks[1].max == Vec2(-4.0, 1.5));
  Real total = 0;
  for (const auto& blk : cfg.blocks) total += area(blk);
  CHECK(total == Approx(2 * 1.5 + 13.5 * 0.52 + 2.875));  // against 49.2 m^2 of the full flume
  REQUIRE(cfg.walls.size() == 4);
  CHECK(cfg.walls[1].min == Vec2(0.0, 0.5));  // the deck stays walls[1] (its force is read there)
  REQUIRE(cfg.open_boundaries.size() == 1);
  const OpenBoundaryConfig& in = cfg.open_boundaries[0];
  CHECK(in.type == OpenBoundaryType::inflow);
  CHECK(in.side == 0);
  CHECK(in.from == 0.0);
  CHECK(in.layers == 3);
  // Stoker at x = -6 m, 2 m behind the gate: still at Hw until the rarefaction's head arrives
  // after 2 m / sqrt(g Hw) = 0.52 s, then on the fan, h = (2 c_l - xi)^2 / (9 g), xi = (x - x0)/t.
  const Real c_l = std::sqrt(9.81 * 1.5), t_head = 2.0 / c_l;
  CHECK(in.depth.at(0.9 * t_head) == 1.5);
  CHECK(in.velocity.at(0.9 * t_head) == 0.0);
  for (const Real t : {1.0, 2.0, 4.0}) {
    const Real xi = -2.0 / t, fan = (2 * c_l - xi) * (2 * c_l - xi) / (9 * 9.81);
    CHECK(in.depth.at(t) == Approx(fan).epsilon(2e-4));  // linear between 2% steps
    CHECK(in.velocity.at(t) == Approx(2 * (c_l + xi) / 3).epsilon(2e-3));
  }
  // A near field outside the reservoir, and a missing table, are errors naming the key.
  CHECK(error_of({"bridge.near_field=3.0"}).find("bridge.near_field = 3 m is out of range") !=
        std::string::npos);
  CHECK(error_of({"bridge.near_field=6.0", "bridge.inflow=\"/nonexistent/section.csv\""})
            .find("cannot open the open-boundary table") != std::string::npos);
}

TEST_CASE(
    "configs/bridge_scour_paper.toml is the default scene with the paper's sediment equations",
    "[config][bridge]") {
  const std::string dir = std::string(SPH_SOURCE_DIR) + "/configs/";
  const auto paper = apps::load_app_scene(dir + "bridge_scour_paper.toml");
  const int sand = paper.phase_index("sand");
  REQUIRE(sand >= 0);
  CHECK(paper.phases[sand].dp_matching == "compression_cone");
  CHECK(paper.phases[sand].dp_pressure == "trace");
  CHECK(paper.phases[sand].hbp_convention == "paper");
  // Everything else is configs/bridge_scour.toml's: the default with the three keys set resolves
  // to the same scene (the title aside).
  const auto ours = apps::load_app_scene(
      dir + "bridge_scour.toml",
      {"phases.sand.dp_matching=\"compression_cone\"", "phases.sand.dp_pressure=\"trace\"",
       "phases.sand.hbp_convention=\"paper\"", "title=\"" + paper.title + "\""});
  CHECK(ours.physics_json == paper.physics_json);
}
