#pragma once
/// Hydrodynamic force of the fluid on one wall object (a bridge deck): minus the sum, over the
/// fluid particles, of the pair forces the object's particles exert on them in the momentum
/// equation (docs/theory.md section 4): pressure, viscous stress (strain-rate operator) or the
/// Morris term against the wall's ghost velocity, and artificial viscosity. By Newton's third law
/// this is the force the fluid exerts on the object, per metre of width in 2D [N/m]: x is drag,
/// y lift. A diagnostic pass (one neighbour loop, at output times only); serial sums in index
/// order, reproducible.
#include <sph/boundary/dummy_particles.hpp>
#include <sph/core/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>

namespace sph {

template <int D, class K>
Vec<D> wall_force(const CellGrid<D>& grid, const Particles<D>& p, const K& W, const Model<D>& model,
                  std::int32_t group) {
  const Real eta2 = model.eta2();
  const bool stress = model.viscosity == ViscosityOperator::strain_rate && p.has_stress();
  const bool morris = model.viscosity == ViscosityOperator::morris && model.viscous();
  const bool apparent = p.has_apparent_viscosity();
  Vec<D> force = Vec<D>::Zero();
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real mui = apparent ? p.eta[i] : model.mu[p.phase[i]];
    const Tait& eos_i = model.eos[p.phase[i]];
    grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
      if (p.is_fluid(j) || p.group[j] != group) return;
      const Real F = W.grad_factor(r);
      const Vec<D> gW = F * xij;
      const Real inv_rr = 1 / (p.rho[i] * p.rho[j]);
      Vec<D> f = -(p.p[i] + p.p[j]) * gW;
      if (stress) f += (p.tau[i] + p.tau[j]) * gW;
      Vec<D> acc = (p.m[j] * inv_rr) * f;
      if (morris)
        acc += (p.m[j] * 2 * mui * inv_rr * F * r * r / (r * r + eta2)) *
               (p.v[i] - viscous_velocity(p, j));
      if (model.alpha_av > 0) {
        const Real vr = (p.v[i] - p.v[j]).dot(xij);
        if (vr < 0) {
          const Real cbar = Real(0.5) * (eos_i.c0 + model.eos[p.phase[j]].c0);
          const Real Pi = -model.alpha_av * cbar * model.h * vr / (r * r + eta2) /
                          (Real(0.5) * (p.rho[i] + p.rho[j]));
          acc -= (p.m[j] * Pi) * gW;
        }
      }
      force -= p.m[i] * acc;  // the reaction on the wall
    });
  }
  return force;
}

}  // namespace sph
