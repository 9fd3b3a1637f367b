// Scene-file parser: values and defaults, every class of error, overrides and resolved_json.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

#include "config_test_helpers.hpp"

using namespace sph::test;

TEST_CASE("a full scene parses with the right values, in file order", "[config]") {
  const std::string text = R"(
title = "tank with two fluids"
[domain]
min = [-0.5, -0.5]
max = [3, 2.5]
periodic_x = false
[time]
start = -0.2
end = 2.5
output_interval = 0.05
timeseries_interval = 0.001
progress_interval = 10
[gravity]
g = [0.5, -9.0]
[discretisation]
dx = 0.01
h_over_dx = 2.0
kernel = "cubic_spline"
[numerics]
integrator = "symplectic"
time_step = "fixed"
dt = 2e-5
cfl = 0.3
force_factor = 0.5
viscous_factor = 0.25
density_diffusion = "molteni_colagrossi"
delta = 0.2
artificial_viscosity = 0.01
viscosity_operator = "morris"
boundary = "dynamic"
[phases.water]
rho0 = 998
c0 = 30
dynamic_viscosity = 1e-3
rheology = "newtonian"
[phases.oil]
rho0 = 900.0
c0 = 25.0
dynamic_viscosity = 0.05
[[blocks]]
phase = "oil"
min = [0.0, 0.0]
max = [1.0, 0.5]
velocity = [0.1, 0]
hydrostatic = false
[[blocks]]
phase = "water"
min = [1.0, 0.0]
max = [2.0, 0.5]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [2.5, 2.0]
layers = 4
open_top = false
[[walls]]
shape = "rectangle"
min = [2.9, -0.5]
max = [3.0, 0.0]
velocity = [1.0, 0.0]
[[gates]]
min = [2.0, 0.0]
max = [2.04, 1.0]
remove_time = 0.0
[output]
snapshots = false
[diagnostics]
front = true
front_bin = 3
)";
  const SceneConfig c = parse(text);
  CHECK(c.source == "scene.toml");
  CHECK(c.title == "tank with two fluids");
  CHECK(c.domain.min == sph::Vec2(-0.5, -0.5));
  CHECK(c.domain.max == sph::Vec2(3.0, 2.5));
  CHECK_FALSE(c.domain.periodic_x);
  CHECK(c.time.start == -0.2);
  CHECK(c.time.end == 2.5);
  CHECK(c.time.output_interval == 0.05);
  CHECK(c.time.timeseries_interval == 0.001);
  CHECK(c.time.progress_interval == 10.0);
  CHECK(c.gravity == sph::Vec2(0.5, -9.0));
  CHECK(c.discretisation.dx == 0.01);
  CHECK(c.discretisation.h_over_dx == 2.0);
  CHECK(c.discretisation.kernel == "cubic_spline");
  CHECK(c.h() == Approx(0.02));
  CHECK(to_string(c.numerics.integrator) == "symplectic");
  CHECK(to_string(c.numerics.time_step) == "fixed");
  CHECK(c.numerics.dt == 2e-5);
  CHECK(c.numerics.cfl == 0.3);
  CHECK(c.numerics.force_factor == 0.5);
  CHECK(c.numerics.viscous_factor == 0.25);
  CHECK(to_string(c.numerics.density_diffusion) == "molteni_colagrossi");
  CHECK(c.numerics.delta == 0.2);
  CHECK(c.numerics.artificial_viscosity == 0.01);
  CHECK(to_string(c.numerics.viscosity_operator) == "morris");
  CHECK(to_string(c.numerics.boundary) == "dynamic");

  // File order, not toml++'s alphabetical order: water is phase 0.
  REQUIRE(c.phases.size() == 2);
  CHECK(c.phases[0].name == "water");
  CHECK(c.phases[0].rho0 == 998.0);  // an integer where a float is expected
  CHECK(c.phases[0].c0 == 30.0);
  CHECK(c.phases[1].name == "oil");
  CHECK(c.phases[1].dynamic_viscosity == 0.05);
  CHECK(c.phases[1].rheology == "newtonian");
  CHECK(c.phase_index("water") == 0);
  CHECK(c.phase_index("oil") == 1);

  REQUIRE(c.blocks.size() == 2);
  CHECK(c.blocks[0].phase == "oil");
  CHECK(c.blocks[0].max == sph::Vec2(1.0, 0.5));
  CHECK(c.blocks[0].velocity == sph::Vec2(0.1, 0.0));
  CHECK_FALSE(c.blocks[0].hydrostatic);
  CHECK(c.blocks[1].hydrostatic);
  CHECK(c.blocks[1].velocity == sph::Vec2(0, 0));

  REQUIRE(c.walls.size() == 2);
  CHECK(to_string(c.walls[0].shape) == "tank");
  CHECK(c.walls[0].layers == 4);
  CHECK_FALSE(c.walls[0].open_top);
  CHECK(to_string(c.walls[1].shape) == "rectangle");
  CHECK(c.walls[1].velocity == sph::Vec2(1.0, 0.0));
  CHECK(c.walls[1].layers == 0);
  CHECK(c.walls[1].open_top);

  REQUIRE(c.gates.size() == 1);
  CHECK(c.gates[0].max == sph::Vec2(2.04, 1.0));
  CHECK(c.gates[0].remove_time == 0.0);
  CHECK_FALSE(c.output.snapshots);
  CHECK(c.diagnostics.front);
  CHECK(c.diagnostics.front_bin == 3.0);

  // resolved_json keeps the phases in file order too.
  const auto water = c.resolved_json.find("\"water\": {");
  const auto oil = c.resolved_json.find("\"oil\": {");
  REQUIRE(water != std::string::npos);
  REQUIRE(oil != std::string::npos);
  CHECK(water < oil);
}

