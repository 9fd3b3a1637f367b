// The leapfrog's kick_drift / kick (sph/integrate/leapfrog.hpp) on particles whose rates are
// written by hand, against analytic solutions: exact for a constant acceleration, second order
// with a bounded energy error for an oscillator (rates from the position and the predicted
// density), and stable for a diffusive mode a = lambda v~ exactly while lambda dt > -1, which is
// why the viscous time-step limit is halved. Persistence of the carried rates under sort and
// removal is tested on the registry.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <sph/integrate/leapfrog.hpp>
#include <vector>

using namespace sph;

namespace {

/// One fluid particle at x with velocity v and density rho.
void one_particle(Particles<2>& p, Vec2 x, Vec2 v, Real rho = 1000) {
  p.push_back(x, v, rho, 1.0, 0, Kind::fluid, 0);
}

/// Leapfrog steps with rates(p) writing p.a and p.drho from the state it is given.
template <class Rates>
void run(Particles<2>& p, Real dt, int steps, Rates&& rates) {
  rates(p);
  for (int k = 0; k < steps; ++k) {
    kick_drift(p, dt, false);
    rates(p);
    kick(p, dt, false);
  }
}

}  // namespace

TEST_CASE("leapfrog: a constant acceleration is integrated exactly", "[unit][leapfrog]") {
  Particles<2> p;
  p.enable_carried_rates();
  one_particle(p, Vec2(0.1, 2.0), Vec2(1.5, 0.25));
  const Vec2 g(0, -9.81);
  const Real dt = 1e-3;
  const int steps = 500;
  run(p, dt, steps, [&](Particles<2>& q) {
    q.a[0] = g;
    q.drho[0] = 2.0;  // a constant density rate: rho grows linearly
  });
  const Real t = dt * steps;
  const Vec2 x = Vec2(0.1, 2.0) + t * Vec2(1.5, 0.25) + 0.5 * t * t * g;
  CHECK(std::abs(p.x[0][0] - x[0]) < 1e-12);
  CHECK(std::abs(p.x[0][1] - x[1]) < 1e-12);
  CHECK(std::abs(p.v[0][1] - (0.25 + g[1] * t)) < 1e-12);
  CHECK(std::abs(p.rho[0] - (1000 + 2.0 * t)) < 1e-9);
}

TEST_CASE("leapfrog: an oscillator keeps its energy to O(dt^2), with no drift",
          "[unit][leapfrog]") {
  // x'' = -w^2 x: the energy error of velocity Verlet oscillates up to (w dt)^2 / 4 of the energy
  // and does not grow; the phase error after time T is w^3 dt^2 T / 24.
  const Real w = 2 * M_PI, periods = 200;
  for (const Real wdt : {0.1, 0.05}) {
    Particles<2> p;
    p.enable_carried_rates();
    one_particle(p, Vec2(1, 0), Vec2(0, 0));
    const Real dt = wdt / w;
    const int steps = static_cast<int>(std::lround(periods * 2 * M_PI / wdt));
    Real worst = 0;
    const auto energy = [&] {
      return 0.5 * p.v[0].squaredNorm() + 0.5 * w * w * p.x[0].squaredNorm();
    };
    const Real e0 = energy();
    p.a[0] = -w * w * p.x[0];
    for (int k = 0; k < steps; ++k) {
      kick_drift(p, dt, false);
      p.a[0] = -w * w * p.x[0];
      kick(p, dt, false);
      worst = std::max(worst, std::abs(energy() - e0) / e0);
    }
    INFO("w dt = " << wdt);
    CHECK(worst < 0.26 * wdt * wdt);  // (w dt)^2 / 4, bounded over 200 periods: no drift
    CHECK(worst > 0.24 * wdt * wdt);  // and reached: the scheme is second order, not better
    const Real t = dt * steps;
    CHECK(std::abs(p.x[0][0] - std::cos(w * t)) < 1.2 * w * w * w * dt * dt * t / 24 + 1e-9);
  }
}

TEST_CASE("leapfrog: a diffusive mode a = lambda v~ is stable while lambda dt > -1",
          "[unit][leapfrog]") {
  // The evaluation sees the predicted velocity v~ = v + dt a(n), so a viscous mode decays while
  // z = lambda dt > -1 and grows beyond: half the symplectic scheme's interval (z > -2), hence
  // TimeStepControl::viscous_stability = 1/2 (docs/theory.md section 6).
  const auto amplitude = [](Real z) {
    Particles<2> p;
    p.enable_carried_rates();
    one_particle(p, Vec2(0, 0), Vec2(1, 0));
    const Real dt = 1e-3, lambda = z / dt;
    run(p, dt, 400, [&](Particles<2>& q) { q.a[0] = lambda * q.v[0]; });
    return std::abs(p.v[0][0]);
  };
  CHECK(amplitude(-0.5) < 1e-10);
  CHECK(amplitude(-0.9) < 1e-10);
  CHECK(amplitude(-1.1) > 1e10);
}

TEST_CASE("leapfrog: the carried rates stay with their particles through a sort and a removal",
          "[unit][leapfrog]") {
  Particles<2> p;
  p.enable_carried_rates();
  for (int k = 0; k < 5; ++k) one_particle(p, Vec2(k, 0), Vec2(0, 0));
  for (int k = 0; k < 5; ++k) {
    p.a[k] = Vec2(k, -k);
    p.drho[k] = 10.0 * k;
    p.v0[k] = Vec2(100.0 * k, 0);
    p.rho0[k] = 1000.0 + k;
  }
  p.permute({4, 3, 2, 1, 0});
  CHECK(p.a[0] == Vec2(4, -4));
  CHECK(p.drho[1] == 30.0);
  CHECK(p.v0[2] == Vec2(200, 0));
  CHECK(p.rho0[4] == 1000.0);
  CHECK(p.erase_if([&](Index i) { return p.x[i][0] == 3.0; }) == 1);  // the second, k = 3
  REQUIRE(p.size() == 4);
  CHECK(p.a[1] == Vec2(2, -2));
  CHECK(p.drho[1] == 20.0);
  CHECK(p.rho0[3] == 1000.0);
  one_particle(p, Vec2(9, 9), Vec2(0, 0));  // a new particle starts without rates
  CHECK(p.a[4] == Vec2(0, 0));
  CHECK(p.drho[4] == 0.0);
}
