// Scene-file keys of non-Newtonian phases: values, defaults and the errors that protect them.
#include <catch2/catch.hpp>
#include <sph/scene/builder.hpp>
#include <sph/scene/config.hpp>
#include <string>

using namespace sph;

namespace {

std::string scene(const std::string& phases) {
  return R"(
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[time]
end = 0.1
[discretisation]
dx = 0.05
)" + phases +
         R"(
[[blocks]]
phase = "sand"
min = [0.1, 0.1]
max = [0.5, 0.5]
)";
}

std::string error_of(const std::string& text) {
  try {
    parse_scene_config(text, "rheology.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an hbp phase reads its rheology keys with defaults", "[config][rheology]") {
  const auto cfg = parse_scene_config(scene(R"(
[phases.sand]
rho0 = 1800.0
c0 = 20.0
rheology = "hbp"
dynamic_viscosity = 0.5
viscosity_cap = 200.0
friction_angle = 35.0
)"),
                                      "rheology.toml");
  const auto& ph = cfg.phases[0];
  CHECK(ph.rheology == "hbp");
  CHECK(ph.viscosity_cap == 200.0);
  CHECK(ph.friction_angle == 35.0);
  CHECK(ph.power_index == 1.0);
  CHECK(ph.papanastasiou_m == 100.0);
  CHECK(ph.yield_criterion == "drucker_prager");
  CHECK(ph.dp_matching == "plane_strain");
  CHECK(cfg.resolved_json.find("\"dp_matching\": \"plane_strain\"") != std::string::npos);
  const auto model = make_model(cfg);
  REQUIRE(model.rheology.size() == 1);
  CHECK(model.rheology[0].hbp);
  CHECK(model.rheology[0].dp.a ==
        Approx(3 * std::tan(35 * M_PI / 180) /
               std::sqrt(9 + 12 * std::pow(std::tan(35 * M_PI / 180), 2))));
  CHECK(model.max_kinematic_viscosity() == Approx(200.0 / 1800.0));
}

TEST_CASE("rheology keys are checked", "[config][rheology]") {
  SECTION("viscosity_cap is required for hbp") {
    const auto e = error_of(scene("[phases.sand]\nc0 = 20.0\nrheology = \"hbp\"\n"));
    CHECK(e.find("viscosity_cap") != std::string::npos);
    CHECK(e.find("rheology.toml") != std::string::npos);
  }
  SECTION("hbp keys on a Newtonian phase are errors") {
    const auto e = error_of(scene("[phases.sand]\nc0 = 20.0\nfriction_angle = 30.0\n"));
    CHECK(e.find("phases.sand.friction_angle") != std::string::npos);
    CHECK(e.find("only to rheology = \"hbp\"") != std::string::npos);
  }
  SECTION("friction angle range") {
    const auto e =
        error_of(scene("[phases.sand]\nc0 = 20.0\nrheology = \"hbp\"\nviscosity_cap = "
                       "10.0\nfriction_angle = 75.0\n"));
    CHECK(e.find("phases.sand.friction_angle") != std::string::npos);
    CHECK(e.find("deg") != std::string::npos);
  }
  SECTION("matching names") {
    const auto e =
        error_of(scene("[phases.sand]\nc0 = 20.0\nrheology = \"hbp\"\nviscosity_cap = "
                       "10.0\ndp_matching = \"cone\"\n"));
    CHECK(e.find("compression_cone") != std::string::npos);
  }
  SECTION("suspension model names") {
    const auto e =
        error_of(scene("[phases.water]\nc0 = 20.0\n[phases.sand]\nc0 = 20.0\nrheology = "
                       "\"hbp\"\nviscosity_cap = 10.0\nsuspension_viscosity = \"einstein\"\n"));
    CHECK(e.find("phases.sand.suspension_viscosity") != std::string::npos);
    CHECK(e.find("vand") != std::string::npos);
  }
  SECTION("porosity range") {
    const auto e = error_of(scene(
        "[phases.sand]\nc0 = 20.0\nrheology = \"hbp\"\nviscosity_cap = 10.0\nporosity = 1.2\n"));
    CHECK(e.find("phases.sand.porosity") != std::string::npos);
    CHECK(e.find("0.9") != std::string::npos);
  }
}