TEST_CASE("a minimal scene gets every default", "[config]") {
  const SceneConfig c = parse(kMinimal);
  CHECK(c.title == "minimal");
  CHECK_FALSE(c.domain.periodic_x);
  CHECK(c.time.start == 0.0);
  CHECK(c.time.output_interval == 0.1);
  CHECK(c.time.timeseries_interval == 0.0);
  CHECK(c.time.progress_interval == 5.0);
  CHECK(c.gravity == sph::Vec2(0.0, -9.81));
  CHECK(c.discretisation.h_over_dx == 1.3);
  CHECK(c.discretisation.kernel == "cubic_spline");
  CHECK(to_string(c.numerics.integrator) == "symplectic");
  CHECK(to_string(c.numerics.time_step) == "adaptive");
  CHECK(c.numerics.dt == 1e-5);
  CHECK(c.numerics.cfl == 0.2);
  CHECK(c.numerics.force_factor == 0.25);
  CHECK(c.numerics.viscous_factor == 0.125);
  CHECK(to_string(c.numerics.density_diffusion) == "fourtakas");
  CHECK(c.numerics.delta == 0.1);
  CHECK(c.numerics.artificial_viscosity == 0.0);
  CHECK(to_string(c.numerics.viscosity_operator) == "morris");
  CHECK(to_string(c.numerics.boundary) == "adami");
  REQUIRE(c.phases.size() == 1);
  CHECK(c.phases[0].rho0 == 1000.0);
  CHECK(c.phases[0].dynamic_viscosity == 1e-3);
  CHECK(c.phases[0].rheology == "newtonian");
  REQUIRE(c.blocks.size() == 1);
  CHECK(c.blocks[0].hydrostatic);
  CHECK(c.walls.empty());
  CHECK(c.gates.empty());
  CHECK(c.output.snapshots);
  CHECK_FALSE(c.diagnostics.front);
  CHECK(c.diagnostics.front_bin == 2.0);
}

