// Scene building and the solver's bookkeeping: lattice filling, hydrostatic start, tank walls
// and their geometry, gate removal at t = 0, momentum conservation of the pair forces.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

const char* gated_scene = R"(
[domain]
min = [-0.1, -0.1]
max = [1.1, 0.6]
[time]
start = -0.05
end = 0.1
[discretisation]
dx = 0.02
[phases.water]
c0 = 15.0
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.2, 0.4]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [1.0, 0.5]
[[gates]]
min = [0.2, 0.0]
max = [0.26, 0.5]
remove_time = 0.0
)";

}  // namespace

TEST_CASE("blocks fill a dx lattice with hydrostatic density and mass rho dx^2", "[scene]") {
  const auto cfg = parse_scene_config(gated_scene, "gated scene");
  const auto model = make_model(cfg);
  Particles<2> p;
  fill_particles(cfg, model, p);
  Index fluid = 0, walls = 0, gate = 0;
  const Tait eos(1000, 15);
  for (Index i = 0; i < p.size(); ++i) {
    if (p.is_fluid(i)) {
      ++fluid;
      const Real expect = eos.density(1000 * 9.81 * (0.4 - p.x[i][1]));
      CHECK(p.rho[i] == Approx(expect).epsilon(1e-14));
      CHECK(p.m[i] == Approx(p.rho[i] * 0.02 * 0.02).epsilon(1e-14));
    } else if (p.group[i] == gate_group(cfg, 0)) {
      ++gate;
    } else {
      ++walls;
    }
  }
  CHECK(fluid == 10 * 20);
  CHECK(gate == 3 * 25);
  // Tank: ceil(2 h / dx) = 3 layers: floor (50 + 6) x 3 plus two sides 25 x 3.
  CHECK(tank_layers(cfg, cfg.walls[0]) == 3);
  CHECK(walls == 56 * 3 + 2 * 25 * 3);
}

TEST_CASE("dummy walls know their surface: normal into the fluid and depth behind it", "[scene]") {
  const auto cfg = parse_scene_config(gated_scene, "gated scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto& p = sim.particles();
  int checked = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (p.is_fluid(i) || p.group[i] != 1) continue;  // tank particles
    const Vec2& x = p.x[i];
    if (x[1] < 0 && x[0] > 0 && x[0] < 1) {  // floor under the fluid: normal +y, depth -y
      CHECK(p.wall_normal[i].isApprox(Vec2(0, 1)));
      CHECK(p.wall_depth[i] == Approx(-x[1]));
      ++checked;
    }
    if (x[0] < 0 && x[1] > 0) {  // left wall: normal +x
      CHECK(p.wall_normal[i].isApprox(Vec2(1, 0)));
      CHECK(p.wall_depth[i] == Approx(-x[0]));
      ++checked;
    }
  }
  CHECK(checked == 50 * 3 + 25 * 3);
}

