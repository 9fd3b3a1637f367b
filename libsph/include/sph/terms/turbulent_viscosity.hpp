#pragma once
/// The eddy viscosity of the turbulent phases ([numerics] turbulence, Model::is_turbulent): each
/// fluid particle of a Newtonian phase takes the apparent viscosity
///   eta_i = mu + rho_i nu_t(|S|_i, d_i)   [Pa s],
/// with |S| = sqrt(2 e:e) from the SPH velocity gradient (seed eq. 11, plane strain) and d_i its
/// distance from the nearest wall or bed (terms/wall_distance.hpp; the mixing length only). The
/// pair passes read it as they read an HBP particle's (pair_viscosity, the implicit solve). Runs
/// after apparent_viscosity, which leaves the Newtonian particles at mu. docs/theory.md section 15.
/// Next to a wall function's surface (a surface particle within the kernel support, p.tau_b > 0)
/// the mixing length takes the log layer's eddy viscosity nu_t = min(kappa d, l_max) u*_w, u*_w
/// the kernel mean of the surface's sqrt(tau_b / rho) (Launder & Spalding 1974: the wall function's
/// u* sets nu_t of the near-wall cells), instead of l^2 |S|: within one support of the wall the
/// SPH gradient averages du/dz ~ 1/z over the kernel and overestimates |S| there (measured on the
/// rough channel, docs/validation.md); in the log layer both are the same, l^2 |S| = kappa z u*.
#include <algorithm>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/rheology/herschel_bulkley_papanastasiou.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <vector>

namespace sph {

/// Sets eta (and tau = 2 eta e with the strain-rate operator) of the turbulent particles;
/// `distance` holds every particle's wall distance [m] (read by the mixing length only). Returns
/// the largest eddy viscosity nu_t of the pass [m^2/s] (the explicit viscous step).
template <int D, class K>
Real turbulent_viscosity(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                         const Model<D>& model, const std::vector<Real>& distance) {
  const Index n = p.size();
  const bool stress = p.has_stress();
  const TurbulenceModel& t = model.turbulence;
  const bool mixing = t.closure == Turbulence::mixing_length;
  const bool wall_law = mixing && p.has_bed_shear();
  const Real reach = W.support();
  Real nu_max = 0;
#pragma omp parallel for schedule(static) reduction(max : nu_max)
  for (Index i = 0; i < n; ++i) {
    if (p.is_wall(i) || !model.is_turbulent(p.phase[i])) continue;
    const Mat<D> gv = velocity_gradient(grid, p, W, i);
    const Mat<D> e = deviatoric_strain_rate(gv);
    const Real gdot = shear_rate(e, -gv.trace() / 3);
    Real nu_t = mixing ? t.mixing.nu_t(gdot, distance[i]) : t.sps.nu_t(gdot);
    if (wall_law && distance[i] < reach) {
      Real su = 0, sw = 0;  // the kernel mean of the surfaces' friction velocity
      grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>&, Real r) {
        if (p.tau_b[j] <= 0) return;
        const Real w = W.w(r);
        su += w * std::sqrt(p.tau_b[j] / p.rho[i]);
        sw += w;
      });
      if (sw > 0) nu_t = t.mixing.log_layer_nu_t(su / sw, distance[i]);
    }
    nu_max = std::max(nu_max, nu_t);
    p.eta[i] = model.mu[p.phase[i]] + p.rho[i] * nu_t;
    if (stress) p.tau[i] = (2 * p.eta[i]) * e;
  }
  return nu_max;
}

}  // namespace sph
