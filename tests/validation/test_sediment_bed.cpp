// A saturated sand bed under still water (configs/bed_at_rest.toml: 0.1 m of sand, rho_sat =
// 1892 kg/m^3, phi = 30 deg, under 0.2 m of water). Asserted:
//  - at rest: after 2 s the fastest sediment particle is slower than 1e-3 sqrt(g H) and the bed
//    surface has moved less than one spacing (the acceptance 3);
//  - the effective pressure of the column pore-pressure model is the buoyant weight of the sand
//    above, (rho_sat - rho_w) g (z_bed - y): row means within 5% and every particle within 10% of
//    its value at the floor (weakly-compressible pressure noise);
//  - submerged slopes: one at phi + 15 deg slumps (its face moves more than 2 spacings in 0.5 s),
//    one at phi - 15 deg stays (moves less than a spacing: the regularised creep, set by the
//    viscosity cap, is bounded);
//  - mass of each phase exact.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

const std::string kScene = std::string(SPH_SOURCE_DIR) + "/configs/bed_at_rest.toml";
constexpr int kWater = 0, kSand = 1;

using Sim = Simulation<2, CubicSpline<2>>;

Real max_speed(const Particles<2>& p, int phase) {
  Real s = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == phase) s = std::max(s, p.v[i].norm());
  return s;
}

/// Highest sediment particle centre in each column of width dx over [0, L].
std::vector<Real> bed_tops(const Particles<2>& p, Real L, Real dx) {
  std::vector<Real> top(static_cast<std::size_t>(std::lround(L / dx)), -1);
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) || p.phase[i] != kSand) continue;
    const auto k = static_cast<std::size_t>(std::clamp(p.x[i][0] / dx, Real(0), L / dx - 1));
    top[k] = std::max(top[k], p.x[i][1]);
  }
  return top;
}

Real phase_mass(const Particles<2>& p, int phase) {
  Real m = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.phase[i] == phase) m += p.m[i];
  return m;
}

}  // namespace

namespace {

/// The bed of configs/bed_at_rest.toml (with `overrides`) under still water to its end time:
/// the sand stays at rest and its effective pressure is the buoyant weight above it.
void check_bed_at_rest(const std::vector<std::string>& overrides) {
  const auto cfg = load_scene_config(kScene, overrides);
  const Real dx = cfg.discretisation.dx, L = 0.4, H = 0.3, bed = 0.1;
  Sim sim(cfg, CubicSpline<2>(cfg.h()));
  const auto top0 = bed_tops(sim.particles(), L, dx);
  const Real m_sand = phase_mass(sim.particles(), kSand),
             m_water = phase_mass(sim.particles(), kWater);
  const Real bound = 1e-3 * std::sqrt(9.81 * H);
  const Real buoyant = (cfg.phases[kSand].rho0 - cfg.phases[kWater].rho0) * 9.81;  // Pa/m
  Real worst_peff = 0, worst_layer = 0;
  const auto rows = static_cast<std::size_t>(std::lround(bed / dx));
  std::vector<Real> err(rows);
  std::vector<int> count(rows);
  while (sim.time() < cfg.time.end) {
    sim.step(cfg.time.end);
    if (sim.steps() % 500 != 0) continue;
    // Effective pressure against the buoyant weight above, below the surface layer: per particle
    // and per particle row.
    const auto& p = sim.particles();
    std::fill(err.begin(), err.end(), 0);
    std::fill(count.begin(), count.end(), 0);
    for (Index i = 0; i < p.size(); ++i) {
      if (!p.is_fluid(i) || p.phase[i] != kSand || p.x[i][1] > bed - 2 * dx) continue;
      const Real e = p.p_eff[i] - buoyant * (bed - p.x[i][1]);
      worst_peff = std::max(worst_peff, std::abs(e));
      const auto k = static_cast<std::size_t>(std::clamp(p.x[i][1] / dx, Real(0), bed / dx - 1));
      err[k] += e;
      ++count[k];
    }
    for (std::size_t k = 0; k < rows; ++k)
      if (count[k] > 0) worst_layer = std::max(worst_layer, std::abs(err[k] / count[k]));
  }
  const auto& p = sim.particles();
  const auto top = bed_tops(p, L, dx);
  Real moved = 0;
  for (std::size_t k = 0; k < top.size(); ++k) moved = std::max(moved, std::abs(top[k] - top0[k]));
  const Real v_sand = max_speed(p, kSand);
  fmt::print(
      "bed at rest ({}), t = {:.2f} s: max sediment speed {:.2e} m/s (bound 1e-3 sqrt(g H) = "
      "{:.2e} "
      "m/s), max bed-surface displacement {:.2e} m = {:.2f} dx; effective pressure against the "
      "buoyant weight, worst row mean {:.1f} Pa ({:.1f}%), worst particle {:.1f} Pa ({:.1f}%) of "
      "the floor value {:.0f} Pa\n",
      to_string(cfg.numerics.integrator), sim.time(), v_sand, bound, moved, moved / dx, worst_layer,
      100 * worst_layer / (buoyant * bed), worst_peff, 100 * worst_peff / (buoyant * bed),
      buoyant * bed);
  CHECK(v_sand < bound);
  CHECK(moved < dx);
  CHECK(worst_layer < 0.05 * buoyant * bed);  // the yield stress of each row within 5%
  CHECK(worst_peff < 0.1 * buoyant * bed);
  CHECK(phase_mass(p, kSand) == Approx(m_sand).epsilon(1e-14));
  CHECK(phase_mass(p, kWater) == Approx(m_water).epsilon(1e-14));
}

}  // namespace