TEST_CASE("a gate holds the water until t = 0, then is removed", "[scene]") {
  const auto cfg = parse_scene_config(gated_scene, "gated scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const Index n0 = sim.particles().size();
  const std::int32_t gate = gate_group(cfg, 0);
  auto gate_count = [&] {
    Index c = 0;
    for (Index i = 0; i < sim.particles().size(); ++i) c += sim.particles().group[i] == gate;
    return c;
  };
  CHECK(gate_count() == 75);
  while (sim.time() < 0) sim.step(0.0);  // settle behind the gate
  Real xmax = 0;
  for (Index i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().is_fluid(i)) xmax = std::max(xmax, sim.particles().x[i][0]);
  CHECK(xmax < 0.2);  // held back
  CHECK(sim.time() == 0.0);
  sim.step(cfg.time.end);
  CHECK(gate_count() == 0);
  CHECK(sim.particles().size() == n0 - 75);
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  xmax = 0;
  for (Index i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().is_fluid(i)) xmax = std::max(xmax, sim.particles().x[i][0]);
  CHECK(xmax > 0.25);  // released: the front has run out past the gate
}

TEST_CASE("particle ids follow their particles through sorting and removal", "[scene]") {
  const auto cfg = parse_scene_config(gated_scene, "gated scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  const auto& p = sim.particles();
  const Index n0 = p.size();
  // What each id was created as: its group, mass (rho dx^2 varies with depth) and position.
  std::vector<std::int32_t> group0(n0);
  std::vector<Real> m0(n0);
  std::vector<Vec2> x0(n0);
  std::vector<std::int32_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  for (Index i = 0; i < n0; ++i) REQUIRE(ids[i] == i);  // 0 ... N-1, each once (already sorted)
  for (Index i = 0; i < n0; ++i) {
    group0[p.id[i]] = p.group[i];
    m0[p.id[i]] = p.m[i];
    x0[p.id[i]] = p.x[i];
  }
  CHECK(p.next_id() == n0);
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);  // Morton sorts, the gate removed
  REQUIRE(p.size() == n0 - 75);
  std::vector<int> seen(n0, 0);
  Index walls_in_place = 0;
  for (Index i = 0; i < p.size(); ++i) {
    const std::int32_t id = p.id[i];
    REQUIRE((id >= 0 && id < n0));
    ++seen[id];
    CHECK(p.group[i] == group0[id]);
    CHECK(p.m[i] == m0[id]);
    if (p.is_wall(i)) walls_in_place += p.x[i] == x0[id];  // walls stand still
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == n0 - 75);  // each survivor once
  for (Index id = 0; id < n0; ++id)
    if (group0[id] == gate_group(cfg, 0)) CHECK(seen[id] == 0);  // the gate's ids are gone
  CHECK(walls_in_place == p.size() - 200);
  CHECK(p.next_id() == n0);  // removal gives no id back
}

TEST_CASE("pair forces conserve momentum between fluid particles", "[scene]") {
  // Fluid only, no gravity, no walls, random velocities: the total momentum rate is zero to
  // round-off because every pair term is antisymmetric (pressure, Morris viscosity, AV).
  const auto cfg = parse_scene_config(R"(
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[time]
end = 1.0
[gravity]
g = [0.0, 0.0]
[discretisation]
dx = 0.02
[numerics]
artificial_viscosity = 0.1
[phases.water]
c0 = 10.0
dynamic_viscosity = 0.01
[[blocks]]
phase = "water"
min = [0.3, 0.3]
max = [0.7, 0.7]
)",
                                      "momentum scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  auto& p = sim.particles();
  for (Index i = 0; i < p.size(); ++i) {
    p.v[i] = Vec2(std::sin(37.0 * i), std::cos(11.0 * i));
    p.rho[i] = 1000 * (1 + 0.01 * std::sin(5.0 * i));
  }
  sim.compute_rates();
  Vec2 dP = Vec2::Zero();
  Real scale = 0;
  for (Index i = 0; i < p.size(); ++i) {
    dP += p.m[i] * p.a[i];
    scale += p.m[i] * p.a[i].norm();
  }
  CHECK(dP.norm() < 1e-12 * scale);
  CHECK(scale > 0);
}

namespace {

/// The fluid state (x, v, rho) of the gated dam break at its end time (0.1 s, about 430 steps)
/// with extra config text, sorted by position so runs with different storage orders compare
/// particle by particle.
std::vector<std::array<Real, 5>> dam_break_state(const std::string& extra) {
  const auto cfg = parse_scene_config(std::string(gated_scene) + extra, "gated scene");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  CHECK(sim.steps() > 300);
  const auto& p = sim.particles();
  std::vector<std::array<Real, 5>> out;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) out.push_back({p.x[i][0], p.x[i][1], p.v[i][0], p.v[i][1], p.rho[i]});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

/// The largest differences in position [m] and density [kg/m^3] between two sorted states.
std::pair<Real, Real> max_differences(const std::vector<std::array<Real, 5>>& a,
                                      const std::vector<std::array<Real, 5>>& b) {
  REQUIRE(a.size() == b.size());
  Real dx = 0, drho = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    dx = std::max({dx, std::abs(a[k][0] - b[k][0]), std::abs(a[k][1] - b[k][1])});
    drho = std::max(drho, std::abs(a[k][4] - b[k][4]));
  }
  return {dx, drho};
}

TEST_CASE("[neighbors] options change speed, not results", "[scene]") {
  // The gated dam break: the gate goes at t = 0, then the surge runs for 0.1 s, with the default
  // Verlet list (skin 0.2) against the cell grid alone and other settings. The options
  // sum the same pairs in another order (a cell's particles keep the storage order of the last
  // sort; a Verlet list keeps the order of its last gather), so the states may differ by
  // round-off grown over ~470 steps (measured: 3-5e-16 m and 3-5e-13 kg/m^3), 10 orders of
  // magnitude below the physics (dx = 2 cm, density variations of ~10 kg/m^3); the tolerances
  // leave 3-4 orders for other compilers and flags.
  const auto base = dam_break_state("");
  REQUIRE(base.size() == 200);
  for (const char* extra :
       {"[neighbors]\nskin = 0\n", "[neighbors]\nskin = 0\nsort_interval = 7\n",
        "[neighbors]\nskin = 0\ncells_per_support = 2\n",
        "[neighbors]\nskin = 0\ncells_per_support = 3\nsort_interval = 4\n",
        "[neighbors]\nskin = 0.1\n", "[neighbors]\nskin = 0.3\ncells_per_support = 2\n"}) {
    INFO(extra);
    const auto [dx, drho] = max_differences(dam_break_state(extra), base);
    CHECK(dx < 1e-12);   // [m]
    CHECK(drho < 1e-9);  // [kg/m^3]
  }
}

TEST_CASE(
    "scene size: the particle count is estimated without making them, and a scene too "
    "large for the memory fails before it allocates",
    "[scene]") {
  // The estimate counts the lattices of blocks, walls and gates (holes and open-boundary
  // buffers aside): within 5% of what fill_particles makes.
  for (const char* file : {"dam_break.toml", "hydrostatic.toml", "zech_dambreak.toml",
                           "pipeline_scour.toml", "bed_at_rest.toml"}) {
    const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/" + file);
    Particles<2> p;
    fill_particles(cfg, make_model(cfg), p);
    INFO(file << ": made " << p.size() << ", estimated " << estimated_particle_count(cfg));
    CHECK(std::abs(estimated_particle_count(cfg) - p.size()) <= 0.05 * p.size());
  }
  // The check: the file, the key, the count and the memory, before anything is allocated.
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/dam_break.toml",
                                     {"discretisation.dx=1e-5"});
  const double n = estimated_particle_count(cfg);
  CHECK(n > 1e9);
  CHECK_NOTHROW(check_scene_fits(cfg, n, 2 * n * kBytesPerParticle));
  try {
    check_scene_fits(cfg, n, 8e9);
    FAIL("a scene of " << n << " particles fitted into 8 GB");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    CHECK(e.key() == "discretisation.dx");
    CHECK(what.find("dam_break.toml") != std::string::npos);
    CHECK(what.find("particles") != std::string::npos);
    CHECK(what.find("8 GB available") != std::string::npos);
  }
  CHECK(available_memory_bytes() > 1e8);  // this machine: MemAvailable of /proc/meminfo
}
