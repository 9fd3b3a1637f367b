#pragma once
/// The distance of every fluid particle from the nearest solid surface [m]: a wall, or the bed of
/// a sediment phase (the mixing length of terms/turbulent_viscosity.hpp). The surface is carried
/// by seed particles: the first layer of every wall (depth behind its surface below dx) and every
/// sediment particle of the bed (not suspended), each a particle radius dx/2 behind the surface it
/// carries, so d = |x_i - x_seed| - dx/2 (at least 0) for the nearest seed.
/// The nearest seed comes from an exact Euclidean feature transform on cells of size dx
/// (Felzenszwalb & Huttenlocher 2012, Theory Comput. 8:415: the lower envelope of parabolas, one
/// dimension at a time, tracking which seed cell is nearest): O(cells + particles) per update, and
/// the distance is then measured from the particle itself to the nearest of the seeds the
/// transform gives its cell and the 8 around it. The transform finds the seed cell nearest to a
/// cell's centre, not the seed nearest to a particle, so d can exceed the exact distance, by at
/// most 2.8 dx in principle; tests/unit/test_turbulence.cpp measures it on random seeds.
/// Deterministic and independent of the thread count: the seeding is serial, the passes parallel
/// over independent rows and columns.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph {

template <int D>
class WallDistance {
  static_assert(D == 2, "the distance transform is 2D");

 public:
  WallDistance() = default;
  /// Cells of size `cell` [m] over [lo, hi] (particles outside are clamped to the edge cells).
  WallDistance(const Vec<D>& lo, const Vec<D>& hi, Real cell) : lo_(lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) / cell)));
    const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    seed_.assign(cells, -1);
    f_.assign(cells, 0);
    near_.assign(cells, -1);
  }

  /// The particles that carry a solid surface (see the header comment).
  static bool is_seed(const Particles<D>& p, const Model<D>& model, Index i) noexcept {
    if (p.is_wall(i)) return !p.has_wall_velocity() || p.wall_depth[i] < model.dx;
    if (!model.is_sediment(p.phase[i])) return false;
    // A suspended grain (apparent_viscosity sets its effective pressure to 0) is not the bed.
    return !p.has_effective_pressure() || p.p_eff[i] > 0;
  }

  /// Distances of all particles [m] (walls and sediment too) into `d`.
  void update(const Particles<D>& p, const Model<D>& model, std::vector<Real>& d) {
    const Index n = p.size();
    d.resize(static_cast<std::size_t>(n));
    std::fill(seed_.begin(), seed_.end(), Index(-1));
    Index seeds = 0;
    for (Index i = 0; i < n; ++i)  // serial: the first seed of a cell in storage order
      if (is_seed(p, model, i)) {
        Index& s = seed_[cell_of(p.x[i])];
        if (s < 0) s = i;
        ++seeds;
      }
    const Real half = Real(0.5) * model.dx;
    if (seeds == 0) {
      std::fill(d.begin(), d.end(), std::numeric_limits<Real>::infinity());
      return;
    }
    columns();
    rows();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      // The nearest of the seeds the transform gives the particle's cell and its 8 neighbours.
      const int cx = cell_x(p.x[i]), cy = cell_y(p.x[i]);
      Real best = std::numeric_limits<Real>::infinity();
      for (int jy = std::max(cy - 1, 0); jy <= std::min(cy + 1, ny_ - 1); ++jy)
        for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, nx_ - 1); ++jx)
          best = std::min(best, (p.x[i] - p.x[near_[index(jx, jy)]]).squaredNorm());
      d[i] = std::max(std::sqrt(best) - half, Real(0));
    }
  }

 private:
  std::size_t index(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }
  int cell_x(const Vec<D>& x) const noexcept {
    return std::clamp(static_cast<int>(std::floor((x[0] - lo_[0]) / cell_)), 0, nx_ - 1);
  }
  int cell_y(const Vec<D>& x) const noexcept {
    return std::clamp(static_cast<int>(std::floor((x[1] - lo_[1]) / cell_)), 0, ny_ - 1);
  }
  std::size_t cell_of(const Vec<D>& x) const noexcept { return index(cell_x(x), cell_y(x)); }
  /// Pass 1, along each column: the nearest seeded cell of the column (two sweeps); f_ holds its
  /// squared distance in cells (infinite where the column has none), near_ its seed.
  void columns() {
    const Real inf = std::numeric_limits<Real>::infinity();
#pragma omp parallel for schedule(static)
    for (int ix = 0; ix < nx_; ++ix) {
      int last = -1;
      for (int iy = 0; iy < ny_; ++iy) {
        if (seed_[index(ix, iy)] >= 0) last = iy;
        const std::size_t c = index(ix, iy);
        f_[c] = last >= 0 ? Real(iy - last) * Real(iy - last) : inf;
        near_[c] = last >= 0 ? seed_[index(ix, last)] : Index(-1);
      }
      last = -1;
      for (int iy = ny_ - 1; iy >= 0; --iy) {
        if (seed_[index(ix, iy)] >= 0) last = iy;
        const std::size_t c = index(ix, iy);
        if (last < 0) continue;
        const Real f = Real(last - iy) * Real(last - iy);
        if (f < f_[c]) {
          f_[c] = f;
          near_[c] = seed_[index(ix, last)];
        }
      }
    }
  }
  /// Pass 2, along each row: the lower envelope of the parabolas (x - q)^2 + f(q) over the row's
  /// cells q with a finite f; each cell takes the seed of the parabola below it.
  void rows() {
#pragma omp parallel
    {
      std::vector<int> v(static_cast<std::size_t>(nx_));
      std::vector<Real> z(static_cast<std::size_t>(nx_) + 1);
      std::vector<Index> seed_row(static_cast<std::size_t>(nx_));
      std::vector<Real> f_row(static_cast<std::size_t>(nx_));
#pragma omp for schedule(static)
      for (int iy = 0; iy < ny_; ++iy) {
        for (int q = 0; q < nx_; ++q) {
          f_row[q] = f_[index(q, iy)];
          seed_row[q] = near_[index(q, iy)];
        }
        int k = -1;
        const Real inf = std::numeric_limits<Real>::infinity();
        for (int q = 0; q < nx_; ++q) {
          if (!(f_row[q] < inf)) continue;
          Real s = -inf;
          while (k >= 0) {
            const int r = v[k];
            s = ((f_row[q] + Real(q) * q) - (f_row[r] + Real(r) * r)) / (2 * Real(q - r));
            if (s > z[k]) break;
            --k;
          }
          ++k;
          v[k] = q;
          z[k] = k == 0 ? -inf : s;
          z[k + 1] = inf;
        }
        if (k < 0) continue;  // no seed anywhere in this row's columns: cannot happen with seeds
        int j = 0;
        for (int q = 0; q < nx_; ++q) {
          while (z[j + 1] < Real(q)) ++j;
          near_[index(q, iy)] = seed_row[v[j]];
        }
      }
    }
  }

  Vec<D> lo_ = Vec<D>::Zero();
  Real cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<Index> seed_;  ///< per cell: a seed particle in it, or -1
  std::vector<Real> f_;      ///< per cell: squared distance to the column's nearest seed [cells^2]
  std::vector<Index> near_;  ///< per cell: the nearest seed particle
};

}  // namespace sph
