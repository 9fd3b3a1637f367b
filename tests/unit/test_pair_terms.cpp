// The named pair terms of the fused pass (sph/terms/*.hpp), each against its textbook form on
// one hand-computed pair: pressure (pairwise momentum conservation), Monaghan's artificial
// viscosity, the Morris laminar term, the strain-rate stress divergence, the wall ghost, density
// diffusion (the Fourtakas hydrostatic correction) and gravity.
#include <catch2/catch.hpp>
#include <cmath>
#include <sph/eos/tait.hpp>
#include <sph/terms/artificial_viscosity.hpp>
#include <sph/terms/density_diffusion.hpp>
#include <sph/terms/gravity.hpp>
#include <sph/terms/morris_viscosity.hpp>
#include <sph/terms/pressure_force.hpp>
#include <sph/terms/strain_rate_stress.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <sph/terms/wall_ghost.hpp>

using namespace sph;

namespace {

// One pair: i at (0.004, 0.007) from j, both water-like; grad_i W_ij = F x_ij with F < 0.
constexpr Real dx = 0.004, dy = 0.007, r2 = dx * dx + dy * dy;
constexpr Real h = 0.0065, eta2 = 0.01 * h * h;
constexpr Real F = -3.1e5;  // [1/m^4] the kernel's gradient factor at r (a value, not a kernel)
constexpr Real rho_i = 1003.0, rho_j = 998.5, m_i = 0.0251, m_j = 0.0249;

}  // namespace

TEST_CASE("pair terms: pressure conserves momentum pairwise", "[pair_terms]") {
  const Real p_i = 4.2e3, p_j = 1.7e3;
  CHECK(pressure_pair_coefficient(p_i, p_j) == -5.9e3);  // [Pa] both pressures push
  // a_i = m_j / (rho_i rho_j) F coef x_ij, a_j the same with x_ji = -x_ij: m_i a_i + m_j a_j = 0.
  const Real c = pressure_pair_coefficient(p_i, p_j);
  const Real ai = m_j / (rho_i * rho_j) * F * c * dx;
  const Real aj = m_i / (rho_j * rho_i) * F * pressure_pair_coefficient(p_j, p_i) * -dx;
  CHECK(std::abs(m_i * ai + m_j * aj) < 1e-15 * std::abs(m_i * ai));
  CHECK(ai > 0);  // i pushed away from j (x_ij > 0, F < 0, coef < 0)
}

TEST_CASE("pair terms: Monaghan artificial viscosity against Pi_ij", "[pair_terms]") {
  const Real alpha = 0.05, cbar = 0.5 * (20.0 + 22.0), rbar = 0.5 * (rho_i + rho_j);
  const Real v_dot_x = -0.3 * dx + 0.1 * dy;  // approaching: v_ij . x_ij < 0
  REQUIRE(v_dot_x < 0);
  const Real Pi = -alpha * h * cbar * v_dot_x / (rbar * (r2 + eta2));  // Monaghan (1992)
  const Real coef = artificial_viscosity_coefficient(alpha * h, cbar, v_dot_x, 1 / (r2 + eta2),
                                                     rho_i, rho_j, 1 / rbar);
  // The pass's form m_j / (rho_i rho_j) F coef x_ij against the textbook -m_j Pi_ij F x_ij.
  const Real a_pass = m_j / (rho_i * rho_j) * F * coef * dx, a_book = -m_j * Pi * F * dx;
  CHECK(a_pass == Approx(a_book).epsilon(1e-13));
  CHECK(a_pass > 0);  // i, approaching j, is pushed back along x_ij: a viscous pressure
  CHECK(artificial_viscosity_coefficient(alpha * h, cbar, -v_dot_x, 1 / (r2 + eta2), rho_i, rho_j,
                                         1 / rbar) == 0);  // separating pairs feel none
}

