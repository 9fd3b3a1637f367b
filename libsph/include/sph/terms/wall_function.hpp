#pragma once
/// The log-law wall function (docs/theory.md section 15) of rough walls (WallConfig roughness > 0)
/// and of saturated sediment beds ([numerics] bed_shear = "wall_function"). A WCSPH water at dx of
/// centimetres cannot resolve a wall's boundary layer (its viscous and roughness layers are
/// millimetres thin), so the viscous pair term forms the wall stress as mu du/dy across one
/// spacing: laminar, and set by dx. Here the pair viscosity between the water and a rough wall or
/// a bed is cut (the pair pass reads `side` and the wall's phase tag), and the surface exerts the
/// stress of the rough-wall log law (rheology/log_law.hpp) instead:
///  1. Each surface particle s samples the water (the Newtonian fluid) around it with the kernel
///     weights w_sj = V_j W(r_sj): the Shepard mean u of the velocity relative to s and the mean
///     height y of the sample above the surface, y = sum_j w_sj (x_j - x_s) . n_s / S_s - d_s,
///     S_s = sum_j w_sj, floored at dx/2. The part of u parallel to the surface, u_t, gives
///     tau_s = rho u*^2, u* = kappa |u_t| / ln(30 y / k_s), rho the sample's mean density.
///     Surface particles: a rough wall's first layer (depth d_s < dx behind its surface, normal
///     n_s); a bed's grains that no bed grain covers (bed_profile's rule: none of its phase less
///     than 0.55 dx to the side and 1.5 dx above), d_s = dx/2, n_s the normal of the bed surface of
///     the pore-pressure columns (terms/pore_pressure.hpp) from its slope over +-2 dx (without
///     columns, or where a column within 2 dx has no bed: the gradient of the water's kernel volume
///     fraction at the grain). A bed grain is one whose kernel sediment fraction is at least its
///     phase's suspension fraction (suspended grains keep the pair viscosity with the water).
///  2. The surface length dx^(D-1) of s receives the force F_s = -dx tau_s u_t / |u_t| (per unit
///     width), which goes to the water it sampled in the shares w_sj / S_s:
///       dv_j/dt += sum_s F_s W(r_sj) / (rho_j S_s),
///     so that sum_j m_j dv_j/dt = sum_s F_s exactly (up to round-off); a bed grain takes -F_s
///     (dv_s/dt -= F_s / m_s): momentum is conserved to round-off. A wall takes it too (it does not
///     move; wall_force adds it to the wall's force).
///  Not done yet (docs/theory.md section 15): the pair pressure between water and a bed of
///     particles a spacing apart also carries a form drag of the particles' bumps, a roughness of
///     dx rather than of the grains (47 Pa against the 9.8 Pa a uniform flow puts on the sand
///     channel's bed, docs/validation.md); projecting the pair pressure on the bed normal removed
///     it but let water slide between the surface grains and the run failed.
/// Both passes gather, so the result does not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/pore_pressure.hpp>
#include <vector>

