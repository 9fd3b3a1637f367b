// Turbulence pieces, each against an analytic value: the two eddy-viscosity closures, the
// rough-wall log law and Keulegan's law, the wall distance against brute force, the eddy viscosity
// pass in a simple shear, and the rough-wall function (its stress is the log law's at the sampled
// height, and the water receives exactly the force the wall's surface particles give).
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sph/diag/wall_force.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/rheology/eddy_viscosity.hpp>
#include <sph/rheology/log_law.hpp>
#include <sph/scene/simulation.hpp>
#include <sph/terms/wall_distance.hpp>

using namespace sph;

TEST_CASE("eddy viscosities: Smagorinsky (C_s dx)^2 |S|, mixing length min(kappa d, l)^2 |S|",
          "[turbulence]") {
  const Smagorinsky s{0.12, 0.01};
  CHECK(s.nu_t(10.0) == Approx(0.0012 * 0.0012 * 10.0).epsilon(1e-14));
  const MixingLength m{0.009};
  CHECK(m.nu_t(10.0, 0.01) == Approx(0.0041 * 0.0041 * 10.0).epsilon(1e-14));
  CHECK(m.nu_t(10.0, 1.0) == Approx(0.009 * 0.009 * 10.0).epsilon(1e-14));  // capped
  CHECK(m.nu_t(10.0, -1.0) == 0);
  // The log layer: l u*, which l^2 |S| is at |S| = u* / (kappa d).
  const Real u_star = 0.1, d = 0.01;
  CHECK(m.log_layer_nu_t(u_star, d) == Approx(m.nu_t(u_star / (0.41 * d), d)).epsilon(1e-14));
  CHECK(m.log_layer_nu_t(u_star, 1.0) == Approx(0.009 * u_star).epsilon(1e-14));
}

TEST_CASE("rough log law: u* from a speed and back, Keulegan's resistance law", "[turbulence]") {
  const RoughLogLaw law{0.002};
  const Real u_star = 0.099, y = 0.005;
  const Real u = law.velocity(u_star, y);
  CHECK(u == Approx(u_star / 0.41 * std::log(75.0)).epsilon(1e-14));
  CHECK(law.friction_velocity(u, y) == Approx(u_star).epsilon(1e-14));
  CHECK(law.shear_stress(u, y, 1000) == Approx(1000 * u_star * u_star).epsilon(1e-13));
  // Inside the roughness layer (ln(30 y / k_s) < 1) the law is held at ln = 1.
  CHECK(law.friction_velocity(1.0, 1e-5) == Approx(0.41).epsilon(1e-14));
  // H / k_s = 50: U / u* = 6.25 + 5.75 * 1.69897 = 16.019.
  CHECK(keulegan_velocity(1.0, 0.1, 0.002) == Approx(16.019077524932).epsilon(1e-12));
}

TEST_CASE("wall distance: the feature transform's nearest seed against brute force",
          "[turbulence]") {
  // Random wall and sediment particles; every particle's distance from the nearest seed, less a
  // particle radius, against a brute-force search: within (dx/2)^2 / (2 d) + round-off.
  Model<2> model;
  model.add_phase(Tait(1000, 20), Newtonian{1e-3});
  model.dx = 0.01;
  Particles<2> p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> ux(0.0, 1.0), uy(0.0, 0.5);
  for (int k = 0; k < 40; ++k)
    p.push_back(Vec2(ux(rng), uy(rng)), Vec2::Zero(), 1000, 0.1, 0, Kind::wall, 0);
  for (int k = 0; k < 2000; ++k)
    p.push_back(Vec2(ux(rng), uy(rng)), Vec2::Zero(), 1000, 0.1, 0, Kind::fluid, 1);
  Real worst = 0, sum = 0;
  WallDistance<2> wd(Vec2(0, 0), Vec2(1, 0.5), model.dx);
  std::vector<Real> d;
  wd.update(p, model, d);
  int far = 0;
  for (Index i = 0; i < p.size(); ++i) {
    Real best = 1e30;
    for (Index s = 0; s < p.size(); ++s)
      if (p.is_wall(s)) best = std::min(best, (p.x[i] - p.x[s]).norm());
    const Real exact = std::max(best - 0.5 * model.dx, 0.0);
    // Never nearer than the nearest seed; farther by at most the cell diagonal twice.
    CHECK(d[i] >= exact - 1e-12);
    CHECK(d[i] <= exact + 2 * std::sqrt(2.0) * model.dx);
    worst = std::max(worst, d[i] - exact);
    sum += d[i] - exact;
    if (best > 10 * model.dx) {
      ++far;
      CHECK(d[i] <= exact * 1.02 + 1e-12);
    }
  }
  CHECK(far > 200);
  CHECK(sum / p.size() < 0.05 * model.dx);  // exact for almost every particle
  CHECK(worst < 0.25 * model.dx);           // measured: 0.12 dx
}

