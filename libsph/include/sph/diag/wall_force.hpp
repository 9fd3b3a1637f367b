#pragma once
/// Forces between parts of the particle system, from the momentum equation's pair terms
/// (docs/theory.md section 4): pressure, viscous stress (strain-rate operator) or the Morris term
/// (against a wall's ghost velocity; harmonic pair viscosity across phases or with per-particle
/// viscosities), and artificial viscosity. By Newton's third law the force that particles j exert
/// on particle i is minus the force i exerts on them, so these diagnostics give
///  - wall_force: the hydrodynamic force of the fluid on one wall object (a bridge deck), per
///    metre of width in 2D [N/m]: x is drag, y lift;
///  - interphase_traction: the force one fluid phase (water) exerts on another (a sediment bed),
///    per unit length of bed in x-columns [Pa]: x is the bed shear stress, y minus the normal
///    stress.
/// Diagnostic passes (one neighbour loop, at output times only); serial sums in index order,
/// reproducible. The fused step pass (terms/continuity_momentum.hpp) evaluates the same terms
/// inline for speed: a change to one must be made to both (tests/unit/test_wall_force.cpp).
#include <sph/boundary/dummy_particles.hpp>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <sph/terms/wall_function.hpp>
#include <vector>

namespace sph {

/// Acceleration of particle i due to neighbour j [m/s^2] in the momentum equation. `wf`: the
/// wall function of the evaluation (scenes with one), whose cut pairs have no pair viscosity.
template <int D, class K>
Vec<D> pair_acceleration(const Particles<D>& p, const K& W, const Model<D>& model, Index i, Index j,
                         const Vec<D>& xij, Real r, const WallFunctionState<D>* wf = nullptr) {
  const Real F = W.grad_factor(r);
  const Vec<D> gW = F * xij;
  const Real inv_rr = 1 / (p.rho[i] * p.rho[j]);
  Vec<D> f = -(p.p[i] + p.p[j]) * gW;
  if (model.viscosity == ViscosityOperator::strain_rate && p.has_stress())
    f += (p.tau[i] + p.tau[j]) * gW;
  Vec<D> acc = (p.m[j] * inv_rr) * f;
  if (model.viscosity == ViscosityOperator::morris && model.viscous()) {
    const bool apparent = p.has_apparent_viscosity();
    const Real mui = apparent ? p.eta[i] : model.mu[p.phase[i]];
    const Real muj = !p.is_fluid(j) ? mui : apparent ? p.eta[j] : model.mu[p.phase[j]];
    Real mu_pair = pair_viscosity(mui, muj);
    if (p.is_wall(j) && model.roughness(p.group[j]) > 0) mu_pair = 0;
    if (wf && !wf->side.empty() && wf->side[i] * wf->side[j] < 0) mu_pair = 0;
    acc += (p.m[j] * mu_pair * inv_rr * F * r * r / (r * r + model.eta2())) *
           (p.v[i] - viscous_velocity(p, j));
  }
  if (model.alpha_av > 0) {
    const Real vr = (p.v[i] - p.v[j]).dot(xij);
    if (vr < 0) {
      const Real cbar = Real(0.5) * (model.eos[p.phase[i]].c0 + model.eos[p.phase[j]].c0);
      const Real Pi = -model.alpha_av * cbar * model.h * vr / (r * r + model.eta2()) /
                      (Real(0.5) * (p.rho[i] + p.rho[j]));
      acc -= (p.m[j] * Pi) * gW;
    }
  }
  return acc;
}

/// Force of the fluid on the wall particles of `group` [N/m in 2D]; a rough wall's log-law force
/// (the reaction -F_s of its surface particles) from `wf`, the evaluation's wall function.
template <int D, class K>
Vec<D> wall_force(const CellGrid<D>& grid, const Particles<D>& p, const K& W, const Model<D>& model,
                  std::int32_t group, const WallFunctionState<D>* wf = nullptr) {
  Vec<D> force = Vec<D>::Zero();
  for (Index i = 0; i < p.size(); ++i) {
    if (wf && p.is_wall(i) && p.group[i] == group && !wf->weight.empty() && wf->weight[i] > 0)
      force -= wf->force[i];
    if (!p.is_fluid(i)) continue;
    grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
      if (p.is_fluid(j) || p.group[j] != group) return;
      force -= p.m[i] * pair_acceleration(p, W, model, i, j, xij, r, wf);  // the reaction on j
    });
  }
  return force;
}

/// Force per unit bed length [Pa] that fluid phase `from` exerts on fluid phase `on`, binned by
/// the x of the receiving particle into columns [x0 + k bin, x0 + (k + 1) bin), k < out.size().
template <int D, class K>
void interphase_traction(const CellGrid<D>& grid, const Particles<D>& p, const K& W,
                         const Model<D>& model, int from, int on, Real x0, Real bin,
                         std::vector<Vec<D>>& out, const WallFunctionState<D>* wf = nullptr) {
  std::fill(out.begin(), out.end(), Vec<D>::Zero());
  const auto n = static_cast<Real>(out.size());
  // The bed's wall function: its surface grains of phase `on` take -F_s from the water.
  if (wf && !wf->weight.empty())
    for (Index j = 0; j < p.size(); ++j) {
      if (!p.is_fluid(j) || p.phase[j] != on || wf->weight[j] <= 0) continue;
      const Real s = (p.x[j][0] - x0) / bin;
      if (s >= 0 && s < n) out[static_cast<std::size_t>(s)] -= wf->force[j] / bin;
    }
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i) || p.phase[i] != from) continue;
    grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
      if (!p.is_fluid(j) || p.phase[j] != on) return;
      const Real s = (p.x[j][0] - x0) / bin;
      if (!(s >= 0 && s < n)) return;
      out[static_cast<std::size_t>(s)] -=
          (p.m[i] / bin) * pair_acceleration(p, W, model, i, j, xij, r, wf);
    });
  }
}

}  // namespace sph
