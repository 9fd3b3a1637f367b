#pragma once
/// The main pair pass: density rate (seed eq. 5, in its multi-phase form) with optional density
/// diffusion, and acceleration (seed eq. 6 with the total stress sigma = -p I + tau) with optional
/// Monaghan artificial viscosity or the Morris et al. (1997) laminar operator. Gather into row i:
/// no atomics, so the result does not depend on the thread count.
///
///   drho_i/dt = rho_i sum_j V_j v_ij . grad_i W_ij  +  D_i
///   dv_i/dt   = sum_j m_j [ -(p_i + p_j) I + tau_i + tau_j ] / (rho_i rho_j) . grad_i W_ij + g
///             (or, with the Morris operator, the viscous part
///              sum_j m_j mu_ij (x_ij . grad_i W_ij) / (rho_i rho_j (r^2 + eta^2)) v_ij)
///             - sum_j m_j Pi_ij grad_i W_ij                                     (artificial visc.)
/// with V_j = m_j / rho_j. D_i is Molteni & Colagrossi (2009) or Fourtakas et al. (2019):
///   D_i = 2 delta h c0 sum_j V_j [(rho_i - rho_j) - (rho_i^H - rho_j^H)] x_ij . grad_i W_ij / (r^2
///   + eta^2)
/// where the hydrostatic part rho_i^H - rho_j^H = rho_ij g . x_ij / c^2(rho_ij) (Fourtakas only).
#include <sph/boundary/dummy_particles.hpp>
#include <sph/core/model.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/viscous_stress.hpp>

namespace sph {

/// ApparentViscosity: read the per-particle viscosity p.eta (scenes with a non-Newtonian phase)
/// instead of the phase constants; a water-only scene compiles the loop without it.
/// EvolvingH: pairs use the kernel at h_ij = (h_i + h_j) / 2 from p.h.
template <bool ApparentViscosity = false, bool EvolvingH = false, int D, class K>
void continuity_and_momentum(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                             const Model<D>& model) {
  const Index n = p.size();
  const Real eta2 = model.eta2();
  const bool stress = model.viscosity == ViscosityOperator::strain_rate && p.has_stress();
  const bool morris = model.viscosity == ViscosityOperator::morris && model.viscous();
  const bool dbc = model.boundary == BoundaryMethod::dynamic;
  const bool diffuse = model.diffusion != DensityDiffusion::none && model.delta > 0;
  const bool hydro = model.diffusion == DensityDiffusion::fourtakas;
  const Real alpha = model.alpha_av;
  const Real h = model.h;
  const Real inv_2h = Real(0.5) / h;

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const bool fluid_i = p.is_fluid(i);
    if (!fluid_i && !dbc) continue;  // dummy walls get their state from dummy_wall_state
    const Vec<D> xi_v = p.v[i];
    const Real rhoi = p.rho[i];
    const Real pi = p.p[i];
    const int phi = p.phase[i];
    const Tait& eos_i = model.eos[phi];
    const Real dcoef = 2 * model.delta * h * eos_i.c0;
    const Real mui = ApparentViscosity ? p.eta[i] : model.mu[phi];
    const Real hi = EvolvingH ? p.h[i] : h;
    Real drho_v = 0, drho_d = 0;  // velocity-divergence and diffusion parts
    Vec<D> acc = Vec<D>::Zero();
    grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) SPH_INLINE {
      const Real F =
          EvolvingH ? scaled_grad_factor(W, r, (hi + p.h[j]) * inv_2h) : W.grad_factor(r);
      const Vec<D> gW = F * xij;
      const Real rhoj = p.rho[j];
      const Real vj = p.m[j] / rhoj;
      const Vec<D> vij = xi_v - p.v[j];
      drho_v += vj * vij.dot(gW);
      if (!fluid_i) return;  // a dynamic wall only needs its density rate
      const bool fluid_j = p.is_fluid(j);
      const Real inv_rr = 1 / (rhoi * rhoj);
      // Pressure and viscous stress: sigma = -p I + tau.
      Vec<D> f = -(pi + p.p[j]) * gW;
      if (stress) f.noalias() += (p.tau[i] + p.tau[j]) * gW;
      acc.noalias() += (p.m[j] * inv_rr) * f;
      if (morris) {
        // mu_i + mu_j for a pair of one phase; twice the harmonic mean across phases, so that a
        // bed's huge viscosity does not leak into the water (GPUSPH); walls take mu_i.
        Real mu_pair = 2 * mui;
        if (fluid_j) {
          const Real muj = ApparentViscosity ? p.eta[j] : model.mu[p.phase[j]];
          mu_pair = (p.phase[j] == phi && !ApparentViscosity)
                        ? mui + muj
                        : 4 * mui * muj / std::max(mui + muj, Real(1e-300));
        }
        const Vec<D> uij = xi_v - viscous_velocity(p, j);
        acc.noalias() += (p.m[j] * mu_pair * inv_rr * F * r * r / (r * r + eta2)) * uij;
      }
      if (alpha > 0) {
        const Real vr = vij.dot(xij);
        if (vr < 0) {
          const Real cbar = Real(0.5) * (eos_i.c0 + model.eos[p.phase[j]].c0);
          const Real mu_ij = h * vr / (r * r + eta2);
          const Real Pi = -alpha * cbar * mu_ij / (Real(0.5) * (rhoi + rhoj));
          acc.noalias() -= (p.m[j] * Pi) * gW;
        }
      }
      if (diffuse && fluid_j && p.phase[j] == phi) {
        Real drho = rhoi - rhoj;
        if (hydro) {
          const Real rbar = Real(0.5) * (rhoi + rhoj);
          const Real s = rbar / eos_i.rho0, s2 = s * s;
          drho -= rbar * model.gravity.dot(xij) / (eos_i.c0 * eos_i.c0 * s2 * s2 * s2);
        }
        drho_d += dcoef * vj * drho * F * r * r / (r * r + eta2);
      }
    });
    p.drho[i] = rhoi * drho_v + drho_d;
    p.a[i] = fluid_i ? Vec<D>(acc + model.gravity) : Vec<D>::Zero();
  }
}

}  // namespace sph
