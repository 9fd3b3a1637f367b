// The implicit viscous solve (sph/terms/implicit_viscosity.hpp) and its fixed-order sums:
//  - fixed_order_sum gives the same bits on 1 and 2 threads and the sum to round-off;
//  - one backward-Euler solve on a sheared sediment block next to walls satisfies the discrete
//    equations, checked against an independent brute-force evaluation of the Morris operator over
//    all particle pairs (no cell grid, no assembled rows);
//  - a scene that asks for the implicit solve but has no stiff phase runs the explicit code,
//    bit for bit, and a rigid translation is not damped by the solve (no relative velocity);
//  - the implicit solve needs the Morris operator (a clear scene-file error).
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <sph/core/fixed_order_sum.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

TEST_CASE("fixed_order_sum: the same bits for any thread count", "[implicit]") {
  const Index n = 100003;
  std::vector<Real> x(n), partial;
  for (Index k = 0; k < n; ++k) x[k] = std::sin(0.37 * k) * std::exp(-1e-5 * k) * 1e3;
  long double ref = 0, ref2 = 0;
  for (Index k = 0; k < n; ++k) {
    ref += x[k];
    ref2 += static_cast<long double>(x[k]) * x[k];
  }
  const int threads = omp_get_max_threads();
  Real out1[2], out2[2];
  const auto sum = [&](Real(&out)[2]) {
    fixed_order_sum<2>(n, partial, out, [&](Index k, Real(&acc)[2]) {
      acc[0] += x[k];
      acc[1] += x[k] * x[k];
    });
  };
  omp_set_num_threads(1);
  sum(out1);
  omp_set_num_threads(2);
  sum(out2);
  omp_set_num_threads(threads);
  CHECK(std::memcmp(out1, out2, sizeof out1) == 0);
  CHECK(out1[0] == Approx(static_cast<double>(ref)).epsilon(1e-12));
  CHECK(out1[1] == Approx(static_cast<double>(ref2)).epsilon(1e-14));
}

namespace {

SceneConfig sheared_block(const std::string& integration, const std::string& rheology) {
  return parse_scene_config(R"(
[time]
end = 1.0
[domain]
min = [-0.05, -0.05]
max = [0.25, 0.2]
[gravity]
g = [0.0, -9.81]
[discretisation]
dx = 0.01
[numerics]
viscous_integration = ")" + integration +
                                R"("
[phases.mud]
rho0 = 1800.0
c0 = 20.0
)" + rheology + R"(
[[blocks]]
phase = "mud"
min = [0.0, 0.0]
max = [0.2, 0.1]
[[walls]]
min = [0.0, 0.0]
max = [0.2, 0.15]
)",
                            "sheared block");
}

const std::string kHbp = R"(rheology = "hbp"
dynamic_viscosity = 0.5
yield_criterion = "constant"
yield_stress = 20.0
papanastasiou_m = 100.0
viscosity_cap = 1000.0)";

}  // namespace