namespace {
/// A periodic layer of water 0.1 m deep on a tank floor, in simple shear u = gamma y (or moving
/// at a uniform speed when gamma = 0 and u0 > 0).
std::string shear_scene(const std::string& numerics, const std::string& wall, Real gamma, Real u0) {
  return fmt::format(R"(
[domain]
min = [0.0, -0.05]
max = [0.2, 0.2]
periodic_x = true
[time]
end = 0.1
[discretisation]
dx = 0.01
kernel = "wendland_c2"
[numerics]
{numerics}
[phases.water]
c0 = 20.0
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.2, 0.1]
hydrostatic = false
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [0.2, 0.15]
{wall}
)",
                     fmt::arg("numerics", numerics), fmt::arg("wall", wall)) +
         fmt::format("# gamma {} u0 {}\n", gamma, u0);
}

template <class Sim>
void set_shear(Sim& sim, Real gamma, Real u0) {
  auto& p = sim.particles();
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) p.v[i] = Vec2(u0 + gamma * p.x[i][1], 0);
}
}  // namespace

TEST_CASE("SPS and mixing-length eddy viscosity in a simple shear", "[turbulence]") {
  const Real gamma = 5.0;  // [1/s]
  for (const std::string closure : {"sps", "mixing_length"}) {
    const auto cfg = parse_scene_config(
        shear_scene("turbulence = \"" + closure + "\"\nmixing_length_max = 0.02", "", gamma, 0),
        "shear");
    Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
    set_shear(sim, gamma, 0);
    sim.compute_rates();
    const auto& p = sim.particles();
    REQUIRE(p.has_apparent_viscosity());
    int n = 0;
    for (Index i = 0; i < p.size(); ++i) {
      // Interior particles (full support, away from the floor and the free surface).
      if (!p.is_fluid(i) || p.x[i][1] < 0.03 || p.x[i][1] > 0.07) continue;
      ++n;
      const Real d = p.x[i][1];  // the floor's surface is y = 0
      const Real nu_t = closure == "sps" ? std::pow(0.12 * 0.01, 2) * gamma
                                         : std::pow(std::min(0.41 * d, 0.02), 2) * gamma;
      // The SPH gradient of a linear field on a lattice is exact up to the kernel's first-moment
      // normalisation: 2.6% low for the Wendland C2 at h = 1.3 dx.
      CHECK((p.eta[i] - 1e-3) / 1000 == Approx(nu_t).epsilon(0.03));
      if (closure == "mixing_length") CHECK(sim.wall_distance()[i] == Approx(d).epsilon(1e-9));
    }
    CHECK(n == 80);
  }
}

TEST_CASE("turbulence none leaves a water-only scene without per-particle viscosity",
          "[turbulence]") {
  const auto cfg = parse_scene_config(shear_scene("", "", 0, 0), "shear");
  Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
  CHECK_FALSE(sim.particles().has_apparent_viscosity());
  CHECK_FALSE(sim.particles().has_bed_shear());
}

