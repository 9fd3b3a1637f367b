// A code that links libsph: builds a small still-water scene from text, steps it, and checks
// that mass is conserved and the bottom pressure is hydrostatic to a few percent.
#include <cstdio>
#include <sph/diag/conservation.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

int main() {
  const auto cfg = sph::parse_scene_config(R"(
[domain]
min = [-0.1, -0.1]
max = [0.5, 0.5]
[time]
end = 0.05
[discretisation]
dx = 0.02
[phases.water]
c0 = 15.0
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.4, 0.2]
[[walls]]
min = [0.0, 0.0]
max = [0.4, 0.3]
)",
                                           "consumer scene");
  sph::Simulation<2, sph::CubicSpline<2>> sim(cfg, sph::CubicSpline<2>(cfg.h()));
  const auto m0 = sph::fluid_budget(sim.particles(), 1, sim.model().gravity).mass[0];
  while (sim.time() < cfg.time.end) sim.step(cfg.time.end);
  const auto& p = sim.particles();
  const auto m1 = sph::fluid_budget(p, 1, sim.model().gravity).mass[0];
  double p_bottom = 0;
  int n = 0;
  for (sph::Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i) && p.x[i][1] < 0.02) {
      p_bottom += p.p[i];
      ++n;
    }
  p_bottom /= n;
  const double expect = 1000 * 9.81 * 0.19;  // bottom row centre is dx/2 above the floor
  std::printf(
      "consumer: %d particles, %ld steps, mass %.6f -> %.6f kg/m, bottom p %.1f Pa (hydrostatic "
      "%.1f Pa)\n",
      static_cast<int>(p.size()), sim.steps(), m0, m1, p_bottom, expect);
  return (m0 == m1 && std::abs(p_bottom - expect) < 0.1 * expect) ? 0 : 1;
}