TEST_CASE("implicit solve satisfies the backward-Euler Morris equations", "[implicit]") {
  const auto cfg = sheared_block("implicit", kHbp);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  auto& p = sim.particles();
  const auto& model = sim.model();
  REQUIRE(model.implicit());
  // A shear flow with a vortex on top, so that every pair has a relative velocity.
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i))
      p.v[i] =
          Vec2(0.3 * p.x[i][1] + 0.1 * std::sin(20 * p.x[i][0]), 0.05 * std::cos(30 * p.x[i][1]));
  sim.compute_rates();  // eta, wall state and a at this state
  for (Index i = 0; i < p.size(); ++i) p.v0[i] = p.v[i];
  const Real dt = 1e-3;  // ~50x the explicit viscous limit at the cap
  ImplicitViscosityControl c;
  c.tolerance = 1e-12;
  c.max_iterations = 2000;
  ImplicitViscosity<2> solver;
  const auto s = solver.solve(sim.grid(), p, sim.kernel(), model, dt, c);
  INFO(s.iterations << " iterations, residual " << s.residual);
  REQUIRE(s.converged);
  CHECK(s.unknowns == static_cast<Index>(std::lround(0.2 / 0.01 * 0.1 / 0.01)));
  // Brute force over all pairs: m_i (v_i - v~_i) = dt sum_j c_ij (u_j - v_i), u_j = v_j for fluid
  // j and, for a wall, the ghost velocity of the wall pass at the solved velocities, u_w = v_w -
  // beta (v~_w - v_w): v~_w the Shepard average of the fluid velocities around it, beta = d_w / d~
  // with d~ the Shepard average of their distances from the wall surface (at least dx/2).
  const auto& W = sim.kernel();
  const Real support = 2 * cfg.h(), eta2 = model.eta2();
  std::vector<Vec2> ghost(p.size(), Vec2::Zero());
  for (Index w = 0; w < p.size(); ++w) {
    if (p.is_fluid(w)) continue;
    Real sw = 0, sd = 0;
    Vec2 sv = Vec2::Zero();
    for (Index f = 0; f < p.size(); ++f) {
      const Real r = (p.x[f] - p.x[w]).norm();
      if (!p.is_fluid(f) || r >= support) continue;
      const Real wf = W.w(r);
      sw += wf;
      sv += wf * p.v[f];
      sd += wf * ((p.x[f] - p.x[w]).dot(p.wall_normal[w]) - p.wall_depth[w]);
    }
    if (sw == 0) continue;
    const Real beta = p.wall_normal[w].squaredNorm() > 0
                          ? p.wall_depth[w] / std::max(sd / sw, Real(0.5) * cfg.discretisation.dx)
                          : Real(1);
    ghost[w] = p.v[w] - beta * (sv / sw - p.v[w]);
  }
  Real worst = 0, scale = 0;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    Vec2 rhs = Vec2::Zero();
    for (Index j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const Vec2 xij = p.x[i] - p.x[j];
      const Real r2 = xij.squaredNorm();
      if (r2 >= support * support) continue;
      const bool wall = !p.is_fluid(j);
      const Real mu_ij = pair_viscosity(p.eta[i], wall ? p.eta[i] : p.eta[j]);
      const Real cij = p.m[i] * p.m[j] * mu_ij * -W.grad_factor(std::sqrt(r2)) * r2 /
                       ((r2 + eta2) * p.rho[i] * p.rho[j]);
      rhs += dt * cij * ((wall ? ghost[j] : p.v[j]) - p.v[i]);
    }
    const Vec2 vtilde = p.v0[i] + dt * p.a[i];
    const Vec2 lhs = p.m[i] * (p.v[i] - vtilde);
    worst = std::max(worst, (lhs - rhs).norm() / p.m[i]);
    scale = std::max(scale, (p.v[i] - vtilde).norm());
    // a_visc is the viscous acceleration the solve applied.
    CHECK((p.a_visc[i] - (p.v[i] - vtilde) / dt).norm() < 1e-9 * (1 + p.a_visc[i].norm()));
  }
  INFO("largest equation residual " << worst << " m/s against a viscous change of up to " << scale
                                    << " m/s");
  CHECK(scale > 1e-3);          // the solve did change the velocities
  CHECK(worst < 1e-8 * scale);  // and they satisfy the equations
}

TEST_CASE("implicit solve: no stiff phase runs the explicit code, and rigid motion is kept",
          "[implicit]") {
  // Water only, c0 = 20 m/s: its explicit viscous step is far above the acoustic one, so
  // "implicit" treats no phase and the run is the explicit one, bit for bit.
  const std::string water = "dynamic_viscosity = 1.0e-3";
  const auto run = [&](const std::string& integration) {
    const auto cfg = sheared_block(integration, water);
    Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
    CHECK_FALSE(sim.model().implicit());
    for (int k = 0; k < 50; ++k) sim.step(1.0);
    return std::vector<Vec2>(sim.particles().v);
  };
  const auto a = run("explicit"), b = run("implicit");
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0);

  // A rigid translation of a stiff block away from walls (no gravity, no wall neighbours) has no
  // relative velocity: the solve leaves it exactly as it is.
  auto cfg = parse_scene_config(R"(
[time]
end = 1.0
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[gravity]
g = [0.0, 0.0]
[discretisation]
dx = 0.02
[numerics]
viscous_integration = "implicit"
[phases.mud]
rho0 = 1800.0
c0 = 20.0
)" + kHbp + R"(
[[blocks]]
phase = "mud"
min = [0.0, 0.0]
max = [0.2, 0.2]
velocity = [0.5, -0.25]
hydrostatic = false
)",
                                "rigid block");
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  for (int k = 0; k < 20; ++k) sim.step(1.0);
  Real err = 0;
  for (const auto& v : sim.particles().v) err = std::max(err, (v - Vec2(0.5, -0.25)).norm());
  INFO("largest deviation from the rigid velocity " << err << " m/s");
  CHECK(err < 1e-9);
}

TEST_CASE("implicit solve needs the Morris operator", "[implicit][config]") {
  try {
    parse_scene_config(R"(
[time]
end = 1.0
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[discretisation]
dx = 0.1
[numerics]
viscosity_operator = "strain_rate"
viscous_integration = "implicit"
[phases.water]
rho0 = 1000.0
c0 = 10.0
dynamic_viscosity = 1.0e-3
)",
                       "scene.toml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("scene.toml") != std::string::npos);
    CHECK(m.find("numerics.viscous_integration") != std::string::npos);
    CHECK(m.find("morris") != std::string::npos);
  }
}
