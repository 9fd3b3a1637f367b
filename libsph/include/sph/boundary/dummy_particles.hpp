#pragma once
/// Wall (dummy) particle state of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057, eqs. 22-28:
/// p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f x_wf W_wf) / sum_f W_wf   (x_wf = x_w - x_f),
/// rho_w from p_w by the wall's equation of state, and a no-slip ghost velocity for the viscous
/// terms only. Adami's ghost velocity 2 v_w - v~ (v~ = sum_f v_f W_wf / sum_f W_wf) mirrors the
/// smoothed fluid velocity at every wall depth; we extrapolate it linearly to the particle's
/// depth d_w behind the wall surface instead (as Morris et al. 1997 do):
///   v_ghost = v_w - (v~ - v_w) d_w / d~,   d~ = sum_f W_wf (distance of f from the surface) /
///   sum_f W_wf,
/// with d~ >= dx/2, so that the velocity vanishes on the wall surface (docs/theory.md).
/// A rough wall (Model::roughness > 0) is free-slip instead: its ghost velocity takes the fluid's
/// tangential velocity and extrapolates only the normal part (its shear stress is the log law's,
/// terms/wall_function.hpp).
/// Walls move at their prescribed velocity (a_w = 0). Each wall particle takes the phase of its
/// nearest fluid neighbour as its reference phase (density and mass from that phase's EOS).
/// Negative wall pressures are clipped at 0 so that fluid leaving a wall is not sucked back
/// (documented in docs/theory.md).
#include <algorithm>
#include <cmath>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>

namespace sph {

/// The no-slip extrapolation ratio d_w / d of a wall particle at depth d_w [m] behind the wall
/// surface and fluid at distance d [m] in front of it, d floored at dx/2: the ghost velocity is
/// v_w - ratio (v_fluid - v_w). Also the implicit viscous solve's (terms/implicit_viscosity.hpp).
inline Real no_slip_ratio(Real wall_depth, Real fluid_distance, Real dx) noexcept {
  return wall_depth / std::max(fluid_distance, Real(0.5) * dx);
}

template <int D, class K>
void dummy_wall_state(const CellGrid<D>& grid, Particles<D>& p, const K& W, const Model<D>& model) {
  const Index n = p.size();
  const Real volume = std::pow(model.dx, D);  // lattice volume of a wall particle [m^D]
#pragma omp parallel
  {
    NeighborBatch<D> batch;
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      if (!p.is_wall(i)) continue;
      Real sw = 0, spw = 0, sd = 0;
      Vec<D> srx = Vec<D>::Zero(), svw = Vec<D>::Zero();
      const Vec<D> n_i = p.wall_normal[i];
      const Real d_i = p.wall_depth[i];
      Real w_near = 0;
      std::int32_t phase_near = p.phase[i];
      const Real nx = n_i[0], ny = n_i[1];
      grid.for_each_neighbor_batch(
          p.x, i, batch, [&](const NeighborBatch<D>& nb, int count) SPH_INLINE {
            // Branch-free over the batch: a wall neighbour enters with weight 0.
            for (int k = 0; k < count; ++k) {
              const Index j = nb.j[k];
              const Real dx = nb.dx[0][k], dy = nb.dx[1][k];
              const Real w = p.kind[j] != Kind::wall ? W.w(std::sqrt(nb.r2[k])) : Real(0);
              const bool nearer = w > w_near;
              w_near = nearer ? w : w_near;
              phase_near = nearer ? p.phase[j] : phase_near;
              sw += w;
              spw += p.p[j] * w;
              const Real rw = p.rho[j] * w;
              srx[0] += rw * dx;
              srx[1] += rw * dy;
              svw[0] += w * p.v[j][0];
              svw[1] += w * p.v[j][1];
              sd += w * (-(dx * nx + dy * ny) - d_i);  // distance of fluid j in front of the wall
            }
          });
      // The wall takes the phase of its nearest fluid neighbour as its reference: its density
      // and mass follow that phase's equation of state, so that m_w / rho_w = dx^D whatever fluid
      // touches it (a sediment bed on a floor, water against a side wall).
      p.phase[i] = phase_near;
      const Tait& eos = model.eos[phase_near];
      p.m[i] = eos.rho0 * volume;
      if (sw > 0) {
        const Real pw = std::max(Real(0), (spw + model.gravity.dot(srx)) / sw);
        p.p[i] = pw;
        p.rho[i] = eos.density(pw);
        const bool has_normal = n_i.squaredNorm() > 0;
        const Real ratio = has_normal ? no_slip_ratio(d_i, sd / sw, model.dx) : Real(1);
        const Vec<D> rel = svw / sw - p.v[i];
        if (model.roughness(p.group[i]) > 0 && has_normal) {
          // A rough wall (terms/wall_function.hpp): free-slip for the viscous terms, the ghost
          // keeps the fluid's tangential velocity and extrapolates only the normal part.
          const Vec<D> rel_n = rel.dot(n_i) * n_i;
          p.vw[i] = p.v[i] + (rel - rel_n) - ratio * rel_n;
        } else {
          p.vw[i] = p.v[i] - ratio * rel;
        }
        p.wall_ratio[i] = ratio;
      } else {
        p.p[i] = 0;
        p.rho[i] = eos.rho0;
        p.vw[i] = p.v[i];
        p.wall_ratio[i] = 0;
      }
    }
  }
}

}  // namespace sph
