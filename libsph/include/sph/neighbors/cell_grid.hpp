#pragma once
/// Uniform cell grid with cells of one kernel support (3^D stencil) or of support / k ((2k+1)^D
/// stencil, fewer candidates per particle). update() bins the particles, re-orders them (every
/// registered field, through the FieldRegistry) along the Morton curve of their cells with a
/// stable counting sort, and records each cell's contiguous particle range. bin() alone leaves the
/// storage order as it is and reaches a cell's particles through the sorted index list: the same
/// neighbours (within a cell in the storage order of the last sort), so a re-sort every few steps
/// changes results at round-off level only.
/// for_each_neighbor is the only way physics sees neighbours. Optional periodicity in x.
///
/// With a skin (> 0) the grid also keeps a Verlet list: for every particle the candidates within
/// support + skin, gathered once from the cells (cells sized for support + skin) and reused,
/// filtered at the support with the current positions, until a particle has moved more than
/// skin / 2 since the list was built or the particle set has changed (list_valid). Any pair
/// closer than the support now was closer than support + skin then, so the neighbour sets are
/// exact. The list's validity is particle state (Particles::x_list, list_slot: persistent and
/// checkpointed), so a restart rebuilds the same list (restore_list).
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sph/core/types.hpp>
#include <sph/neighbors/morton.hpp>
#include <sph/particles/particles.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

/// The neighbours of one particle, gathered branch-free and compacted: for the k < n filled
/// entries, j[k] is the neighbour, dx[d][k] the components of x_ij = x_i - x_j and r2[k] =
/// |x_ij|^2 < support^2. Fixed capacity: a particle with more neighbours is handed over in
/// several batches, so the pair loops never allocate. The entries from n up to the next multiple
/// of `lanes` hold i itself with x_ij = 0 and r2 = 0, so a pair loop may run in blocks of `lanes`
/// (padded(n) entries) when such a pair adds exactly nothing to its sums.
template <int D>
struct NeighborBatch {
  static constexpr int capacity = 128;
  static constexpr int lanes = 4;
  static_assert(capacity % lanes == 0);
  static constexpr int padded(int n) noexcept { return (n + lanes - 1) / lanes * lanes; }
  alignas(64) Real dx[D][capacity];
  alignas(64) Real r2[capacity];
  alignas(64) Index j[capacity];
};

template <int D>
class CellGrid {
 public:
  /// Cells of support / cells_per_support (a (2 cells_per_support + 1)^D stencil) cover [lo, hi];
  /// particles outside are binned into the edge cells (still correct, slower).
  /// skin [m] > 0 keeps a Verlet list of the candidates within support + skin (see above); in a
  /// periodic x too narrow for its cells the skin shrinks to fit (skin() says what it is).
  CellGrid(const Vec<D>& lo, const Vec<D>& hi, Real support, bool periodic_x = false,
           int cells_per_support = 1, Real skin = 0)
      : lo_(lo),
        support_(support),
        support2_(support * support),
        skin_(skin),
        list_radius2_((support + skin) * (support + skin)),
        periodic_(periodic_x),
        reach_(cells_per_support) {
    if (!(support > 0)) throw std::invalid_argument("CellGrid: support radius must be > 0");
    if (cells_per_support < 1 || cells_per_support > 3)
      throw std::invalid_argument("CellGrid: cells_per_support must be 1, 2 or 3");
    if (!(skin >= 0)) throw std::invalid_argument("CellGrid: skin must be >= 0");
    // A periodic x must hold 2k + 1 cells of (support + skin) / k: a narrower one gets the
    // largest skin that fits (none below 1% of the support).
    if (periodic_x) {
      const int k = cells_per_support;
      const Real fit = (hi[0] - lo[0]) / (2 * k + 1) * k * (1 - 1e-9) - support;
      if (skin > fit) {
        skin_ = fit > Real(0.01) * support ? fit : 0;
        list_radius2_ = (support + skin_) * (support + skin_);
      }
    }
    const Real cell = (support + skin_) / cells_per_support;
    Index total = 1;
    for (int d = 0; d < D; ++d) {
      const Real len = hi[d] - lo[d];
      if (!(len > 0)) throw std::invalid_argument("CellGrid: empty box");
      // A periodic direction must be tiled exactly: cells a little wider than the support.
      const bool wraps = d == 0 && periodic_;
      n_[d] = std::max(1, static_cast<int>(wraps ? std::floor(len / cell) : std::ceil(len / cell)));
      cs_[d] = (d == 0 && periodic_) ? len / n_[d] : cell;
      inv_cs_[d] = 1 / cs_[d];
      total *= n_[d];
    }
    if (periodic_ && n_[0] < 2 * reach_ + 1)
      throw std::invalid_argument("CellGrid: a periodic direction needs at least " +
                                  std::to_string(2 * reach_ + 1) + " cells");
    period_ = hi[0] - lo[0];
    // Rank of every cell along the Morton curve.
    std::vector<std::uint64_t> key(total);
    for (Index c = 0; c < total; ++c) key[c] = morton_key<D>(coords(c));
    std::vector<Index> by_key(total);
    std::iota(by_key.begin(), by_key.end(), 0);
    std::sort(by_key.begin(), by_key.end(), [&](Index a, Index b) { return key[a] < key[b]; });
    rank_.resize(total);
    for (Index r = 0; r < total; ++r) rank_[by_key[r]] = r;
    start_.assign(total + 1, 0);
  }

