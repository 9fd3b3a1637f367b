// Scene-file parser: the geometry's checks (blocks inside the domain, walls, gates).
#include <catch2/catch.hpp>
#include <sph/scene/config.hpp>
#include <string>

#include "config_test_helpers.hpp"

using namespace sph::test;

TEST_CASE("blocks must lie inside the domain", "[config]") {
  const ConfigError e = error_of(with("max = [0.5, 0.4]", "max = [2.5, 0.4]"));
  CHECK(e.key() == "blocks[0].max");
  CHECK(e.line() == 14);
  require_contains(e.what(), {"outside the domain", "domain.max = [2, 1] m"});

  const ConfigError lo =
      error_of(with("min = [0.0, 0.0]\nmax = [0.5", "min = [-0.1, 0.0]\nmax = [0.5"));
  CHECK(lo.key() == "blocks[0].min");

  // Within the 1e-9 m tolerance.
  CHECK_NOTHROW(parse(with("max = [0.5, 0.4]", "max = [2.0000000001, 0.4]")));
}

TEST_CASE("walls: tank geometry and overlap with blocks", "[config]") {
  // dx = 0.02, h = 0.026: layers = 0 gives ceil(2h/dx) = 3 layers, a 0.06 m band.
  const std::string scene =
      with("min = [0.0, 0.0]\nmax = [0.5, 0.4]", "min = [0.1, 0.1]\nmax = [0.5, 0.4]");
  SECTION("a block inside a tank is fine") {
    const SceneConfig c = parse(scene + "[[walls]]\nmin = [0.1, 0.1]\nmax = [1.9, 0.95]\n");
    REQUIRE(c.walls.size() == 1);
    CHECK(to_string(c.walls[0].shape) == "tank");
    CHECK(c.walls[0].layers == 0);
  }
  SECTION("a block overlapping the tank's wall band") {
    const ConfigError e = error_of(scene + "[[walls]]\nmin = [0.2, 0.1]\nmax = [1.9, 0.95]\n");
    CHECK(e.key() == "blocks[0]");
    CHECK(e.line() == 11);
    require_contains(e.what(), {"blocks[0]", "overlaps walls[0]", "left wall"});
  }
  SECTION("a block overlapping a wall rectangle") {
    const ConfigError e =
        error_of(scene + "[[walls]]\nshape = \"rectangle\"\nmin = [0.45, 0.0]\nmax = [0.6, 0.2]\n");
    CHECK(e.key() == "blocks[0]");
    require_contains(e.what(), {"overlaps walls[0]", "rectangle"});
  }
  SECTION("touching is not overlapping") {
    CHECK_NOTHROW(
        parse(scene + "[[walls]]\nshape = \"rectangle\"\nmin = [0.5, 0.0]\nmax = [0.6, 0.2]\n"));
  }
  SECTION("the tank and its wall band must lie inside the domain") {
    const ConfigError e = error_of(scene + "[[walls]]\nmin = [0.05, 0.1]\nmax = [1.9, 0.95]\n");
    CHECK(e.key() == "walls[0]");
    CHECK(e.line() == 15);
    require_contains(e.what(), {"not inside the domain", "3 layers"});
    // With explicit layers the band is thinner and fits.
    CHECK_NOTHROW(parse(scene + "[[walls]]\nmin = [0.05, 0.1]\nmax = [1.9, 0.95]\nlayers = 2\n"));
    // A lid must fit too.
    const ConfigError lid =
        error_of(scene + "[[walls]]\nmin = [0.1, 0.1]\nmax = [1.9, 0.95]\nopen_top = false\n");
    CHECK(lid.key() == "walls[0]");
  }
  SECTION("no side band with a periodic domain") {
    const std::string periodic =
        with("max = [2.0, 1.0]", "max = [2.0, 1.0]\nperiodic_x = true", scene);
    CHECK_NOTHROW(parse(periodic + "[[walls]]\nmin = [0.0, 0.1]\nmax = [2.0, 0.95]\n"));
    // The floor band still has to fit.
    const ConfigError e = error_of(periodic + "[[walls]]\nmin = [0.0, 0.0]\nmax = [2.0, 0.95]\n");
    CHECK(e.key() == "walls[0]");
  }
  SECTION("a rectangle must lie inside the domain") {
    const ConfigError e =
        error_of(scene + "[[walls]]\nshape = \"rectangle\"\nmin = [1.5, 0.0]\nmax = [2.5, 0.2]\n");
    CHECK(e.key() == "walls[0].max");
  }
}

TEST_CASE("gates", "[config]") {
  const SceneConfig c =
      parse(kMinimal + "[[gates]]\nmin = [0.5, 0.0]\nmax = [0.54, 0.6]\nremove_time = 0.1\n");
  REQUIRE(c.gates.size() == 1);
  CHECK(c.gates[0].remove_time == 0.1);
  const ConfigError e = error_of(kMinimal + "[[gates]]\nmin = [0.5, 0.0]\nmax = [0.54, 1.6]\n");
  CHECK(e.key() == "gates[0].max");
  require_contains(e.what(), {"outside the domain"});
  const ConfigError m = error_of(kMinimal + "[[gates]]\nmin = [0.5, 0.0]\n");
  CHECK(m.key() == "gates[0].max");
  require_contains(m.what(), {"required key 'max'"});
}
