// Stability at the extremes (the sediment issue's acceptance 6): a short, coarse dam break over
// an erodible bed (a 0.3 m water column over a 0.06 m bed in a 1 m tank, dx = 1 cm, 0.3 s: the
// wave has hit the bed and eroded it) with the sediment parameters at the ends of their useful
// ranges: density ratio 2.7, friction angle 0 and 45 deg, Papanastasiou m = 1e4 s, power index
// n = 0.5 and 1.5. Asserted for each: no NaN or infinite state, no particle lost or outside the
// tank, the mass of each phase exact, and sediment actually set in motion by the wave.
#include <fmt/core.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

const char* kScene = R"(
[domain]
min = [-0.05, -0.05]
max = [1.05, 0.5]
[time]
end = 0.3
[discretisation]
dx = 0.01
[phases.water]
c0 = 20.0
[phases.sand]
rho0 = 1900.0
c0 = 20.0
rheology = "hbp"
dynamic_viscosity = 0.01
papanastasiou_m = 100.0
viscosity_cap = 200.0
friction_angle = 30.0
porosity = 0.45
[[blocks]]
phase = "sand"
min = [0.0, 0.0]
max = [1.0, 0.06]
[[blocks]]
phase = "water"
min = [0.0, 0.06]
max = [0.3, 0.36]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [1.0, 0.45]
)";

struct Outcome {
  bool finite = true;
  Index fluid = 0, inside = 0;
  bool mass_exact[2] = {false, false};
  Real max_sand_speed = 0;
  long steps = 0;
};

Outcome run(const std::vector<std::string>& overrides) {
  const auto cfg = parse_scene_config(kScene, "extremes", overrides);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  // The particle masses of a phase, sorted: mass is exact if this multiset never changes.
  const auto masses = [&](int ph) {
    std::vector<Real> m;
    const auto& p = sim.particles();
    for (Index i = 0; i < p.size(); ++i)
      if (p.is_fluid(i) && p.phase[i] == ph) m.push_back(p.m[i]);
    std::sort(m.begin(), m.end());
    return m;
  };
  const std::vector<Real> m0[2] = {masses(0), masses(1)};
  Outcome o;
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto& p = sim.particles();
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    ++o.fluid;
    const bool ok = p.x[i].allFinite() && p.v[i].allFinite() && std::isfinite(p.rho[i]) &&
                    std::isfinite(p.p[i]) && p.rho[i] > 0;
    o.finite = o.finite && ok;
    if (p.x[i][0] > -0.005 && p.x[i][0] < 1.005 && p.x[i][1] > -0.005) ++o.inside;
    if (p.phase[i] == 1) o.max_sand_speed = std::max(o.max_sand_speed, p.v[i].norm());
  }
  for (int ph : {0, 1}) o.mass_exact[ph] = masses(ph) == m0[ph];
  o.steps = sim.steps();
  return o;
}

}  // namespace

TEST_CASE("dam break over sediment at the parameter extremes: finite, no loss, exact mass",
          "[validation][sediment][extremes]") {
  const Index n_fluid = 100 * 6 + 30 * 30;
  struct Case {
    const char* name;
    std::vector<std::string> set;
  };
  const std::vector<Case> cases = {
      {"density ratio 2.7", {"phases.sand.rho0=2700.0"}},
      {"phi = 0 deg", {"phases.sand.friction_angle=0.0"}},
      {"phi = 45 deg", {"phases.sand.friction_angle=45.0"}},
      {"m = 1e4 s", {"phases.sand.papanastasiou_m=1.0e4"}},
      {"n = 0.5", {"phases.sand.power_index=0.5"}},
      {"n = 1.5", {"phases.sand.power_index=1.5"}},
  };
  for (const auto& c : cases) {
    const Outcome o = run(c.set);
    fmt::print(
        "extremes, {}: {} steps, {} of {} fluid particles inside the tank, finite {}, particle "
        "masses unchanged: water {} sand {}, max sediment speed {:.3f} m/s\n",
        c.name, o.steps, o.inside, o.fluid, o.finite, o.mass_exact[0], o.mass_exact[1],
        o.max_sand_speed);
    INFO(c.name);
    CHECK(o.finite);
    CHECK(o.fluid == n_fluid);
    CHECK(o.inside == n_fluid);
    CHECK(o.mass_exact[0]);
    CHECK(o.mass_exact[1]);
    CHECK(o.max_sand_speed > 0.01);  // the wave has set sediment moving: the case is not idle
  }
}