TEST_CASE("sediment bed under still water stays at rest", "[validation][sediment]") {
  check_bed_at_rest({});
}

TEST_CASE("sediment bed under still water stays at rest with the leapfrog integrator",
          "[validation][sediment][leapfrog]") {
  check_bed_at_rest({"numerics.integrator=\"leapfrog\""});
}

namespace {

/// A submerged sand wedge: the bed of bed_at_rest.toml cut to a slope of `angle` [deg] rising
/// towards x = 0 from the toe at x = x_toe (the sand above it becomes water), every particle
/// restarted at its hydrostatic density. Returns the slope-face displacement after `t_end`:
/// the largest change of the bed-top height over the columns, [m].
Real slope_motion(Real angle_deg, Real t_end, Real* v_max) {
  const Real dx = 0.01, L = 0.4, x_toe = 0.3, y_toe = 0.01, bed = 0.08;
  const auto cfg =
      load_scene_config(kScene, {"time.end=" + std::to_string(t_end), "blocks[0].max=[0.4, 0.08]",
                                 "blocks[1].min=[0.0, 0.08]", "blocks[1].max=[0.4, 0.2]",
                                 "phases.sand.viscosity_cap=1000.0"});
  Sim sim(cfg, CubicSpline<2>(cfg.h()));
  auto& p = sim.particles();
  const Real slope = std::tan(angle_deg * M_PI / 180);
  const auto surface = [&](Real x) { return std::min(bed, y_toe + slope * (x_toe - x)); };
  const Model<2>& model = sim.model();
  const Real g = 9.81, rho_w = model.eos[kWater].rho0, rho_s = model.eos[kSand].rho0;
  const Real water_top = 0.2;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real x = p.x[i][0], y = p.x[i][1];
    const Real s = std::max(surface(x), Real(0));
    if (p.phase[i] == kSand && y > s) p.phase[i] = kWater;
    const bool sand = p.phase[i] == kSand;
    const Real pres =
        sand ? rho_w * g * (water_top - s) + rho_s * g * (s - y) : rho_w * g * (water_top - y);
    p.rho[i] = model.eos[p.phase[i]].density(pres);
    p.m[i] = p.rho[i] * dx * dx;
  }
  const auto top0 = bed_tops(p, L, dx);
  const Real m_sand = phase_mass(p, kSand);
  *v_max = 0;
  while (sim.time() < t_end) {
    sim.step(t_end);
    *v_max = std::max(*v_max, max_speed(p, kSand));
  }
  const auto top = bed_tops(p, L, dx);
  Real moved = 0;
  for (std::size_t k = 0; k < top.size(); ++k)
    if (top0[k] > 0) moved = std::max(moved, std::abs(top[k] - top0[k]));
  CHECK(phase_mass(p, kSand) == Approx(m_sand).epsilon(1e-14));
  return moved;
}

}  // namespace

TEST_CASE("a submerged slope steeper than phi slumps, a gentler one stays",
          "[validation][sediment]") {
  const Real phi = 30, dx = 0.01, t_end = 0.5;
  Real v_gentle = 0, v_steep = 0;
  const Real gentle = slope_motion(phi - 15, t_end, &v_gentle);
  const Real steep = slope_motion(phi + 15, t_end, &v_steep);
  fmt::print(
      "submerged slopes, phi = {} deg, after {} s: {} deg face moved {:.2f} dx (max sediment speed "
      "{:.2e} m/s), {} deg face moved {:.2f} dx (max {:.2e} m/s)\n",
      phi, t_end, phi - 15, gentle / dx, v_gentle, phi + 15, steep / dx, v_steep);
  CHECK(gentle < dx);
  CHECK(steep > 2 * dx);
}
