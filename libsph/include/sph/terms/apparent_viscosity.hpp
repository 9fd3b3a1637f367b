#pragma once
/// Apparent viscosity of every fluid particle (only in scenes with a non-Newtonian phase):
/// Newtonian phases keep their mu; HBP phases get eta(gdot, tau_y) from the particle's shear
/// rate gdot = sqrt(2 e:e) (plane strain, e_zz = -tr(grad v)/3 included) and yield stress
/// tau_y(p'), p' the mean effective pressure. Dry scenes (no Newtonian phase) have no pore
/// water, so p' = max(p, 0); scenes with water need the pore-pressure model (not yet).
/// With the strain-rate viscous operator it also writes tau_i = 2 eta_i e_i of fluid particles
/// from the same velocity gradient, so viscous_stress only has the walls left to do.
#include <sph/core/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>

namespace sph {

template <int D, class K>
void apparent_viscosity(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                        const Model<D>& model) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!p.is_fluid(i)) continue;
    const PhaseRheology& r = model.rheology[p.phase[i]];
    const bool stress = p.has_stress();  // the strain-rate operator needs tau from the same gv
    if (!r.hbp && !stress) {
      p.eta[i] = model.mu[p.phase[i]];
      continue;
    }
    const Mat<D> gv = velocity_gradient(grid, p, W, i);
    const Mat<D> e = deviatoric_strain_rate(gv);
    if (r.hbp) {
      const Real gdot = shear_rate(e, -gv.trace() / 3);
      const Real p_eff = std::max(p.p[i], Real(0));
      p.eta[i] = r.hb.eta(gdot, r.yield_stress(p_eff));
    } else {
      p.eta[i] = model.mu[p.phase[i]];
    }
    if (stress) p.tau[i] = (2 * p.eta[i]) * e;
  }
}

}  // namespace sph