  /// Bins, Morton-sorts (permuting every registered field of p) and builds the cell ranges
  /// [and the Verlet list].
  void update(Particles<D>& p) {
    bin(p.x);
    reorder(p);
    if (uses_list()) build_list(p);
  }

  /// Whether this grid keeps a Verlet list (skin > 0).
  bool uses_list() const noexcept { return skin_ > 0; }
  Real skin() const noexcept { return skin_; }

  /// Whether the Verlet list still holds every neighbour of p: the same particles in the same
  /// storage order as at its build (list_slot[k] == k, the count unchanged) and none moved by
  /// skin / 2 or more since (a NaN position counts as moved).
  bool list_valid(const Particles<D>& p) const {
    if (!uses_list() || !list_built_ || p.size() != list_n_ || !p.has_neighbor_list()) return false;
    const Index n = p.size();
    const Real limit2 = Real(0.25) * skin_ * skin_;
    int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad)
    for (Index k = 0; k < n; ++k) {
      const Real d2 = (p.x[k] - p.x_list[k]).squaredNorm();
      bad |= static_cast<int>(p.list_slot[k] != k) | static_cast<int>(!(d2 < limit2));
    }
    return bad == 0;
  }

  /// Makes the Verlet list valid for p: when it is not, bins, re-sorts when `sort` (permuting
  /// every registered field) and rebuilds it. Returns whether it rebuilt.
  bool refresh_list(Particles<D>& p, bool sort) {
    if (list_valid(p)) return false;
    bin(p.x);
    if (sort) reorder(p);
    build_list(p);
    return true;
  }

  /// Builds the Verlet list of p.x from the cells of the last bin() (or update()) of p.x, and
  /// records its reference state in p (x_list = x, list_slot[k] = k).
  void build_list(Particles<D>& p) {
    if (!p.has_neighbor_list())
      throw std::logic_error("CellGrid::build_list: the particles have no neighbour-list fields");
    gather_list(p.x);
    p.x_list = p.x;
    p.list_slot.resize(static_cast<std::size_t>(p.size()));
    std::iota(p.list_slot.begin(), p.list_slot.end(), Index(0));
  }

  /// Restart: the list of the restored reference state. If every particle is where the list of
  /// the saved run was built for (list_slot[k] == k), the same list is gathered again from its
  /// reference positions x_list; otherwise the saved run would have rebuilt it at its next
  /// refresh, and so will this one.
  void restore_list(const Particles<D>& p) {
    list_built_ = false;
    if (!uses_list() || !p.has_neighbor_list() || p.size() == 0) return;
    for (Index k = 0; k < p.size(); ++k)
      if (p.list_slot[k] != k) return;
    bin(p.x_list);
    gather_list(p.x_list);
  }

  /// Candidates of particle i in the Verlet list, 0 without one (a measure of i's pair work).
  Index list_candidates(Index i) const noexcept { return list_built_ ? list_count_[i] : 0; }

  /// Entries of the Verlet list (candidates within support + skin), 0 without one.
  std::size_t list_entries() const noexcept {
    if (!list_built_) return 0;
    std::size_t e = 0;
    for (int t = 0; t < list_threads_; ++t) e += part_[static_cast<std::size_t>(t)].used;
    return e;
  }

  /// Whether the storage order is the cell order of the last bin() (reorder() since).
  bool sorted() const noexcept { return sorted_; }

  /// Bins the positions and computes the Morton order and the cell ranges of the sorted state.
  void bin(const std::vector<Vec<D>>& x) {
    const Index n = static_cast<Index>(x.size());
    cell_.resize(n);
    key_.resize(n);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      cell_[i] = cell_of(x[i]);
      key_[i] = rank_[cell_[i]];
    }
    // Stable counting sort by Morton rank: deterministic, independent of the thread count.
    std::fill(start_.begin(), start_.end(), 0);
    for (Index i = 0; i < n; ++i) ++start_[key_[i] + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (Index i = 0; i < n; ++i) order_[fill_[key_[i]]++] = i;
    sorted_ = false;
    list_built_ = false;  // until build_list() gathers it from these cells
  }

  /// Applies the order computed by bin() to every registered field of p.
  void reorder(Particles<D>& p) {
    const Index n = p.size();
    p.permute(order_);
    sorted_cell_.resize(n);
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < n; ++k) sorted_cell_[k] = cell_[order_[k]];
    cell_.swap(sorted_cell_);
    sorted_ = true;
    list_built_ = false;  // its indices are of the old order
  }

  /// Calls f(j, x_ij, r) for every j != i with r = |x_i - x_j| < support (x_ij = x_i - x_j,
  /// minimum image across a periodic x boundary). Neighbour order is deterministic.
  template <class F>
  SPH_INLINE void for_each_neighbor(const std::vector<Vec<D>>& x, Index i, F&& f) const {
    if (list_built_) {
      const Index* const J = list_first_[i];
      const Real* const S = periodic_ ? list_shift_first_[i] : nullptr;
      for (Index k = 0, end = list_count_[i]; k < end; ++k) {
        const Index j = J[k];
        Vec<D> xij = x[i] - x[j];
        if (periodic_) xij[0] += S[k];
        const Real r2 = xij.squaredNorm();
        if (r2 < support2_) f(j, xij, std::sqrt(r2));
      }
      return;
    }
    for_each_stencil_cell(i, [&](Index first, Index end, Real shift) SPH_INLINE {
      // x_i - (x_j - shift): the shift is applied once per cell, never as a partial write of
      // x_ij inside the loop (that stalls store forwarding on every candidate).
      Vec<D> xs = x[i];
      xs[0] += shift;
      for (Index k = first; k < end; ++k) {
        const Index j = sorted_ ? k : order_[k];
        const Vec<D> xij = xs - x[j];
        const Real r2 = xij.squaredNorm();
        if (r2 < support2_ && j != i) f(j, xij, std::sqrt(r2));
      }
    });
  }

  /// How far ahead in the Verlet list the gather prefetches (entries: about half a particle's).
  static constexpr Index kPrefetchAhead = 16;
  /// Gathers the neighbours of i (as for_each_neighbor, same order) into batch b and calls
  /// f(b, n) for each full batch and once for the rest (n > 0). The candidate loop has no
  /// data-dependent branch: every candidate is written, and the fill count advances only for a
  /// neighbour, so the physics loop that follows runs over neighbours only. From the Verlet
  /// list it prefetches the position of the entry kPrefetchAhead on (into the next particle's
  /// entries; the list is padded after each block) and, given `prefetch_base`, that entry's
  /// record at prefetch_base + j * prefetch_stride (the caller's per-particle array): 7% more
  /// particle-evaluations/s at 2 x 10^6 particles, 0-3% fewer at 2 x 10^4 (docs/performance.md).
  template <class F>
  SPH_INLINE void for_each_neighbor_batch(const std::vector<Vec<D>>& x, Index i,
                                          NeighborBatch<D>& b, F&& f,
                                          const char* prefetch_base = nullptr,
                                          std::size_t prefetch_stride = 0) const {
    static_assert(D == 2, "the batched gather is 2D");
    int n = 0;
    if (list_built_) {  // the Verlet list: its entries filtered at the support
      const auto from_list = [&]<bool Periodic>() SPH_INLINE {
        const Real x0 = x[i][0], x1 = x[i][1];
        const Index* const J = list_first_[i];
        const Real* const S = Periodic ? list_shift_first_[i] : nullptr;
        const Index end = list_count_[i];
        for (Index k = 0; k < end;) {
          const Index stop = std::min<Index>(end, k + (NeighborBatch<D>::capacity - n));
          for (; k < stop; ++k) {
            {  // the entry kPrefetchAhead on (the next particle's past the end; padded)
              const Index jn = J[k + kPrefetchAhead];
              __builtin_prefetch(x.data() + jn);
              if (prefetch_base) __builtin_prefetch(prefetch_base + jn * prefetch_stride);
            }
            const Index j = J[k];
            const Real d0 = (Periodic ? x0 + S[k] : x0) - x[j][0], d1 = x1 - x[j][1];
            const Real r2 = d0 * d0 + d1 * d1;
            b.dx[0][n] = d0;
            b.dx[1][n] = d1;
            b.r2[n] = r2;
            b.j[n] = j;
            n += static_cast<int>(r2 < support2_);
          }
          if (n == NeighborBatch<D>::capacity) {
            f(b, n);
            n = 0;
          }
        }
      };
      if (periodic_)
        from_list.template operator()<true>();
      else
        from_list.template operator()<false>();
      finish_batch(i, b, n, f);
      return;
    }
    // One candidate loop for the sorted storage (j = k) and one through the index list.
    const auto gather = [&]<bool Sorted>(Index first, Index end, Real shift) SPH_INLINE {
      const Real x0 = x[i][0] + shift, x1 = x[i][1];
      for (Index k = first; k < end;) {
        const Index stop = std::min<Index>(end, k + (NeighborBatch<D>::capacity - n));
        for (; k < stop; ++k) {
          const Index j = Sorted ? k : order_[k];
          const Real d0 = x0 - x[j][0], d1 = x1 - x[j][1];
          const Real r2 = d0 * d0 + d1 * d1;
          b.dx[0][n] = d0;
          b.dx[1][n] = d1;
          b.r2[n] = r2;
          b.j[n] = j;
          n += static_cast<int>(r2 < support2_) & static_cast<int>(j != i);
        }
        if (n == NeighborBatch<D>::capacity) {
          f(b, n);
          n = 0;
        }
      }
    };
    for_each_stencil_cell(i, [&](Index first, Index end, Real shift) SPH_INLINE {
      if (sorted_)
        gather.template operator()<true>(first, end, shift);
      else
        gather.template operator()<false>(first, end, shift);
    });
    finish_batch(i, b, n, f);
  }

  Index cell_count() const noexcept { return static_cast<Index>(rank_.size()); }
  Real cell_size(int d) const noexcept { return cs_[d]; }
  Real support() const noexcept { return support_; }
  int cells_per_support() const noexcept { return reach_; }
  bool periodic_x() const noexcept { return periodic_; }
  Real period_x() const noexcept { return period_; }
  /// Linear index of the cell particle i was binned into at the last update().
  Index cell_of_particle(Index i) const noexcept { return cell_[i]; }

 private:
  static_assert(D == 2 || D == 3, "CellGrid supports 2D and 3D");

  /// Hands over the last, partly filled batch padded with i itself at x_ij = 0.
  template <class F>
  SPH_INLINE static void finish_batch(Index i, NeighborBatch<D>& b, int n, F&& f) {
    if (n == 0) return;
    for (int k = n; k < NeighborBatch<D>::padded(n); ++k) {
      for (int d = 0; d < D; ++d) b.dx[d][k] = 0;
      b.r2[k] = 0;
      b.j[k] = i;
    }
    f(b, n);
  }

  /// Calls f(j, shift, inside) for every candidate j of i's stencil in the cells of the last
  /// bin(), inside = j != i and |pos_i - pos_j| (minimum image) < support + skin.
  template <class F>
  SPH_INLINE void for_each_list_candidate(const std::vector<Vec<D>>& pos, Index i, F&& f) const {
    for_each_stencil_cell(i, [&](Index first, Index end, Real shift) SPH_INLINE {
      Vec<D> xs = pos[i];
      xs[0] += shift;
      for (Index k = first; k < end; ++k) {
        const Index j = sorted_ ? k : order_[k];
        f(j, shift, ((xs - pos[j]).squaredNorm() < list_radius2_) & (j != i));
      }
    });
  }

  /// The Verlet list of the positions `pos` binned last: for each particle, in the stencil's
  /// order, every j != i closer than support + skin (minimum image, shift per entry). One pass:
  /// each thread gathers a fixed block of particles into its own buffer (branch-free, as
  /// for_each_neighbor_batch), which holds that block's entries; each particle's entries, and
  /// their order, do not depend on the thread count. The buffers are sized from a sample at
  /// the first gather, grow by a quarter when full and are reused from build to build.
  void gather_list(const std::vector<Vec<D>>& pos) {
    const Index n = static_cast<Index>(pos.size());
    list_first_.resize(static_cast<std::size_t>(n));
    list_shift_first_.assign(periodic_ ? static_cast<std::size_t>(n) : 0, nullptr);
    list_count_.resize(static_cast<std::size_t>(n));
    int threads = 1;
#pragma omp parallel
    {
#pragma omp single
      {
        threads = omp_get_num_threads();
        if (static_cast<int>(part_.size()) < threads)
          part_.resize(static_cast<std::size_t>(threads));
      }
      const int t = omp_get_thread_num();
      const Index lo = static_cast<Index>(std::int64_t(n) * t / threads);
      const Index hi = static_cast<Index>(std::int64_t(n) * (t + 1) / threads);
      Part& part = part_[static_cast<std::size_t>(t)];
      // A buffer too small for the block (the first gather) is sized once from a sample of its
      // particles, plus a tenth, instead of growing (and copying) many times.
      std::size_t sampled = 0, samples = 0;
      for (Index i = lo; i < hi && part.j.empty(); i += 64, ++samples)
        for_each_list_candidate(pos, i, [&](Index, Real, bool in) SPH_INLINE { sampled += in; });
      if (samples > 0)
        part.grow(
            static_cast<std::size_t>(1.1 * double(sampled) / double(samples) * double(hi - lo)) +
                64,
            periodic_);
      std::size_t len = 0;
      for (Index i = lo; i < hi; ++i) {
        const std::size_t before = len;
        // Every candidate is written, the length advances only for one inside the radius.
        for_each_list_candidate(pos, i, [&](Index j, Real shift, bool in) SPH_INLINE {
          if (len == part.j.size()) part.grow(len + len / 4 + 64, periodic_);
          part.j[len] = j;
          if (periodic_) part.shift[len] = shift;
          len += static_cast<std::size_t>(in);
        });
        list_count_[i] = static_cast<Index>(len - before);
      }
      part.used = len;
      // kPrefetchAhead valid entries after the block's last: the gather's prefetch reads them.
      if (part.j.size() < len + kPrefetchAhead) part.grow(len + kPrefetchAhead, periodic_);
      std::fill(part.j.begin() + static_cast<std::ptrdiff_t>(len),
                part.j.begin() + static_cast<std::ptrdiff_t>(len + kPrefetchAhead), Index(0));
      // The block's buffer has its final size now: point each particle at its entries.
      std::size_t at = 0;
      for (Index i = lo; i < hi; ++i) {
        list_first_[i] = part.j.data() + at;
        if (periodic_) list_shift_first_[i] = part.shift.data() + at;
        at += static_cast<std::size_t>(list_count_[i]);
      }
    }
    list_n_ = n;
    list_threads_ = threads;
    list_built_ = true;
  }

  std::array<int, D> coords(Index c) const noexcept {
    std::array<int, D> a{};
    for (int d = 0; d < D; ++d) {
      a[d] = c % n_[d];
      c /= n_[d];
    }
    return a;
  }
  Index cell_of(const Vec<D>& x) const noexcept {
    Index c = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      Real s = (x[d] - lo_[d]) * inv_cs_[d];
      if (!(s == s)) s = 0;  // NaN positions go to cell 0 (the run's checks report them)
      const int k = std::clamp(static_cast<int>(std::floor(std::clamp(s, Real(-1), Real(n_[d])))),
                               0, n_[d] - 1);
      c += k * stride;
      stride *= n_[d];
    }
    return c;
  }
  /// Maps a neighbour cell column into range; false if it lies outside a non-periodic grid.
  bool wrap(int& cx, Real& shift) const noexcept {
    if (cx >= 0 && cx < n_[0]) return true;
    if (!periodic_) return false;
    // The image of j is x_j - shift: one period to the left (cx < 0) or right (cx >= n).
    if (cx < 0) {
      cx += n_[0];
      shift = period_;
    } else {
      cx -= n_[0];
      shift = -period_;
    }
    return true;
  }
  /// Calls g(first, end, shift) for the particle ranges of the cells of i's stencil, in a fixed
  /// order; shift is the periodic image offset to add to x_i[0]. Ranges of consecutive cells of a
  /// stencil row that follow each other in the Morton order are handed over as one.
  template <class G>
  SPH_INLINE void for_each_stencil_cell(Index i, G&& g) const {
    const auto c = coords(cell_[i]);
    Index first = 0, end = 0;  // the range gathered so far
    Real open_shift = 0;
    const auto visit = [&](int cx, Index rest) SPH_INLINE {
      Real shift = 0;
      if (!wrap(cx, shift)) return;
      const Index r = rank_[cx + rest];
      const Index a = start_[r], e = start_[r + 1];
      if (a == e) return;
      if (a == end && shift == open_shift) {
        end = e;
        return;
      }
      if (end > first) g(first, end, open_shift);
      first = a;
      end = e;
      open_shift = shift;
    };
    const int k = reach_;
    if constexpr (D == 2) {
      for (int dy = -k; dy <= k; ++dy) {
        const int cy = c[1] + dy;
        if (cy < 0 || cy >= n_[1]) continue;
        for (int dx = -k; dx <= k; ++dx) visit(c[0] + dx, n_[0] * cy);
      }
    } else {
      for (int dz = -k; dz <= k; ++dz) {
        const int cz = c[2] + dz;
        if (cz < 0 || cz >= n_[2]) continue;
        for (int dy = -k; dy <= k; ++dy) {
          const int cy = c[1] + dy;
          if (cy < 0 || cy >= n_[1]) continue;
          for (int dx = -k; dx <= k; ++dx) visit(c[0] + dx, n_[0] * (cy + n_[1] * cz));
        }
      }
    }
    if (end > first) g(first, end, open_shift);
  }

  Vec<D> lo_;
  std::array<int, D> n_{};
  std::array<Real, D> cs_{}, inv_cs_{};
  Real support_, support2_, skin_, list_radius2_, period_ = 0;
  bool periodic_;
  int reach_;                 // stencil half-width in cells
  bool sorted_ = false;       // storage in the order of the last bin()
  std::vector<Index> rank_;   // linear cell -> Morton rank
  std::vector<Index> start_;  // Morton rank -> first particle; size cells + 1
  std::vector<Index> cell_, key_, order_, fill_, sorted_cell_;
  // The Verlet list (skin > 0): particle i's list_count_[i] candidates start at list_first_[i]
  // (in its block's buffer, part_), their periodic image shifts at list_shift_first_[i].
  bool list_built_ = false;
  Index list_n_ = 0;
  std::vector<const Index*> list_first_;
  std::vector<const Real*> list_shift_first_;
  std::vector<Index> list_count_;
  struct Part {  // one thread's block of the list
    std::vector<Index> j;
    std::vector<Real> shift;
    std::size_t used = 0;
    void grow(std::size_t size, bool periodic) {
      j.resize(size);
      if (periodic) shift.resize(size);
    }
  };
  std::vector<Part> part_;
  int list_threads_ = 0;  // the blocks of the last gather
};

}  // namespace sph