TEST_CASE("resolved_json shows every key with its default", "[config]") {
  const std::string text = kMinimal + "[[walls]]\nmin = [0.6, 0.1]\nmax = [1.9, 0.9]\n";
  const SceneConfig c = parse(text, {"time.end=0.75"});
  const std::string& j = c.resolved_json;
  REQUIRE(!j.empty());
  CHECK(j.front() == '{');
  for (const char* key : {"title",
                          "domain",
                          "periodic_x",
                          "time",
                          "start",
                          "output_interval",
                          "timeseries_interval",
                          "progress_interval",
                          "gravity",
                          "h_over_dx",
                          "kernel",
                          "integrator",
                          "time_step",
                          "dt",
                          "cfl",
                          "force_factor",
                          "viscous_factor",
                          "density_diffusion",
                          "delta",
                          "artificial_viscosity",
                          "viscosity_operator",
                          "boundary",
                          "rho0",
                          "dynamic_viscosity",
                          "rheology",
                          "velocity",
                          "hydrostatic",
                          "shape",
                          "layers",
                          "open_top",
                          "gates",
                          "output",
                          "snapshots",
                          "diagnostics",
                          "front",
                          "front_bin"}) {
    INFO("key " << key);
    CHECK(j.find("\"" + std::string(key) + "\": ") != std::string::npos);
  }
  // Defaults and overrides: shortest exact numbers, "20.0" for a double, an element a line.
  require_contains(j, {"\"h_over_dx\": 1.3", "\"kernel\": \"cubic_spline\"", "\"cfl\": 0.2,",
                       "\"dt\": 1e-05", "\"c0\": 20.0", "\"g\": [\n      0.0,\n      -9.81\n    ]",
                       "\"end\": 0.75", "\"shape\": \"tank\"", "\"layers\": 0", "\"walls\": [\n",
                       "\"gates\": []", "\"title\": \"minimal\""});
  CHECK(j.find("0.10000000000000001") == std::string::npos);

  // Strings are escaped.
  const SceneConfig q = parse(with("title = \"minimal\"", R"(title = "a \"quoted\"\\ title")"));
  CHECK(q.title == "a \"quoted\"\\ title");
  require_contains(q.resolved_json, {R"("title": "a \"quoted\"\\ title")"});
}

TEST_CASE("the file name and line of an error", "[config]") {
  const ConfigError e = error_of(with("dx = 0.02", "dx = -0.01"));
  CHECK(e.file() == "scene.toml");
  CHECK(e.key() == "discretisation.dx");
  CHECK(e.line() == 8);
  CHECK(std::string(e.what()) ==
        "scene.toml:8: key 'discretisation.dx': discretisation.dx = -0.01 m is out of range: must "
        "be > 0 m and < 1 m (the smallest domain extent)");
}

TEST_CASE("malformed TOML reports the parser's line and description", "[config]") {
  const ConfigError e = error_of(with("c0 = 20.0", "c0 = [20.0,"));
  CHECK(e.file() == "scene.toml");
  CHECK(e.key().empty());
  CHECK(e.line() >= 10);
  require_contains(e.what(), {"scene.toml:", "malformed TOML"});

  const ConfigError dup = error_of(kMinimal + "[domain]\nperiodic_x = true\n");
  CHECK(dup.line() == 15);
  CHECK(dup.key().empty());
}

TEST_CASE("scene files on disk", "[config]") {
  SECTION("a missing file") {
    const std::string path = "/nonexistent-dir-for-sph-tests/scene.toml";
    try {
      sph::load_scene_config(path);
      FAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
      CHECK(e.file() == path);
      require_contains(e.what(), {path, "cannot open scene file"});
    }
  }
  SECTION("a file that exists") {
    const auto path = std::filesystem::temp_directory_path() / "sph_test_config_scene.toml";
    {
      std::ofstream out(path);
      out << kMinimal;
    }
    const SceneConfig c = sph::load_scene_config(path.string(), {"time.end=0.3"});
    CHECK(c.source == path.string());
    CHECK(c.time.end == 0.3);
    std::filesystem::remove(path);
  }
}

TEST_CASE("unknown keys are rejected with a suggestion", "[config]") {
  SECTION("did you mean, in a table") {
    const ConfigError e = error_of(with("dx = 0.02", "dxx = 0.02"));
    CHECK(e.key() == "discretisation.dxx");
    CHECK(e.line() == 8);
    require_contains(
        e.what(), {"scene.toml:8:", "unknown key 'dxx' in [discretisation]; did you mean 'dx'?"});
  }
  SECTION("a misspelt table at the top level") {
    const ConfigError e = error_of(with("[discretisation]", "[discretization]"));
    CHECK(e.key() == "discretization");
    require_contains(e.what(), {"unknown key 'discretization'", "did you mean 'discretisation'?"});
  }
  SECTION("inside a phase") {
    const ConfigError e = error_of(with("c0 = 20.0", "c0 = 20.0\nrho = 1000"));
    CHECK(e.key() == "phases.water.rho");
    CHECK(e.line() == 11);
    require_contains(e.what(), {"[phases.water]", "did you mean 'rho0'?"});
  }
  SECTION("inside a block") {
    const ConfigError e =
        error_of(with("phase = \"water\"", "phase = \"water\"\nhydrostatc = true"));
    CHECK(e.key() == "blocks[0].hydrostatc");
    require_contains(e.what(), {"did you mean 'hydrostatic'?"});
  }
  SECTION("inside a wall") {
    const ConfigError e =
        error_of(kMinimal + "[[walls]]\nmin = [0.5, 0.1]\nmax = [1.5, 0.9]\nlayer = 3\n");
    CHECK(e.key() == "walls[0].layer");
    CHECK(e.line() == 18);
    require_contains(e.what(), {"did you mean 'layers'?"});
  }
  SECTION("far from every key: the allowed keys are listed") {
    const ConfigError e = error_of(with("[time]", "[time]\nwhenever = 3"));
    CHECK(e.key() == "time.whenever");
    require_contains(e.what(), {"unknown key 'whenever' in [time]", "allowed keys are", "'start'",
                                "'end'", "'output_interval'", "'progress_interval'"});
  }
}

TEST_CASE("wrong types are rejected", "[config]") {
  SECTION("a string where a number is expected") {
    const ConfigError e = error_of(with("end = 1.0", "end = \"soon\""));
    CHECK(e.key() == "time.end");
    CHECK(e.line() == 6);
    require_contains(e.what(), {"expected a number", "string", "soon"});
  }
  SECTION("integers are accepted where floats are expected") {
    const SceneConfig c = parse(with("end = 1.0", "end = 2"));
    CHECK(c.time.end == 2.0);
  }
  SECTION("a number where a boolean is expected") {
    const ConfigError e = error_of(with("max = [0.5, 0.4]", "max = [0.5, 0.4]\nhydrostatic = 1"));
    CHECK(e.key() == "blocks[0].hydrostatic");
    require_contains(e.what(), {"expected a boolean"});
  }
  SECTION("a float where an integer is expected") {
    const ConfigError e =
        error_of(kMinimal + "[[walls]]\nmin = [0.5, 0.1]\nmax = [1.5, 0.9]\nlayers = 2.5\n");
    CHECK(e.key() == "walls[0].layers");
    require_contains(e.what(), {"expected an integer"});
  }
  SECTION("a value where a table is expected") {
    const ConfigError e = error_of("gravity = 9.81\n" + kMinimal);
    CHECK(e.key() == "gravity");
    require_contains(e.what(), {"expected a table"});
  }
  SECTION("a component of a vector") {
    const ConfigError e = error_of(with("max = [2.0, 1.0]", "max = [2.0, \"one\"]"));
    CHECK(e.key() == "domain.max");
    require_contains(e.what(), {"must be a number", "one"});
  }
}

TEST_CASE("vectors must have exactly two numbers", "[config]") {
  const ConfigError e =
      error_of(with("min = [0.0, 0.0]\nmax = [0.5", "min = [0.0, 0.0, 0.0]\nmax = [0.5"));
  CHECK(e.key() == "blocks[0].min");
  CHECK(e.line() == 13);
  require_contains(e.what(), {"exactly 2 numbers", "got 3 elements"});

  const ConfigError s = error_of(with("max = [2.0, 1.0]", "max = 2.0"));
  CHECK(s.key() == "domain.max");
  require_contains(s.what(), {"exactly 2 numbers", "floating-point"});
}

TEST_CASE("out-of-range values state the allowed range and unit", "[config]") {
  struct Case {
    std::string from, to, key, message;
  };
  const std::vector<Case> cases = {
      {"dx = 0.02", "dx = 1.5", "discretisation.dx",
       "discretisation.dx = 1.5 m is out of range: must be > 0 m and < 1 m (the smallest domain "
       "extent)"},
      {"dx = 0.02", "dx = 0.02\nh_over_dx = 5", "discretisation.h_over_dx",
       "discretisation.h_over_dx = 5 is out of range: must be >= 0.9 and <= 3"},
      {"end = 1.0", "start = 1.0\nend = 0.5", "time.end",
       "time.end = 0.5 s is out of range: must be > 1 s (time.start)"},
      {"end = 1.0", "end = 1.0\noutput_interval = 0", "time.output_interval",
       "time.output_interval = 0 s is out of range: must be > 0 s"},
      {"end = 1.0", "end = 1.0\ntimeseries_interval = -1", "time.timeseries_interval",
       "must be >= 0 s"},
      {"c0 = 20.0", "c0 = 0", "phases.water.c0",
       "phases.water.c0 = 0 m/s is out of range: must be > 0 m/s and <= 100000 m/s"},
      {"c0 = 20.0", "c0 = 20.0\nrho0 = -1", "phases.water.rho0", "kg/m^3"},
      {"c0 = 20.0", "c0 = 20.0\ndynamic_viscosity = -1e-3", "phases.water.dynamic_viscosity",
       "must be >= 0 Pa s and <= 1000000 Pa s"},
      {"[time]", "[numerics]\ncfl = 1.5\n[time]", "numerics.cfl",
       "numerics.cfl = 1.5 is out of range: must be > 0 and <= 1"},
      {"[time]", "[numerics]\ndt = 2\n[time]", "numerics.dt", "must be > 0 s and <= 1 s"},
      {"[time]", "[numerics]\nviscous_factor = 0.6\n[time]", "numerics.viscous_factor",
       "must be > 0 and <= 0.5"},
      {"[time]", "[numerics]\nartificial_viscosity = 11\n[time]", "numerics.artificial_viscosity",
       "must be >= 0 and <= 10"},
      {"[time]", "[gravity]\ng = [0, -2000]\n[time]", "gravity.g",
       "each component must be >= -1000 m/s^2 and <= 1000 m/s^2"},
      {"[time]", "[diagnostics]\nfront_bin = 0.5\n[time]", "diagnostics.front_bin",
       "must be >= 1 dx and <= 10 dx"},
      {"max = [2.0, 1.0]", "max = [2.0, 0.0]", "domain.max",
       "each component must be > domain.min = [0, 0] m"},
      {"max = [0.5, 0.4]", "max = [0.5, -0.4]", "blocks[0].max",
       "each component must be > blocks[0].min"},
      {"end = 1.0", "end = nan", "time.end", "not a finite number"},
  };
  for (const auto& c : cases) {
    INFO("case: " << c.to);
    const ConfigError e = error_of(with(c.from, c.to));
    CHECK(e.key() == c.key);
    CHECK(e.file() == "scene.toml");
    CHECK(e.line() > 0);
    require_contains(e.what(), {c.message});
  }
  const ConfigError layers =
      error_of(kMinimal + "[[walls]]\nmin = [0.5, 0.1]\nmax = [1.5, 0.9]\nlayers = 21\n");
  CHECK(layers.key() == "walls[0].layers");
  require_contains(layers.what(), {"walls[0].layers = 21 is out of range: must be >= 0 and <= 20"});
}

TEST_CASE("method names must be one of the allowed names", "[config]") {
  SECTION("kernel") {
    const ConfigError e = error_of(with("dx = 0.02", "dx = 0.02\nkernel = \"gauss\""));
    CHECK(e.key() == "discretisation.kernel");
    CHECK(e.line() == 9);
    require_contains(e.what(), {"discretisation.kernel = \"gauss\" is not one of \"cubic_spline\", "
                                "\"wendland_c2\""});
  }
  SECTION("density diffusion, with a suggestion") {
    const ConfigError e =
        error_of(with("[time]", "[numerics]\ndensity_diffusion = \"fourtaks\"\n[time]"));
    CHECK(e.key() == "numerics.density_diffusion");
    require_contains(e.what(), {"\"fourtakas\", \"molteni_colagrossi\", \"none\"",
                                "did you mean \"fourtakas\"?"});
  }
  SECTION("others") {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"integrator = \"euler\"", "\"symplectic\", \"leapfrog\""},
        {"time_step = \"variable\"", "\"adaptive\", \"fixed\""},
        {"viscosity_operator = \"laplacian\"", "\"morris\", \"strain_rate\""},
        {"boundary = \"mirror\"", "\"adami\", \"dynamic\""},
    };
    for (const auto& [line, names] : cases) {
      INFO(line);
      const ConfigError e = error_of(with("[time]", "[numerics]\n" + line + "\n[time]"));
      require_contains(e.what(), {"is not one of " + names});
    }
    const ConfigError r = error_of(with("c0 = 20.0", "c0 = 20.0\nrheology = \"bingham\""));
    CHECK(r.key() == "phases.water.rheology");
    require_contains(r.what(), {"\"newtonian\""});
    const ConfigError s =
        error_of(kMinimal + "[[walls]]\nshape = \"ellipse\"\nmin = [0.5, 0.1]\nmax = [1, 1]\n");
    CHECK(s.key() == "walls[0].shape");
    require_contains(s.what(), {"\"tank\", \"rectangle\", \"circle\""});
  }
  SECTION("a block's phase must exist") {
    const ConfigError e = error_of(with("phase = \"water\"", "phase = \"oil\""));
    CHECK(e.key() == "blocks[0].phase");
    CHECK(e.line() == 12);
    require_contains(e.what(), {"\"oil\"", "\"water\""});
  }
}

