// The sweep file of scour_sweep (configs/scour_sweep.toml): the cases it defines and the errors
// that protect it.
#include <catch2/catch.hpp>
#include <common/bridge_template.hpp>
#include <filesystem>
#include <fstream>
#include <sph/scene/config.hpp>
#include <string>
#include <sweep/sweep_config.hpp>

using namespace sph;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_sweep_config(text, "dir/sweep.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kAxes = "opening_heights = [0.3, 0.5]\nsediment_densities = [1800, 2000.0]\n";

}  // namespace

TEST_CASE("sweep file: the repository's sweep is the paper's 5 x 3 grid on the bridge scene",
          "[sweep]") {
  const auto cfg = load_sweep_config(std::string(SPH_SOURCE_DIR) + "/configs/scour_sweep.toml");
  CHECK(cfg.opening_heights == std::vector<Real>{0.3, 0.4, 0.5, 0.6, 0.7});
  CHECK(cfg.sediment_densities == std::vector<Real>{1800, 2000, 2200});
  CHECK(cfg.scene == std::string(SPH_SOURCE_DIR) + "/configs/bridge_scour.toml");
  const auto cases = cfg.cases();
  REQUIRE(cases.size() == 15);
  CHECK(cases[7].index == 7);
  CHECK(cases[7].opening_height == 0.5);
  CHECK(cases[7].sediment_density == 2000);
  CHECK(cases[7].folder == "case_7_hb0.5_rho2000");
  // Each case's overrides read back exactly in the base scene.
  std::vector<std::string> set = cfg.sets;
  for (const auto& s : sweep_case_overrides(cases[7], "sand")) set.push_back(s);
  const auto scene = apps::load_app_scene(cfg.scene, set);
  CHECK(apps::bridge_config(scene).opening_height == 0.5);
  CHECK(scene.phases[scene.phase_index("sand")].rho0 == 2000);
  CHECK_FALSE(scene.output.snapshots);
}

TEST_CASE("sweep file: defaults, integers, relative and absolute scene paths", "[sweep]") {
  auto cfg = parse_sweep_config(kAxes, "dir/sweep.toml");
  CHECK(cfg.scene.empty());
  CHECK(cfg.sets.empty());
  CHECK(cfg.sediment_densities == std::vector<Real>{1800, 2000});
  CHECK(cfg.cases()[1].folder == "case_1_hb0.5_rho1800");
  CHECK(cfg.cases()[2].folder == "case_2_hb0.3_rho2000");
  cfg = parse_sweep_config("scene = \"../configs/b.toml\"\n" + kAxes, "dir/sweep.toml");
  CHECK(cfg.scene == "configs/b.toml");
  cfg = parse_sweep_config("scene = \"/abs/b.toml\"\nset = [\"time.end=0.5\"]\n" + kAxes, "x");
  CHECK(cfg.scene == "/abs/b.toml");
  CHECK(cfg.sets == std::vector<std::string>{"time.end=0.5"});
  SweepCase c;
  c.opening_height = 0.1 + 0.2;  // 0.30000000000000004: written with every digit it needs
  c.sediment_density = 1800;
  CHECK(sweep_case_overrides(c, "grains") ==
        std::vector<std::string>{"bridge.opening_height=0.30000000000000004",
                                 "phases.grains.rho0=1800.0"});
}

