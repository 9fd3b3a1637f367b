// A dam break built in C++, without a scene file: a water column a wide and 2a high collapses in
// an open tank; at T = t sqrt(2g/a) = 2.5 its surge front Z = x/a must lie between Martin & Moyce
// (1952) - 0.1 and the inviscid Ritter front 1 + 2T (the bounds of
// tests/validation/test_dam_break).
#include <cmath>
#include <cstdio>
#include <sph/diag/front.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/builder.hpp>
#include <sph/scene/simulation.hpp>

int main() {
  const double a = 0.1, dx = a / 25, g = 9.81;  // [m], [m], [m/s^2]
  sph::Model<2> model;
  // Water: rho0 1000 kg/m^3, c0 ten times the fastest flow speed sqrt(g 2a), mu 1e-3 Pa s.
  const int water = model.add_phase(sph::Tait(1000.0, 10 * std::sqrt(g * 2 * a)), {.mu = 1e-3});
  model.gravity = {0, -g};
  model.dx = dx;
  model.h = 1.3 * dx;

  sph::SimulationOptions<2> opt;
  opt.domain_min = {-0.05, -0.05};
  opt.domain_max = {0.55, 0.35};
  sph::Simulation<2, sph::CubicSpline<2>> sim(
      model, sph::CubicSpline<2>(model.h), opt, [&](sph::Particles<2>& p, const sph::Model<2>& m) {
        sph::add_fluid_blocks(p, m, {{.phase = water, .min = {0, 0}, .max = {a, 2 * a}}});
        sph::add_tank(p, m, {.min = {0, 0}, .max = {0.5, 0.3}}, false, 1);
      });

  const double T = 2.5, t_end = T / std::sqrt(2 * g / a);  // Martin & Moyce: Z(2.5) = 3.0
  while (sim.time() < t_end) sim.step(t_end);
  const double Z = sph::front_position(sim.particles(), 0.0, 2 * dx) / a;
  std::printf(
      "dam break: %ld particles, %ld steps to t = %.4f s (T = %.1f): front Z = %.2f "
      "(Martin & Moyce 3.00, Ritter 6.00)\n",
      static_cast<long>(sim.particles().size()), sim.steps(), sim.time(), T, Z);
  return Z >= 3.0 - 0.1 && Z <= 1 + 2 * T ? 0 : 1;
}