TEST_CASE("pair terms: Morris laminar viscosity against its textbook form", "[pair_terms]") {
  const Real mu_i = 1e-3, mu_j = 3e-3, mu_ij = pair_viscosity(mu_i, mu_j);
  CHECK(mu_ij == Approx(4 * mu_i * mu_j / (mu_i + mu_j)).epsilon(1e-15));
  const Real du = 0.12;  // v_ij = (du, 0): shear across the pair
  const Real factor = morris_pair_factor(m_j / (rho_i * rho_j), mu_ij, F, r2 / (r2 + eta2));
  // m_j mu_ij (x_ij . grad_i W_ij) / (rho_i rho_j (r^2 + eta^2)) v_ij, grad_i W_ij = F x_ij.
  const Real book = m_j * mu_ij * (F * r2) / (rho_i * rho_j * (r2 + eta2)) * du;
  CHECK(factor * du == Approx(book).epsilon(1e-13));
  CHECK(factor * du < 0);  // the faster particle is slowed: viscosity damps v_ij
}

TEST_CASE("pair terms: strain-rate stress divergence (tau_i + tau_j) x_ij", "[pair_terms]") {
  Mat<2> ti, tj;
  ti << 2.0, 0.5, 0.5, -2.0;
  tj << 1.0, -0.25, -0.25, -1.0;
  const PairTraction t = strain_rate_stress_pair(ti, tj, dx, dy);
  CHECK(t.x == Approx(3.0 * dx + 0.25 * dy).epsilon(1e-15));
  CHECK(t.y == Approx(0.25 * dx - 3.0 * dy).epsilon(1e-15));
}

TEST_CASE("pair terms: a wall neighbour shows its ghost velocity and 2 mu_i", "[pair_terms]") {
  CHECK(viscous_neighbor_velocity(1, 0.7, -0.3) == 0.7);   // a fluid neighbour: its own v
  CHECK(viscous_neighbor_velocity(0, 0.7, -0.3) == -0.3);  // a wall: the ghost velocity
  const Real mu = 2.5e-3;
  CHECK(wall_pair_viscosity(mu) == Approx(pair_viscosity(mu, mu)).epsilon(1e-15));
}

TEST_CASE("pair terms: density diffusion leaves a hydrostatic pair alone (Fourtakas)",
          "[pair_terms]") {
  // i above j by dy in a still column: dp/dy = rho g, rho from the Tait EOS (the weight of the
  // water between them at its own density, by fixed-point iteration).
  const Tait eos(1000.0, 20.0);
  const Real g = -9.81, p_i = 3.4e3;
  const Real ri = eos.density(p_i);
  Real rj = ri;
  for (int k = 0; k < 20; ++k) rj = eos.density(p_i - 0.5 * (ri + rj) * g * dy);
  const Real rbar = 0.5 * (ri + rj);
  const Real hyd = 1 / (eos.c0 * eos.c0);
  const Real with =
      density_diffusion_difference(ri, rj, rbar, 1 / rbar, eos.rho0, hyd, 0, g, 0, dy);
  const Real without =
      density_diffusion_difference(ri, rj, rbar, 1 / rbar, eos.rho0, 0, 0, g, 0, dy);
  CHECK(without == ri - rj);  // Molteni & Colagrossi: the whole difference diffuses
  CHECK(without < 0);         // the upper particle is lighter
  // The hydrostatic part cancels the difference to O(dy^2) (measured 3.3e-8 of it here).
  CHECK(std::abs(with) < 1e-6 * std::abs(without));
  CHECK(density_diffusion_coefficient(0.1, h, 20.0) == Approx(2 * 0.1 * h * 20.0));
}

TEST_CASE("pair terms: gravity is added to the pair sum", "[pair_terms]") {
  // At hydrostatic rest the pair sum (+9.81 m/s^2, upward) cancels g; without pair forces a
  // particle falls at g.
  CHECK(with_gravity(9.81, -9.81) == 0);
  CHECK(with_gravity(0, -9.81) == -9.81);
}