TEST_CASE("sweep file: bad input names the file, line, key and allowed range", "[sweep]") {
  using Catch::Contains;
  CHECK_THAT(error_of(kAxes + "opening_height = [0.5]\n"),
             Contains("dir/sweep.toml:3: key 'opening_height': unknown key (did you mean "
                      "'opening_heights'?)"));
  CHECK_THAT(error_of(kAxes + "[bridge]\nx = 1\n"),
             Contains("key 'bridge': unknown key") && Contains("no tables"));
  CHECK_THAT(
      error_of("opening_heights = []\nsediment_densities = [1800]\n"),
      Contains("dir/sweep.toml:1: key 'opening_heights': empty list") && Contains("each > 0 m"));
  CHECK_THAT(error_of("opening_heights = [0.5]\nsediment_densities = [1800, -1]\n"),
             Contains("dir/sweep.toml:2: key 'sediment_densities[1]': -1 kg/m^3 is out of "
                      "range: must be > 0 kg/m^3 and <= 100000 kg/m^3"));
  CHECK_THAT(error_of("opening_heights = [0.5, 0]\nsediment_densities = [1800]\n"),
             Contains("key 'opening_heights[1]': 0 m is out of range: must be > 0 m"));
  CHECK_THAT(error_of("opening_heights = [0.5, nan]\nsediment_densities = [1800]\n"),
             Contains("key 'opening_heights[1]'") && Contains("out of range"));
  CHECK_THAT(error_of("opening_heights = [0.5, 0.5]\nsediment_densities = [1800]\n"),
             Contains("key 'opening_heights[1]': 0.5 m repeats opening_heights[0]"));
  CHECK_THAT(error_of("opening_heights = 0.5\nsediment_densities = [1800]\n"),
             Contains("key 'opening_heights': wrong type: expected a non-empty array"));
  CHECK_THAT(error_of("opening_heights = [\"a\"]\nsediment_densities = [1800]\n"),
             Contains("key 'opening_heights[0]': wrong type: expected a number > 0 m, got a "
                      "string"));
  CHECK_THAT(error_of(kAxes + "set = [\"time.end\"]\n"),
             Contains("dir/sweep.toml:3: key 'set[0]': malformed override \"time.end\""));
  CHECK_THAT(error_of(kAxes + "set = [\"bridge.opening_height=0.4\"]\n"),
             Contains("key 'set[0]'") && Contains("sweep's own axis"));
  CHECK_THAT(error_of(kAxes + "set = [1]\n"), Contains("key 'set[0]': wrong type"));
  CHECK_THAT(error_of(kAxes + "scene = \"\"\n"), Contains("key 'scene': empty path"));
  CHECK_THAT(error_of(kAxes + "scene = 3\n"), Contains("key 'scene': wrong type"));
  CHECK_THAT(error_of(kAxes + "opening_heights = [1]\n"), Contains("malformed TOML"));
  CHECK_THAT(error_of("x"), Contains("dir/sweep.toml:1: malformed TOML"));
  try {
    load_sweep_config("/nonexistent/sweep.toml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Contains("/nonexistent/sweep.toml: cannot open sweep file"));
  }
}

TEST_CASE("sweep file: further axes over any scene key, and lists left to the scene", "[sweep]") {
  const std::string text =
      "sediment_densities = [1800]\n"
      "[[axes]]\nkey = \"phases.sand.friction_angle\"\nvalues = [30, 35.5]\n"
      "[[axes]]\nkey = \"phases.sand.dp_matching\"\nvalues = [\"plane_strain\", "
      "\"mohr_coulomb\"]\n";
  auto cfg = parse_sweep_config(text, "dir/sweep.toml");
  CHECK(cfg.opening_heights.empty());  // the base scene's, filled in by scour_sweep
  REQUIRE(cfg.axes.size() == 2);
  CHECK(cfg.axes[0].key == "phases.sand.friction_angle");
  CHECK(cfg.axes[0].name == "friction_angle");
  CHECK(cfg.axes[0].values == std::vector<std::string>{"30", "35.5"});  // the integer stays one
  CHECK(cfg.axes[1].values == std::vector<std::string>{"\"plane_strain\"", "\"mohr_coulomb\""});
  CHECK(cfg.axes[1].labels == std::vector<std::string>{"plane_strain", "mohr_coulomb"});
  cfg.opening_heights = {0.5};
  const auto cases = cfg.cases();
  REQUIRE(cases.size() == 4);  // the last axis fastest
  CHECK(cases[1].axis_value == std::vector<int>{0, 1});
  CHECK(cases[2].axis_value == std::vector<int>{1, 0});
  CHECK(cases[2].folder == "case_2_hb0.5_rho1800_friction_angle35.5_dp_matchingplane_strain");
  CHECK_FALSE(cases[1].same_point(cases[2]));
  // The overrides read back in the repository's bridge scene.
  std::vector<std::string> set;
  for (const auto& s : sweep_case_overrides(cases[1], "sand", 1e-3, cfg.axes)) set.push_back(s);
  CHECK(set.back() == "phases.sand.dp_matching=\"mohr_coulomb\"");
  const auto scene =
      apps::load_app_scene(std::string(SPH_SOURCE_DIR) + "/configs/bridge_scour.toml", set);
  const auto& sand = scene.phases[scene.phase_index("sand")];
  CHECK(sand.friction_angle == 30);
  CHECK(sand.rho0 == 1800);
  // An ensemble's members share the point.
  cfg.ensemble = 2;
  CHECK(cfg.cases()[0].same_point(cfg.cases()[1]));
  CHECK(cfg.cases()[1].folder ==
        "case_1_hb0.5_rho1800_friction_angle30_dp_matchingplane_strain_m1");
}

TEST_CASE("sweep file: a bad axis names its key and place", "[sweep]") {
  using Catch::Contains;
  const std::string head = "[[axes]]\n";
  CHECK_THAT(error_of(head + "key = \"x..y\"\nvalues = [1]\n"),
             Contains("dir/sweep.toml:2: key 'axes[0].key'") && Contains("not a scene key"));
  CHECK_THAT(error_of(head + "values = [1]\n"), Contains("key 'axes[0].key': required key 'key'"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\n"),
             Contains("key 'axes[0].values': required key 'values'"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\nvalues = []\n"),
             Contains("key 'axes[0].values': empty list"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\nvalues = [1, \"x\"]\n"),
             Contains("key 'axes[0].values[1]'") && Contains("of one kind"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\nvalues = [1, 1]\n"),
             Contains("key 'axes[0].values[1]': 1 repeats axes[0].values[0]"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\nvalues = [[1]]\n"),
             Contains("key 'axes[0].values[0]': wrong type"));
  CHECK_THAT(error_of(head + "key = \"a.b\"\nvalues = [1]\nunit = \"m\"\n"),
             Contains("key 'axes[0].unit': unknown key"));
  CHECK_THAT(
      error_of(head + "key = \"a.b\"\nvalues = [1]\n" + head + "key = \"a.b\"\nvalues = [2]\n"),
      Contains("key 'axes[1].key': \"a.b\" repeats axes[0]"));
  CHECK_THAT(error_of(head + "key = \"bridge.opening_height\"\nvalues = [1]\n"),
             Contains("list it in 'opening_heights'"));
  CHECK_THAT(error_of(head + "key = \"discretisation.perturbation_seed\"\nvalues = [1]\n"),
             Contains("the ensemble's"));
  CHECK_THAT(error_of("axes = [1]\n"), Contains("key 'axes': wrong type"));
  CHECK_THAT(error_of("set = [\"a.b=3\"]\n" + head + "key = \"a.b\"\nvalues = [1]\n"),
             Contains("key 'set[0]'") && Contains("sets the key of axes[0]"));
}

TEST_CASE("sweep file: an inflow section per opening height for the near field", "[sweep]") {
  using Catch::Contains;
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "libsph_sweep_inflows";
  fs::create_directories(dir / "sections");
  for (const char* name : {"hb03.csv", "hb05.csv"})
    std::ofstream(dir / "sections" / name) << "time_s,depth_m,velocity_m_per_s\n0,1.0,0\n";
  const std::string source = (dir / "sweep.toml").string();
  const std::string text = kAxes + "inflows = [\"sections/hb03.csv\", \"" +
                           (dir / "sections" / "hb05.csv").string() + "\"]\n";
  const auto cfg = parse_sweep_config(text, source);
  const std::string a = (dir / "sections" / "hb03.csv").string();
  const std::string b = (dir / "sections" / "hb05.csv").string();
  CHECK(cfg.inflows == std::vector<std::string>{a, b});  // relative: from the sweep file's folder
  const auto cases = cfg.cases();                        // densities outer: hb 0.3, 0.5, 0.3, 0.5
  REQUIRE(cases.size() == 4);
  CHECK(cases[0].inflow == a);
  CHECK(cases[1].inflow == b);
  CHECK(cases[2].inflow == a);
  CHECK(cases[3].inflow == b);
  CHECK(cases[1].folder == "case_1_hb0.5_rho1800");  // the inflow follows hb: no folder part
  const auto set = sweep_case_overrides(cases[1], "sand");
  CHECK(set == std::vector<std::string>{"bridge.opening_height=0.5", "phases.sand.rho0=1800.0",
                                        "bridge.inflow=\"" + b + "\""});
  // Without inflows the cases keep the scene's.
  CHECK(parse_sweep_config(kAxes, source).cases()[0].inflow.empty());
  const auto error = [&](const std::string& t) {
    try {
      parse_sweep_config(t, source);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error(kAxes + "inflows = [\"sections/hb03.csv\"]\n"),
             Contains("key 'inflows': 1 paths for 2 opening heights"));
  CHECK_THAT(error(kAxes + "inflows = [\"sections/hb03.csv\", \"sections/none.csv\"]\n"),
             Contains(":3: key 'inflows[1]': no such file") && Contains("none.csv") &&
                 Contains("--record-section"));
  CHECK_THAT(error(kAxes + "inflows = [\"sections/hb03.csv\", 3]\n"),
             Contains("key 'inflows[1]': expected a section.csv path, got"));
  CHECK_THAT(error(kAxes + "inflows = \"sections/hb03.csv\"\n"),
             Contains("key 'inflows': wrong type"));
  CHECK_THAT(error("sediment_densities = [1800]\ninflows = [\"sections/hb03.csv\"]\n"),
             Contains("key 'inflows': needs 'opening_heights'"));
  CHECK_THAT(error(text + "set = [\"bridge.inflow=\\\"x.csv\\\"\"]\n"),
             Contains("key 'set[0]'") && Contains("'inflows' gives per opening height"));
  CHECK_THAT(error(text + "[[axes]]\nkey = \"bridge.inflow\"\nvalues = [\"x.csv\"]\n"),
             Contains("key 'axes[0].key': the inflow is given per opening height"));
  fs::remove_all(dir);
}