namespace sph {

/// Per particle: the force its surface gives the water [N/m] and the kernel sum S_s of the water
/// it sampled (0 for a particle that is no surface), the sample's height above the surface [m],
/// and its side of a cut interface: +1 a bed grain, -1 water (scenes with the bed's wall
/// function; 0 otherwise), and a bed grain's unit normal (its surface's, below). Its stress tau_s
/// [Pa] goes to p.tau_b.
template <int D>
struct WallFunctionState {
  std::vector<Vec<D>> force;
  std::vector<Real> weight;
  std::vector<Real> height;
  std::vector<Real> side;
  std::vector<Vec<D>> normal;
};

/// True if wall particle i is a surface particle of a rough wall.
template <int D>
bool rough_surface_particle(const Particles<D>& p, const Model<D>& model, Index i) noexcept {
  return p.is_wall(i) && p.has_wall_velocity() && model.roughness(p.group[i]) > 0 &&
         p.wall_depth[i] < model.dx;
}

namespace detail {

/// The kernel sample of the water around particle i: sums of w, w (v_j - v_i), w (x_j - x_i),
/// w rho_j over Newtonian fluid neighbours.
template <int D>
struct WaterSample {
  Real sw = 0, srho = 0;
  Vec<D> du = Vec<D>::Zero(), dx = Vec<D>::Zero();
  template <class K>
  void add(const Particles<D>& p, const K& W, Index i, Index j, const Vec<D>& xij, Real r) {
    const Real w = p.m[j] / p.rho[j] * W.w(r);
    sw += w;
    du += w * (p.v[j] - p.v[i]);
    dx -= w * xij;
    srho += w * p.rho[j];
  }
};

/// Writes the stress and force of surface particle i from its sample into s and p.tau_b.
template <int D>
void surface_stress(Particles<D>& p, const WaterSample<D>& w, const Vec<D>& n, Real depth, Real ks,
                    Real dx, Index i, WallFunctionState<D>& s) {
  if (w.sw <= 0) return;
  const Vec<D> u = w.du / w.sw;
  const Vec<D> ut = u - u.dot(n) * n;
  const Real speed = ut.norm();
  const Real y = std::max(w.dx.dot(n) / w.sw - depth, Real(0.5) * dx);
  const Real tau = RoughLogLaw{ks}.shear_stress(speed, y, w.srho / w.sw);
  const Real length = std::pow(dx, D - 1);  // surface per surface particle [m^(D-1)]
  s.weight[i] = w.sw;
  s.height[i] = y;
  if (p.has_bed_shear()) p.tau_b[i] = tau;
  if (speed > 0) s.force[i] = (-length * tau / speed) * ut;
}

}  // namespace detail

/// Step 1: the surface particles' sample, stress and force, and the sides of the cut interface,
/// into `s`; p.tau_b. Runs before the apparent viscosity (the Shields gate reads p.tau_b).
/// `pore`: the pore-pressure columns of this evaluation (the bed normals), updated before.
template <int D, class K>
void wall_function_stress(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                          const Model<D>& model, WallFunctionState<D>& s,
                          const PorePressureColumns<D>* pore = nullptr) {
  const Index n = p.size();
  const auto un = static_cast<std::size_t>(n);
  s.force.assign(un, Vec<D>::Zero());
  s.weight.assign(un, 0);
  s.height.assign(un, 0);
  s.side.assign(un, 0);
  s.normal.assign(un, Vec<D>::Zero());
  const bool beds = model.bed_wall_function && model.saturated_sediment();
  const Real g = model.gravity.norm();
  Vec<D> up = Vec<D>::Zero();
  up[1] = 1;
  if (g > 0) up = -model.gravity / g;
  const Real dx = model.dx;
#pragma omp parallel for schedule(dynamic, 64)
  for (Index i = 0; i < n; ++i) {
    if (p.has_bed_shear()) p.tau_b[i] = 0;
    if (rough_surface_particle(p, model, i)) {
      const Vec<D> nrm = p.wall_normal[i];
      detail::WaterSample<D> w;
      grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
        if (p.is_fluid(j) && model.is_newtonian(p.phase[j])) w.add(p, W, i, j, xij, r);
      });
      detail::surface_stress(p, w, nrm, p.wall_depth[i], model.roughness(p.group[i]), dx, i, s);
      continue;
    }
    if (!beds || !p.is_fluid(i)) continue;
    const int ph = p.phase[i];
    if (model.is_newtonian(ph)) {
      s.side[i] = -1;
      continue;
    }
    if (!model.is_sediment(ph)) continue;
    const PhaseRheology& rh = model.rheology[ph];
    const Real self = p.m[i] / p.rho[i] * W.w(0);
    Real same = self, all = self;
    bool covered = false;
    detail::WaterSample<D> w;
    Vec<D> grad_water = Vec<D>::Zero();  // gradient of the water's volume fraction at i
    grid.for_each_neighbor(p.x, i, [&](Index j, const Vec<D>& xij, Real r) {
      if (j == i || !p.is_fluid(j)) return;
      const Real Vj = p.m[j] / p.rho[j];
      const Real wj = Vj * W.w(r);
      all += wj;
      if (p.phase[j] == ph) {
        same += wj;
        const Real above = -xij.dot(up);
        const Real side = (xij - xij.dot(up) * up).norm();
        covered = covered || (above > 0 && above < Real(1.5) * dx && side < Real(0.55) * dx);
      } else if (model.is_newtonian(p.phase[j])) {
        w.add(p, W, i, j, xij, r);
        grad_water += (Vj * W.grad_factor(r)) * xij;  // grad_i W = F x_ij
      }
    });
    const bool bed = !rh.suspension || same / all >= rh.suspension_fraction;
    if (!bed) continue;
    s.side[i] = 1;
    const Real gn = grad_water.norm();
    s.normal[i] = gn > 0 ? Vec<D>(grad_water / gn) : up;
    if (pore && D == 2) {  // the columns' bed surface, its slope over +-2 dx
      const Real zl = pore->bed_surface(p.x[i][0] - 2 * dx);
      const Real zr = pore->bed_surface(p.x[i][0] + 2 * dx);
      if (std::isfinite(zl) && std::isfinite(zr)) {
        const Real slope = (zr - zl) / (4 * dx);
        Vec<D> n = Vec<D>::Zero();  // the columns' y is up, whatever the gravity's tilt
        n[0] = -slope;
        n[1] = 1;
        s.normal[i] = n / n.norm();
      }
    }
    if (!covered)
      detail::surface_stress(p, w, s.normal[i], Real(0.5) * dx, rh.bed_roughness, dx, i, s);
  }
}

/// Step 2: adds the surface forces of `s` to the water's acceleration p.a, and their reaction to
/// the bed grains'.
template <int D, class K>
void add_wall_function_force(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                             const Model<D>& model, const WallFunctionState<D>& s) {
  const Index n = p.size();
#pragma omp parallel for schedule(static)
  for (Index j = 0; j < n; ++j) {
    if (!p.is_fluid(j)) continue;
    if (!model.is_newtonian(p.phase[j])) {
      if (s.weight[j] > 0) p.a[j] -= s.force[j] / p.m[j];  // a bed's surface grain
      continue;
    }
    Vec<D> a = Vec<D>::Zero();
    bool any = false;
    grid.for_each_neighbor(p.x, j, [&](Index i, const Vec<D>&, Real r) {
      if (s.weight[i] <= 0) return;
      a += (W.w(r) / s.weight[i]) * s.force[i];
      any = true;
    });
    if (any) p.a[j] += a / p.rho[j];
  }
}

}  // namespace sph
