#pragma once
/// Apparent viscosity of every fluid particle (only in scenes with a non-Newtonian phase):
/// Newtonian phases keep their mu; HBP phases get eta(gdot, tau_y) from the particle's shear
/// rate gdot = sqrt(2 e:e) (plane strain, e_zz = -tr(grad v)/3 included) and yield stress
/// tau_y(p'), p' the mean effective pressure: p - p_pore with the column pore-pressure model in
/// scenes with pore water, p itself in dry scenes, never below the phase's floor. Entrained
/// sediment (kernel sediment fraction below the phase's suspension_fraction, scenes with pore
/// water) is a suspension with the Vand viscosity. With erosion_threshold = "shields", a surface
/// particle of the bed (fraction below the threshold's surface_fraction) whose log-law bed shear
/// is below the grains' critical stress stays at the cap (with bed_shear = "wall_function" the
/// stress is the wall function's, p.tau_b, terms/wall_function.hpp). docs/theory.md sections 9,
/// 11 and 15.
/// With the strain-rate viscous operator it also writes tau_i = 2 eta_i e_i of fluid particles
/// from the same velocity gradient, so viscous_stress only has the walls left to do.
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/pore_pressure.hpp>
#include <sph/terms/viscous_stress.hpp>

namespace sph {

/// The log-law bed shear stress [Pa] on sediment particle i of phase `ph` from the water around
/// it: the Shepard mean of the water's velocity relative to i and of its height above i (the
/// y axis is up), both over the water neighbours of i (0 if it has none).
template <int D, class K>
Real surface_bed_shear(const CellGrid<D>& grid, const Particles<D>& p, const K& W, Index i, int ph,
                       const ShieldsThreshold& s, Real rho_w) {
  Vec<D> du = Vec<D>::Zero();
  Real z = 0, w_sum = 0;
  grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
    if (p.is_wall(j) || p.phase[j] == ph) return;
    const Real w = p.m[j] / p.rho[j] * W.w(r);
    du += w * (p.v[j] - p.v[i]);
    z -= w * xij[1];
    w_sum += w;
  });
  if (w_sum <= 0) return 0;
  return s.bed_shear(du.norm() / w_sum, z / w_sum, rho_w);
}

/// The particles of phase `ph`, whose constitutive model is `law` (one type of Rheology).
template <int D, class K, class Law>
void phase_apparent_viscosity(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                              const Model<D>& model, int ph, const Law& law,
                              const PorePressureColumns<D>* pore) {
  const Index n = p.size();
  const bool stress = p.has_stress();  // the strain-rate operator needs tau from the same gv
  const bool write_peff = p.has_effective_pressure();
  const PhaseRheology& r = model.rheology[ph];
  const Real mu = model.mu[ph];
  constexpr bool hbp = Law::per_particle;
  const bool suspension = r.suspension;   // set only for a model that suspends (make_model)
  const bool shields = hbp && r.shields;  // set only with pore water (make_model)
  const bool fraction = suspension || shields;
  const Real rho_w = model.pore_phase >= 0 ? model.eos[model.pore_phase].rho0 : Real(1000);
  const bool wall_function = model.bed_wall_function && p.has_bed_shear();
  // Dynamic chunks: only the non-Newtonian particles do work here, and a bed lies in one part
  // of the Morton order (each particle is computed alone: the result does not depend on it).
#pragma omp parallel for schedule(dynamic, 256)
  for (Index i = 0; i < n; ++i) {
    if (p.is_wall(i) || p.phase[i] != ph) continue;
    if (!hbp && !stress) {
      p.eta[i] = mu;
      continue;
    }
    // One neighbour pass for the velocity gradient and the sediment fraction.
    const auto gf = velocity_gradient_and_fraction(grid, p, W, i, fraction ? ph : -1);
    const Real phi = fraction ? gf.fraction : Real(1);
    const bool suspended = suspension && phi < r.suspension_fraction;
    if (suspended) {
      p.eta[i] = r.vand.viscosity((1 - r.porosity) * phi);
      if (write_peff) p.p_eff[i] = 0;
      if (!stress) continue;
    }
    const Mat<D>& gv = gf.gv;
    const Mat<D> e = deviatoric_strain_rate(gv);
    if (!suspended && hbp) {
      const Real gdot = shear_rate(e, -gv.trace() / 3);
      Real p_eff = p.p[i];
      if (Law::effective_pressure && pore) p_eff -= pore->pore_pressure(p.x[i]);
      p_eff = std::max(p_eff, r.p_eff_floor);
      if (write_peff) p.p_eff[i] = p_eff;
      p.eta[i] = law.eta(gdot, p_eff);
      // A surface grain the water cannot move (Shields) stays at the cap: the bed's rigid limit.
      // With the bed's wall function the stress is its (the one the bed receives), else the
      // log law on the water's mean velocity around the grain.
      if (shields && phi < r.shields_threshold.surface_fraction &&
          !r.shields_threshold.mobile(
              wall_function ? p.tau_b[i]
                            : surface_bed_shear(grid, p, W, i, ph, r.shields_threshold, rho_w)))
        p.eta[i] = law.eta_max();
    } else if (!suspended) {
      p.eta[i] = mu;
    }
    if (stress) p.tau[i] = (2 * p.eta[i]) * e;
  }
}

/// `pore`: the column pore-pressure model, updated this evaluation (nullptr in dry scenes). Each
/// phase's model is visited once, outside the particle loop.
template <int D, class K>
void apparent_viscosity(const CellGrid<D>& grid, Particles<D>& p, const K& W, const Model<D>& model,
                        const PorePressureColumns<D>* pore = nullptr) {
  for (std::size_t k = 0; k < model.rheology.size(); ++k)
    std::visit(
        [&](const auto& law) {
          phase_apparent_viscosity(grid, p, W, model, static_cast<int>(k), law, pore);
        },
        model.rheology[k].law);
}

}  // namespace sph