TEST_CASE("rough wall: the log-law stress at the sampled height, momentum given exactly",
          "[turbulence]") {
  const Real u0 = 1.0;  // [m/s] uniform flow over the floor
  const Real ks = 0.002;
  const auto cfg =
      parse_scene_config(shear_scene("", fmt::format("roughness = {}", ks), 0, u0), "rough");
  Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
  set_shear(sim, 0, u0);
  // The rates without the wall function: the same scene with a smooth free-slip floor is not
  // available, so compare against the rates the pair pass alone gives (uniform flow: the viscous
  // terms vanish with the free-slip ghost, and gravity and pressure are the same).
  sim.compute_rates();
  const auto& p = sim.particles();
  const auto& wf = sim.wall_function();
  const RoughLogLaw law{ks};
  Real force_x = 0;  // the surface particles' force on the water [N/m]
  int surface = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (wf.weight[i] <= 0) continue;
    ++surface;
    const Real y = wf.height[i];
    CHECK(y > 0.5 * 0.01);
    CHECK(y < 2.0 * 0.01);
    CHECK(p.tau_b[i] == Approx(law.shear_stress(u0, y, 1000)).epsilon(1e-6));
    force_x += wf.force[i][0];
    CHECK(wf.force[i][1] == 0);
  }
  CHECK(surface == 20);  // the floor's first layer, one per dx of the 0.2 m channel
  // Uniform flow: the y-independent parts of the acceleration cancel in x, so the water's x
  // momentum rate is the wall function's force alone (the pair pass is antisymmetric).
  Real mom_x = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) mom_x += p.m[i] * p.a[i][0];
  CHECK(force_x < 0);
  CHECK(mom_x == Approx(force_x).epsilon(1e-10));
  // The stress is the log law's at about one spacing (the kernel sample's mean height): with
  // u* = kappa u0 / ln(30 y / k_s), 5.2 to 9.1 Pa for y between 2 and 0.5 cm.
  CHECK(-force_x / 0.2 > 5.2);
  CHECK(-force_x / 0.2 < 9.1);
}

namespace {
/// Water 0.1 m deep over a sand bed 5 cm deep (d50 = 0.8 mm: k_s = 2 mm), periodic in x, with the
/// bed's wall function; extra lines for [discretisation] and [numerics], a [gravity] table, and
/// the water block.
std::string bed_scene(const std::string& discretisation, const std::string& numerics,
                      const std::string& gravity = "", const std::string& water = "") {
  return fmt::format(R"(
[domain]
min = [0.0, -0.05]
max = [0.2, 0.3]
periodic_x = true
[time]
end = 0.1
{gravity}
[discretisation]
dx = 0.01
kernel = "wendland_c2"
{discretisation}
[numerics]
bed_shear = "wall_function"
{numerics}
[phases.water]
c0 = 20.0
[phases.sand]
rho0 = 1900.0
c0 = 20.0
rheology = "hbp"
viscosity_cap = 100.0
grain_diameter = 0.8e-3
[[blocks]]
phase = "sand"
min = [0.0, 0.0]
max = [0.2, 0.05]
[[blocks]]
phase = "water"
min = [0.0, 0.05]
max = [0.2, 0.15]
{water}
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [0.2, 0.25]
)",
                     fmt::arg("gravity", gravity), fmt::arg("discretisation", discretisation),
                     fmt::arg("numerics", numerics), fmt::arg("water", water));
}
}  // namespace

