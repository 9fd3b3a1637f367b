#pragma once
/// The main pair pass: density rate (seed eq. 5, in its multi-phase form) with optional density
/// diffusion, and acceleration (seed eq. 6 with the total stress sigma = -p I + tau) with optional
/// Monaghan artificial viscosity or the Morris et al. (1997) laminar operator. Gather into row i:
/// no atomics, so the result does not depend on the thread count. Each term is a named inline
/// function in its own header, with its citation and unit test (tests/unit/test_pair_terms.cpp):
/// pressure_force, artificial_viscosity, strain_rate_stress, morris_viscosity (with
/// pair_viscosity, viscous_stress.hpp), wall_ghost, density_diffusion, gravity; this pass fuses
/// them over one neighbour batch.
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
#include <omp.h>

#include <array>
#include <sph/boundary/dummy_particles.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/model/model.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/terms/artificial_viscosity.hpp>
#include <sph/terms/density_diffusion.hpp>
#include <sph/terms/gravity.hpp>
#include <sph/terms/morris_viscosity.hpp>
#include <sph/terms/pressure_force.hpp>
#include <sph/terms/strain_rate_stress.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <sph/terms/wall_ghost.hpp>
#include <utility>
#include <vector>

namespace sph {

/// ApparentViscosity: read the per-particle viscosity p.eta (scenes with a non-Newtonian phase)
/// instead of the phase constants; a water-only scene compiles the loop without it.
/// EvolvingH: pairs use the kernel at h_ij = (h_i + h_j) / 2 from p.h.
/// General: the strain-rate stress, Monaghan's artificial viscosity and more than max_phase_table
/// phases are possible (runtime checks in the pair loop); without it (pair_pass_is_general false)
/// the loop is compiled without them, which lets the compiler vectorise it.
///
/// The neighbours come in compacted batches (CellGrid::for_each_neighbor_batch), their state
/// from one packed PairRecord each (filled at the start of the pass), and the pair body has no
/// data-dependent branch: walls, phases and the optional terms enter through blends
/// and factors that are 0 or 1, so the loop vectorises (docs/performance.md). The viscous
/// pair coefficient is pair_viscosity(mu_i, mu_j) (terms/viscous_stress.hpp), from a table for the
/// phase constants.
inline constexpr int max_phase_table = 8;

/// The sum of the four lane sums, pairwise in a fixed order.
inline SPH_INLINE Real lane_sum(const Real (&s)[4]) noexcept {
  return (s[0] + s[1]) + (s[2] + s[3]);
}

/// The state of a neighbour j that the pair pass reads, packed into one cache line per particle
/// (PairWorkspace): its velocity, the velocity its viscous term sees (v_j for a fluid neighbour,
/// the ghost velocity for a wall, wall_ghost.hpp), density, pressure, mass, and its phase as a
/// number (-1 for a wall). One record read per neighbour instead of ten scalar arrays.
struct alignas(64) PairRecord {
  Real v[2];
  Real u[2];
  Real rho, p, m;
  Real phase;
};
static_assert(sizeof(PairRecord) == 64);

/// What a scene with a non-Newtonian phase adds per neighbour: its apparent viscosity [Pa s],
/// whether its phase is integrated implicitly (0 or 1; 0 for a wall, which takes i's), and its
/// side of an interface whose pair viscosity the wall function replaces (+1 a bed grain, -1
/// water, 0 otherwise; terms/wall_function.hpp): a pair of opposite sides has none.
struct PairViscosityRecord {
  Real eta, implicit, side;
};

/// The pair pass's per-particle records, kept between calls so that a step does not allocate,
/// and each thread's share of the pass's work (work_range).
struct PairWorkspace {
  std::vector<PairRecord> records;
  std::vector<PairViscosityRecord> viscosity;
  std::vector<double> work;  ///< per thread: the work in its contiguous n / threads block
};

/// The contiguous range [first, last) of rows that thread t of nt computes so that every thread
/// gets the same work (1 + list candidates per computed row), given each thread's work in its
/// block of n / nt rows (`block_work`, all threads'). A row's cost is its own, so any split
/// gives the same results; equal work, not equal rows, lets both threads reach the barrier
/// together (a block with more free surface or more walls has less).
template <class Work>
std::pair<Index, Index> work_range(Index n, int t, int nt, const double* block_work,
                                   const Work& row_work) {
  double total = 0;
  for (int k = 0; k < nt; ++k) total += block_work[k];
  const auto boundary = [&](int u) -> Index {  // the first row of thread u
    if (u <= 0) return 0;
    if (u >= nt) return n;
    const double target = total * u / nt;
    double before = 0;
    int k = 0;
    while (k < nt - 1 && before + block_work[k] < target) before += block_work[k++];
    Index i = n * k / nt;
    const Index end = n * (k + 1) / nt;
    while (i < end && before < target) before += row_work(i++);
    return i;
  };
  return {boundary(t), boundary(t + 1)};
}

/// Whether a scene needs the General pair pass.
template <int D>
bool pair_pass_is_general(const Model<D>& model, bool has_stress) noexcept {
  const bool stress = model.viscosity == ViscosityOperator::strain_rate && has_stress;
  return stress || model.alpha_av > 0 || static_cast<int>(model.mu.size()) > max_phase_table;
}

template <bool ApparentViscosity = false, bool EvolvingH = false, bool General = true, int D,
          class K>
void continuity_and_momentum(const CellGrid<D>& grid, Particles<D>& p, const K& W,
                             const Model<D>& model, Real mu_carry = 0,
                             PairWorkspace* workspace = nullptr, const Real* side = nullptr) {
  static_assert(D == 2, "the pair pass is 2D");
  const Index n = p.size();
  const Real eta2 = model.eta2();
  const bool stress =
      General && model.viscosity == ViscosityOperator::strain_rate && p.has_stress();
  const Real morris = model.viscosity == ViscosityOperator::morris && model.viscous() ? 1 : 0;
  const bool dbc = model.boundary == BoundaryMethod::dynamic;
  const Real diffuse = model.diffusion != DensityDiffusion::none && model.delta > 0 ? 1 : 0;
  const Real hydro = model.diffusion == DensityDiffusion::fourtakas ? 1 : 0;
  const Real alpha = General ? model.alpha_av : 0;
  const Real h = model.h;
  const Real inv_2h = Real(0.5) / h;
  const Real gx = model.gravity[0], gy = model.gravity[1];
  const bool ghost_velocity = p.has_wall_velocity();
  const Vec<D>* const v = p.v.data();
  const Vec<D>* const vw = ghost_velocity ? p.vw.data() : p.v.data();
  const Real* const rho = p.rho.data();
  const Real* const pr = p.p.data();
  const Real* const m = p.m.data();
  const Real* const eta = ApparentViscosity ? p.eta.data() : nullptr;
  const Real* const hs = EvolvingH ? p.h.data() : nullptr;
  const std::int32_t* const phase = p.phase.data();
  const Kind* const kind = p.kind.data();
  const Tait* const eos = model.eos.data();
  const Real* const mu = model.mu.data();
  // Pair viscosities of the phase constants, mu_tab[a * nph + b] (scenes have few phases).
  const int nph = static_cast<int>(model.mu.size());
  const bool table = !ApparentViscosity && (!General || nph <= max_phase_table);
  std::array<Real, max_phase_table * max_phase_table> mu_tab{};
  // Pairs of two implicitly integrated particles, or of one and a wall, keep only the part
  // min(mu_ij, mu_carry) of their pair viscosity here (mu_carry: what the step can carry
  // explicitly, 0 with viscous_integration = "implicit"); the rest is the implicit solve's
  // (terms/implicit_viscosity.hpp). imp_i imp_j is 1 for such a pair (a wall neighbour takes i's
  // phase), 0 for every other.
  const bool implicit = model.implicit();
  const Real* const imp = implicit ? model.implicit_viscous.data() : nullptr;
  const auto explicit_part = [&](Real mu_ij, Real imp_ij) SPH_INLINE {
    return mu_ij - imp_ij * std::max(mu_ij - mu_carry, Real(0));
  };
  std::array<Real, max_phase_table> mu_wall{};  // a wall neighbour's pair viscosity: 2 mu_i
  if (table)
    for (int a = 0; a < nph; ++a) {
      const Real mu_w = wall_pair_viscosity(mu[a]);
      mu_wall[a] = implicit ? explicit_part(mu_w, imp[a]) : mu_w;
      for (int c = 0; c < nph; ++c) {
        const Real mu_ac = pair_viscosity(mu[a], mu[c]);
        mu_tab[a * nph + c] = implicit ? explicit_part(mu_ac, imp[a] * imp[c]) : mu_ac;
      }
    }
  PairWorkspace local;
  PairWorkspace& ws = workspace ? *workspace : local;
  const auto un = static_cast<std::size_t>(n);
  if (ws.records.size() < un) ws.records.resize(un);
  if (ApparentViscosity && ws.viscosity.size() < un) ws.viscosity.resize(un);
  PairRecord* const rec = ws.records.data();
  PairViscosityRecord* const vrec = ApparentViscosity ? ws.viscosity.data() : nullptr;
  const bool rough = model.rough_walls();
  const int max_threads = omp_get_max_threads();
  if (ws.work.size() < static_cast<std::size_t>(max_threads))
    ws.work.resize(static_cast<std::size_t>(max_threads));
  double* const block_work = ws.work.data();
  const auto row_work = [&](Index i) SPH_INLINE {
    const bool computed = kind[i] == Kind::fluid || dbc;
    return computed ? 1 + static_cast<double>(grid.list_candidates(i)) : 0.0;
  };
  // Each thread packs the records of its contiguous block of n / threads rows (as the list
  // gather, the EOS and the integrator split the rows) and then computes a contiguous range of
  // equal work that mostly overlaps that block: a thread reads the list entries, records and
  // state it wrote itself, from its own core's cache. Dynamic chunks (before 2026-12-23)
  // scattered them over both cores: up to 1.24x slower on 2 threads, depending on the host's
  // state (docs/performance.md, "Issue 15, third step").
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    double my_work = 0;
    for (Index j = n * t / nt, end = n * (t + 1) / nt; j < end; ++j) {
      const bool fluid_j = kind[j] != Kind::wall;
      const Real fj = fluid_j ? Real(1) : Real(0);
      PairRecord& r = rec[j];
      r.v[0] = v[j][0];
      r.v[1] = v[j][1];
      r.u[0] = viscous_neighbor_velocity(fj, v[j][0], vw[j][0]);
      r.u[1] = viscous_neighbor_velocity(fj, v[j][1], vw[j][1]);
      r.rho = rho[j];
      r.p = pr[j];
      r.m = m[j];
      // A wall's tag: -1, or -2 for a rough wall, whose pair viscosity the wall function replaces.
      r.phase = fluid_j ? static_cast<Real>(phase[j])
                        : (rough && model.roughness(p.group[j]) > 0 ? Real(-2) : Real(-1));
      if constexpr (ApparentViscosity)
        vrec[j] = {eta[j], implicit && fluid_j ? imp[phase[j]] : Real(0), side ? side[j] : 0};
      my_work += row_work(j);
    }
    block_work[t] = my_work;
#pragma omp barrier
    const auto [first, last] = work_range(n, t, nt, block_work, row_work);
    NeighborBatch<D> b;
    for (Index i = first; i < last; ++i) {
      const bool fluid_i = kind[i] == Kind::fluid;
      if (!fluid_i && !dbc) continue;  // dummy walls get their state from dummy_wall_state
      const Real vix = v[i][0], viy = v[i][1];
      const Real rhoi = rho[i], inv_rhoi = 1 / rhoi;
      const Real pi = pr[i];
      const int phi = phase[i];
      const Tait& eos_i = eos[phi];
      const Real dcoef = diffuse * density_diffusion_coefficient(model.delta, h, eos_i.c0);
      const Real hyd = hydro / (eos_i.c0 * eos_i.c0);
      const Real mui = ApparentViscosity ? eta[i] : mu[phi];
      const Real imp_i = implicit ? imp[phi] : Real(0);
      const Real side_i = ApparentViscosity && side ? side[i] : Real(0);
      const Real hi = EvolvingH ? hs[i] : h;
      const Real av = alpha * h;
      const int row = phi * nph;    // i's row of the phase table
      Real drho_v = 0, drho_d = 0;  // velocity-divergence and diffusion parts
      Real ax = 0, ay = 0;
      const auto grad_factor = [&](Index j, Real r) SPH_INLINE {
        return EvolvingH ? scaled_grad_factor(W, r, (hi + hs[j]) * inv_2h) : W.grad_factor(r);
      };
      grid.for_each_neighbor_batch(
          p.x, i, b,
          [&](const NeighborBatch<D>& nb, int count) SPH_INLINE {
            if (!fluid_i) {  // a dynamic wall only needs its density rate
              for (int k = 0; k < count; ++k) {
                const Index j = nb.j[k];
                const Real F = grad_factor(j, std::sqrt(nb.r2[k]));
                const PairRecord& rj = rec[j];
                const Real vdx = (vix - rj.v[0]) * nb.dx[0][k] + (viy - rj.v[1]) * nb.dx[1][k];
                drho_v += rj.m / rj.rho * F * vdx;
              }
              return;
            }
            // Sums per lane, in blocks of L over the padded batch (a padding entry is i itself
            // at x_ij = 0 and adds exactly 0 to every sum): the lane loop vectorises, which an
            // `omp simd reduction` over this mix of int and double loads does not in GCC 12.
            constexpr int L = NeighborBatch<D>::lanes;
            static_assert(L == 4, "lane_sum adds four lanes");
            Real sv[L] = {}, sd[L] = {}, sx[L] = {}, sy[L] = {};
            const int padded = NeighborBatch<D>::padded(count);
            for (int k0 = 0; k0 < padded; k0 += L)
#pragma omp simd
              for (int l = 0; l < L; ++l) {
                const int k = k0 + l;
                const Index j = nb.j[k];
                const PairRecord& rj = rec[j];
                const Real r2 = nb.r2[k], r = std::sqrt(r2);
                const Real dx = nb.dx[0][k], dy = nb.dx[1][k];
                const Real F = grad_factor(j, r);
                const Real rhoj = rj.rho, rbar = Real(0.5) * (rhoi + rhoj);
                // One division gives 1 / rho_j, 1 / (r^2 + eta^2) and 1 / rho_ij.
                const Real den = r2 + eta2, inv = 1 / (rhoj * den * rbar);
                const Real inv_rhoj = inv * den * rbar, inv_den = inv * rhoj * rbar;
                const Real inv_rbar = inv * rhoj * den;
                const Real mj = rj.m, Vj = mj * inv_rhoj;
                const Real vjx = rj.v[0], vjy = rj.v[1];
                const Real vdx = (vix - vjx) * dx + (viy - vjy) * dy;
                sv[l] += Vj * F * vdx;
                // Blends by fj in {0, 1} (exact), never conditional loads, which the compiler would
                // sink into a branch and then not vectorise; a wall neighbour (phase -1) reads the
                // phase table with i's own phase.
                const Real tag = rj.phase;
                const bool fluid_j = tag >= 0;
                const Real fj = fluid_j ? Real(1) : Real(0);
                const int phj = fluid_j ? static_cast<int>(tag) : phi;
                const Real mrr = mj * inv_rhoi * inv_rhoj;
                const Real reg = r2 * inv_den;
                // Pressure: -(p_i + p_j) grad W; Monaghan's artificial viscosity, approaching
                // pairs.
                Real coef = pressure_pair_coefficient(pi, rj.p);
                if (General && alpha > 0) {
                  const Real cbar = Real(0.5) * (eos_i.c0 + eos[phj].c0);
                  coef += artificial_viscosity_coefficient(av, cbar, vdx, inv_den, rhoi, rhoj,
                                                           inv_rbar);
                }
                // Viscous stress (strain-rate operator): (tau_i + tau_j) . x_ij.
                Real tx = 0, ty = 0;
                if (General && stress) {
                  const PairTraction t = strain_rate_stress_pair(p.tau[i], p.tau[j], dx, dy);
                  tx = t.x;
                  ty = t.y;
                }
                // Morris: mu_ij (x_ij . grad W) / (rho_i rho_j (r^2 + eta^2)) u_ij.
                Real mu_pair;
                if (table) {
                  mu_pair = fj * mu_tab[row + phj] + (1 - fj) * mu_wall[phi];
                } else if (ApparentViscosity) {
                  // Branch-free: explicit_part(mu, 0) is mu exactly.
                  const PairViscosityRecord& vj = vrec[j];
                  mu_pair = pair_viscosity(mui, fj * vj.eta + (1 - fj) * mui);
                  mu_pair = explicit_part(mu_pair, imp_i * (fj * vj.implicit + (1 - fj) * imp_i));
                  mu_pair *= side_i * vj.side < 0 ? Real(0) : Real(1);
                } else {
                  mu_pair = pair_viscosity(mui, fj * mu[phj] + (1 - fj) * mui);
                  if (implicit) mu_pair = explicit_part(mu_pair, imp[phi] * imp[phj]);
                }
                // A rough wall (tag -2) has no pair viscosity: the wall function's stress instead.
                mu_pair *= tag > Real(-1.5) ? Real(1) : Real(0);
                const Real vis = morris * morris_pair_factor(mrr, mu_pair, F, reg);
                const Real ujx = rj.u[0], ujy = rj.u[1];
                // One add per lane sum and pair: the loop's only carried dependences.
                const Real mF = mrr * F;
                sx[l] += mF * (coef * dx + tx) + vis * (vix - ujx);
                sy[l] += mF * (coef * dy + ty) + vis * (viy - ujy);
                // Density diffusion within one fluid phase, less its hydrostatic part (Fourtakas):
                // rho^H_i - rho^H_j = rho_ij g . x_ij / c^2(rho_ij), c^2 = c0^2 (rho_ij / rho0)^6.
                const Real drho = density_diffusion_difference(rhoi, rhoj, rbar, inv_rbar,
                                                               eos_i.rho0, hyd, gx, gy, dx, dy);
                const Real same = tag == static_cast<Real>(phi) ? Real(1) : Real(0);
                sd[l] += same * Vj * drho * F * reg;
              }
            drho_v += lane_sum(sv);
            drho_d += dcoef * lane_sum(sd);
            ax += lane_sum(sx);
            ay += lane_sum(sy);
          },
          reinterpret_cast<const char*>(rec), sizeof(PairRecord));
      p.drho[i] = rhoi * drho_v + drho_d;
      if (fluid_i) {
        p.a[i][0] = with_gravity(ax, gx);
        p.a[i][1] = with_gravity(ay, gy);
      } else {
        p.a[i] = Vec<D>::Zero();
      }
    }
  }
}

}  // namespace sph