TEST_CASE("required keys and tables", "[config]") {
  const ConfigError c0 = error_of(with("c0 = 20.0", "rho0 = 1000"));
  CHECK(c0.key() == "phases.water.c0");
  CHECK(c0.line() == 9);
  require_contains(c0.what(), {"required key 'c0' is missing from [phases.water]", "m/s"});

  const ConfigError dx = error_of(with("dx = 0.02", ""));
  CHECK(dx.key() == "discretisation.dx");

  const ConfigError end = error_of(with("[time]\nend = 1.0\n", ""));
  CHECK(end.key() == "time.end");
  require_contains(end.what(), {"required key 'end' is missing from [time]"});

  const ConfigError phases = error_of(with("[phases.water]\nc0 = 20.0\n", ""));
  CHECK(phases.key() == "phases");
  require_contains(phases.what(), {"at least one phase"});

  const std::string no_blocks = kMinimal.substr(0, kMinimal.find("[[blocks]]"));
  const ConfigError blocks = error_of(no_blocks);
  CHECK(blocks.key() == "blocks");
  require_contains(blocks.what(), {"at least one [[blocks]]"});

  const ConfigError bphase = error_of(with("phase = \"water\"\n", ""));
  CHECK(bphase.key() == "blocks[0].phase");
}

TEST_CASE("overrides change values before validation", "[config]") {
  SECTION("values of every kind") {
    const SceneConfig c =
        parse(kMinimal, {"time.end=0.5", "phases.water.c0=30", "blocks[0].max=[1.0, 0.8]",
                         "discretisation.kernel=\"cubic_spline\"", " title = \"renamed\" "});
    CHECK(c.time.end == 0.5);
    CHECK(c.phases[0].c0 == 30.0);
    CHECK(c.blocks[0].max == sph::Vec2(1.0, 0.8));
    CHECK(c.discretisation.kernel == "cubic_spline");
    CHECK(c.title == "renamed");
  }
  SECTION("a bare word is a string") {
    const SceneConfig c = parse(kMinimal, {"discretisation.kernel=cubic_spline"});
    CHECK(c.discretisation.kernel == "cubic_spline");
  }
  SECTION("missing tables are created") {
    const SceneConfig c =
        parse(kMinimal, {"numerics.delta=0.05", "phases.oil.c0=10", "gravity.g=[0, -1]"});
    CHECK(c.numerics.delta == 0.05);
    REQUIRE(c.phases.size() == 2);
    CHECK(c.phases[0].name == "water");
    CHECK(c.phases[1].name == "oil");
    CHECK(c.phases[1].c0 == 10.0);
    CHECK(c.gravity == sph::Vec2(0, -1));
    require_contains(c.resolved_json, {"0.05"});
  }
  SECTION("an unknown key is rejected by the same check") {
    const ConfigError e = error_of(kMinimal, {"time.ends=2"});
    CHECK(e.file() == "--set");
    CHECK(e.key() == "time.ends");
    require_contains(e.what(), {"--set", "unknown key 'ends' in [time]", "did you mean 'end'?"});

    const ConfigError t = error_of(kMinimal, {"numerix.delta=0.05"});
    CHECK(t.key() == "numerix");
    require_contains(t.what(), {"--set", "did you mean 'numerics'?"});

    // kernel lives in [discretisation], not [numerics]: the message says so.
    const ConfigError k = error_of(kMinimal, {"numerics.kernel=\"cubic_spline\""});
    CHECK(k.key() == "numerics.kernel");
    require_contains(k.what(),
                     {"allowed keys are 'integrator'", "'kernel' is a key of [discretisation]"});
  }
  SECTION("an overridden value is validated") {
    const ConfigError e = error_of(kMinimal, {"discretisation.dx=-1"});
    CHECK(e.file() == "--set");
    CHECK(e.key() == "discretisation.dx");
    require_contains(e.what(), {"--set: key 'discretisation.dx'", "must be > 0 m"});
  }
  SECTION("an index out of range is an error") {
    const ConfigError e = error_of(kMinimal, {"blocks[3].max=[1, 1]"});
    CHECK(e.file() == "--set");
    CHECK(e.key() == "blocks[3].max");
    require_contains(e.what(), {"index [3] is out of range", "1 element"});

    const ConfigError w = error_of(kMinimal, {"walls[0].layers=2"});
    CHECK(w.key() == "walls[0].layers");
    require_contains(w.what(), {"does not exist"});
  }
  SECTION("malformed overrides") {
    const ConfigError noeq = error_of(kMinimal, {"time.end"});
    CHECK(noeq.file() == "--set");
    require_contains(noeq.what(), {"path=value"});

    const ConfigError badpath = error_of(kMinimal, {"time..end=1"});
    CHECK(badpath.file() == "--set");
    require_contains(badpath.what(), {"malformed override"});

    const ConfigError badvalue = error_of(kMinimal, {"blocks[0].max=[1.0, 2.0"});
    CHECK(badvalue.key() == "blocks[0].max");
    require_contains(badvalue.what(), {"cannot parse the value"});

    const ConfigError empty = error_of(kMinimal, {"time.end="});
    CHECK(empty.key() == "time.end");
    require_contains(empty.what(), {"no value"});

    const ConfigError notable = error_of(kMinimal, {"title.x=1"});
    require_contains(notable.what(), {"not a table"});
  }
}