TEST_CASE("bed wall function: the log-law stress on the surface grains, opposite on the water",
          "[turbulence][sediment]") {
  const Real u0 = 1.0, d50 = 0.8e-3;  // [m/s] water over the bed, [m] grains: k_s = 2 mm
  const auto cfg = parse_scene_config(bed_scene("", ""), "bed");
  Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
  auto& p = sim.particles();
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == 0) p.v[i] = Vec2(u0, 0);
  sim.compute_rates();
  const auto& wf = sim.wall_function();
  const RoughLogLaw law{2.5 * d50};
  int surface = 0, bed = 0, water = 0;
  Vec2 given = Vec2::Zero();
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    if (p.phase[i] == 0) {
      ++water;
      CHECK(wf.side[i] == -1);
      continue;
    }
    ++bed;
    CHECK(wf.side[i] == 1);
    if (wf.weight[i] <= 0) continue;
    ++surface;
    CHECK(p.x[i][1] == Approx(0.045).margin(1e-9));  // the top row only
    CHECK(wf.height[i] > 0.005);
    CHECK(wf.height[i] < 0.02);
    // The sample's density is the water's hydrostatic one near the bed, 0.25% above rho0.
    CHECK(p.tau_b[i] == Approx(law.shear_stress(u0, wf.height[i], 1000)).epsilon(3e-3));
    given += wf.force[i];
  }
  CHECK(water == 200);
  CHECK(bed == 100);
  CHECK(surface == 20);
  CHECK(given[0] < 0);
  // The wall function alone: the water receives what the grains give, momentum to round-off.
  for (Index i = 0; i < p.size(); ++i) p.a[i] = Vec2::Zero();
  add_wall_function_force(sim.grid(), p, sim.kernel(), sim.model(), wf);
  Vec2 on_water = Vec2::Zero(), on_bed = Vec2::Zero();
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    (p.phase[i] == 0 ? on_water : on_bed) += p.m[i] * p.a[i];
  }
  CHECK(on_water[0] == Approx(given[0]).epsilon(1e-12));
  CHECK(on_bed[0] == Approx(-given[0]).epsilon(1e-12));
  CHECK(std::abs(on_water[0] + on_bed[0]) < 1e-12 * std::abs(given[0]));
  CHECK(std::abs(on_water[1]) + std::abs(on_bed[1]) < 1e-12 * std::abs(given[0]));
}

TEST_CASE("bed_shear = \"wall_function\" needs the Morris operator", "[turbulence][config]") {
  CHECK_THROWS_WITH(parse_scene_config(R"(
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[time]
end = 1.0
[discretisation]
dx = 0.05
[numerics]
bed_shear = "wall_function"
viscosity_operator = "strain_rate"
[phases.water]
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.5, 0.5]
)",
                                       "bad"),
                    Catch::Contains("numerics.bed_shear") && Catch::Contains("morris"));
}

TEST_CASE("bed wall function: the cut pair pass conserves momentum on a disordered bed",
          "[turbulence][sediment]") {
  // A disordered bed (positions moved by up to 0.1 dx) under water moving at 1 m/s, its pair
  // viscosity with the water cut and the log-law stress instead: the fluid's momentum rate is
  // gravity less what the walls take (wall_force, the reaction of every wall-fluid pair). The
  // surface grains' normals come from the pore-pressure columns' bed surface.
  const auto cfg = parse_scene_config(
      bed_scene("perturbation = 0.1\nperturbation_seed = 3", "turbulence = \"mixing_length\"",
                "[gravity]\ng = [0.0981, -9.81]", "velocity = [1.0, 0.0]"),
      "bed");
  Simulation<2, WendlandC2<2>> sim(cfg, WendlandC2<2>(cfg.h()));
  sim.compute_rates();
  const auto& p = sim.particles();
  const auto& wf = sim.wall_function();
  Vec2 rate = Vec2::Zero(), drive = Vec2::Zero();
  Real scale = 0;
  int tilted = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    rate += p.m[i] * p.a[i];
    drive += p.m[i] * Vec2(cfg.gravity);
    scale += p.m[i] * p.a[i].norm();
    if (wf.side[i] > 0 && wf.weight[i] > 0) {
      CHECK(wf.normal[i].norm() == Approx(1.0).epsilon(1e-12));
      CHECK(wf.normal[i][1] > 0.9);  // about up on a flat, disordered bed
      tilted += std::abs(wf.normal[i][0]) > 1e-3 ? 1 : 0;
    }
  }
  CHECK(tilted > 0);  // the disorder tilts the columns' surface
  const Vec2 walls = wall_force(sim.grid(), p, sim.kernel(), sim.model(), wall_group(cfg, 0), &wf);
  CHECK(std::abs(rate[0] - (drive[0] - walls[0])) < 1e-10 * scale);
  CHECK(std::abs(rate[1] - (drive[1] - walls[1])) < 1e-10 * scale);
}
