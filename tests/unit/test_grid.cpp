// Cell grid: neighbours equal a brute-force search before and after Morton re-ordering; the
// re-ordering keeps every registered field consistent; periodic images are found.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <sph/neighbors/cell_grid.hpp>
#include <tuple>

using namespace sph;

namespace {

using Pair = std::pair<std::int32_t, std::int32_t>;  // by particle id (group field used as id)

std::set<Pair> brute_force(const Particles<2>& p, Real R, Real period = 0) {
  std::set<Pair> s;
  for (Index i = 0; i < p.size(); ++i)
    for (Index j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      Vec2 d = p.x[i] - p.x[j];
      if (period > 0) d[0] -= period * std::round(d[0] / period);
      if (d.squaredNorm() < R * R) s.insert({p.group[i], p.group[j]});
    }
  return s;
}

std::set<Pair> from_grid(const CellGrid<2>& g, const Particles<2>& p, Real R, Real period = 0) {
  std::set<Pair> s;
  for (Index i = 0; i < p.size(); ++i)
    g.for_each_neighbor(p.x, i, [&](Index j, const Vec2& xij, Real r) {
      Vec2 d = p.x[i] - p.x[j];
      if (period > 0) d[0] -= period * std::round(d[0] / period);
      CHECK((xij - d).norm() < 1e-12);
      CHECK(r == Approx(d.norm()));
      CHECK(r < R);
      s.insert({p.group[i], p.group[j]});
    });
  return s;
}

void random_particles(Particles<2>& p, int n, const Vec2& lo, const Vec2& hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> ux(lo[0], hi[0]), uy(lo[1], hi[1]);
  for (int k = 0; k < n; ++k) {
    const Vec2 x(ux(rng), uy(rng));
    // Fields that encode the particle id, so consistency after sorting can be checked.
    p.push_back(x, Vec2(k, -k), 1000 + k, 0.5 * k, k % 3, k % 2 ? Kind::wall : Kind::fluid, k);
    p.p.back() = 3.0 * k;
  }
}

}  // namespace

TEST_CASE("cell-grid neighbours equal brute force before and after Morton re-ordering", "[grid]") {
  Particles<2> p;
  const Vec2 lo(0, 0), hi(1.0, 0.6);
  random_particles(p, 1500, lo, hi, 42);
  const Real R = 0.045;
  // Before re-ordering: bin only by building a grid on a copy of the order (update sorts, so
  // compare the neighbour sets by particle id, which are order-free).
  const auto expected = brute_force(p, R);
  CellGrid<2> g(lo, hi, R);
  g.update(p);
  CHECK(from_grid(g, p, R) == expected);
  // Move particles and update again: still exact.
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> d(-0.02, 0.02);
  for (auto& x : p.x) x += Vec2(d(rng), d(rng));
  const auto expected2 = brute_force(p, R);
  g.update(p);
  CHECK(from_grid(g, p, R) == expected2);
  CHECK(expected2.size() > 10000);
}

TEST_CASE("Morton re-ordering permutes every registered field consistently", "[grid]") {
  Particles<2> p;
  random_particles(p, 800, Vec2(0, 0), Vec2(2, 1), 3);
  p.enable_stress();
  CellGrid<2> g(Vec2(0, 0), Vec2(2, 1), 0.1);
  g.update(p);
  std::vector<int> seen(800, 0);
  for (Index i = 0; i < p.size(); ++i) {
    const int k = p.group[i];
    ++seen[k];
    CHECK(p.v[i] == Vec2(k, -k));
    CHECK(p.rho[i] == 1000 + k);
    CHECK(p.m[i] == 0.5 * k);
    CHECK(p.p[i] == 3.0 * k);
    CHECK(p.phase[i] == k % 3);
    CHECK(p.kind[i] == (k % 2 ? Kind::wall : Kind::fluid));
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  // Particles are grouped by cell: each cell's particles are one contiguous range.
  std::set<Index> closed;
  Index prev = g.cell_of_particle(0);
  for (Index i = 1; i < p.size(); ++i) {
    const Index c = g.cell_of_particle(i);
    if (c != prev) {
      CHECK(closed.count(c) == 0);
      closed.insert(prev);
      prev = c;
    }
  }
  CHECK(p.tau.size() == p.x.size());
}

TEST_CASE("periodic x: neighbours across the boundary are found with the minimum image", "[grid]") {
  Particles<2> p;
  const Vec2 lo(0, 0), hi(0.5, 0.3);
  random_particles(p, 600, lo, hi, 11);
  const Real R = 0.06;
  CellGrid<2> g(lo, hi, R, true);
  g.update(p);
  const auto expected = brute_force(p, R, 0.5);
  CHECK(from_grid(g, p, R, 0.5) == expected);
  CHECK(g.cell_size(0) >= R);
}

TEST_CASE("erase_if compacts every field and keeps the order", "[grid]") {
  Particles<2> p;
  random_particles(p, 100, Vec2(0, 0), Vec2(1, 1), 5);
  const Index removed = p.erase_if([&](Index i) { return p.group[i] % 4 == 0; });
  CHECK(removed == 25);
  CHECK(p.size() == 75);
  CHECK(p.a.size() == 75);
  for (Index i = 0; i < p.size(); ++i) {
    CHECK(p.group[i] % 4 != 0);
    CHECK(p.rho[i] == 1000 + p.group[i]);
    if (i > 0) CHECK(p.group[i] > p.group[i - 1]);
  }
}

namespace {

/// Every (i, j, x_ij, r^2) the batched gather hands over, in order, against for_each_neighbor.
void check_batches_match(const CellGrid<2>& g, const Particles<2>& p, int* max_batches) {
  NeighborBatch<2> b;
  for (Index i = 0; i < p.size(); ++i) {
    std::vector<std::tuple<Index, Real, Real, Real>> one, batched;
    g.for_each_neighbor(p.x, i, [&](Index j, const Vec2& xij, Real r) {
      one.emplace_back(j, xij[0], xij[1], r * r);
    });
    int calls = 0;
    g.for_each_neighbor_batch(p.x, i, b, [&](const NeighborBatch<2>& nb, int n) {
      ++calls;
      REQUIRE(n > 0);
      REQUIRE(n <= NeighborBatch<2>::capacity);
      for (int k = 0; k < n; ++k) batched.emplace_back(nb.j[k], nb.dx[0][k], nb.dx[1][k], nb.r2[k]);
    });
    REQUIRE(batched.size() == one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      CHECK(std::get<0>(batched[k]) == std::get<0>(one[k]));
      CHECK(std::get<1>(batched[k]) == std::get<1>(one[k]));
      CHECK(std::get<2>(batched[k]) == std::get<2>(one[k]));
      CHECK(std::get<3>(batched[k]) == Approx(std::get<3>(one[k])).epsilon(1e-14));
    }
    *max_batches = std::max(*max_batches, calls);
  }
}

}  // namespace

TEST_CASE("batched neighbours equal for_each_neighbor, also beyond one batch and periodic",
          "[grid]") {
  int max_batches = 0;
  SECTION("random particles") {
    Particles<2> p;
    random_particles(p, 1500, Vec2(0, 0), Vec2(1.0, 0.6), 42);
    CellGrid<2> g(Vec2(0, 0), Vec2(1.0, 0.6), 0.045);
    g.update(p);
    check_batches_match(g, p, &max_batches);
    CHECK(max_batches == 1);
  }
  SECTION("a dense cluster: more neighbours than a batch holds") {
    Particles<2> p;
    random_particles(p, 700, Vec2(0.4, 0.4), Vec2(0.45, 0.45), 9);  // ~700 within one support
    CellGrid<2> g(Vec2(0, 0), Vec2(1, 1), 0.1);
    g.update(p);
    check_batches_match(g, p, &max_batches);
    CHECK(max_batches >= 6);  // 699 neighbours in batches of 128
  }
  SECTION("periodic x") {
    Particles<2> p;
    random_particles(p, 600, Vec2(0, 0), Vec2(0.5, 0.3), 11);
    CellGrid<2> g(Vec2(0, 0), Vec2(0.5, 0.3), 0.06, true);
    g.update(p);
    check_batches_match(g, p, &max_batches);
  }
}

TEST_CASE("finer cells (a 5x5 or 7x7 stencil) and unsorted storage find the same neighbours",
          "[grid]") {
  Particles<2> p;
  const Vec2 lo(0, 0), hi(1.0, 0.6);
  random_particles(p, 1500, lo, hi, 42);
  const Real R = 0.045;
  const auto expected = brute_force(p, R);
  int max_batches = 0;
  for (int k : {2, 3}) {
    CellGrid<2> g(lo, hi, R, false, k);
    CHECK(g.cell_size(0) == Approx(R / k));
    g.update(p);
    CHECK(g.sorted());
    CHECK(from_grid(g, p, R) == expected);
    check_batches_match(g, p, &max_batches);
  }
  // Periodic with k = 2.
  Particles<2> q;
  random_particles(q, 600, Vec2(0, 0), Vec2(0.5, 0.3), 11);
  CellGrid<2> gp(Vec2(0, 0), Vec2(0.5, 0.3), 0.06, true, 2);
  gp.update(q);
  CHECK(from_grid(gp, q, 0.06, 0.5) == brute_force(q, 0.06, 0.5));
  CHECK(gp.cell_size(0) >= 0.03);

  // bin() without reorder(): the storage keeps its order and the grid reaches the particles
  // through its index list; neighbours, and their order by particle id, are those of a sorted
  // grid after the same move.
  CellGrid<2> g(lo, hi, R);
  g.update(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> d(-0.02, 0.02);
  for (auto& x : p.x) x += Vec2(d(rng), d(rng));
  g.bin(p.x);
  CHECK_FALSE(g.sorted());
  const auto moved = brute_force(p, R);
  CHECK(from_grid(g, p, R) == moved);
  std::vector<std::vector<std::int32_t>> order_unsorted(1500), order_sorted(1500);
  NeighborBatch<2> b;
  for (Index i = 0; i < p.size(); ++i)
    g.for_each_neighbor_batch(p.x, i, b, [&](const NeighborBatch<2>& nb, int n) {
      for (int k = 0; k < n; ++k) order_unsorted[p.group[i]].push_back(p.group[nb.j[k]]);
      // Padding up to the lane width: i itself at x_ij = 0.
      for (int k = n; k < NeighborBatch<2>::padded(n); ++k) {
        CHECK(nb.j[k] == i);
        CHECK(nb.r2[k] == 0);
        CHECK(nb.dx[0][k] == 0);
      }
    });
  g.reorder(p);
  CHECK(g.sorted());
  CHECK(from_grid(g, p, R) == moved);
  for (Index i = 0; i < p.size(); ++i)
    g.for_each_neighbor_batch(p.x, i, b, [&](const NeighborBatch<2>& nb, int n) {
      for (int k = 0; k < n; ++k) order_sorted[p.group[i]].push_back(p.group[nb.j[k]]);
    });
  CHECK(order_unsorted == order_sorted);
}

namespace {

/// Each particle's neighbours by id, in the order the grid hands them over.
std::vector<std::vector<std::int32_t>> neighbor_order(const CellGrid<2>& g, const Particles<2>& p) {
  std::vector<std::vector<std::int32_t>> out(static_cast<std::size_t>(p.size()));
  for (Index i = 0; i < p.size(); ++i)
    g.for_each_neighbor(p.x, i, [&](Index j, const Vec2&, Real) {
      out[static_cast<std::size_t>(i)].push_back(p.group[j]);
    });
  return out;
}

/// Moves every particle by a random displacement of length below `reach` [m].
void jiggle(Particles<2>& p, Real reach, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> angle(0, 2 * M_PI), len(0, reach);
  for (auto& x : p.x) {
    const Real a = angle(rng), l = len(rng);
    x += l * Vec2(std::cos(a), std::sin(a));
  }
}

}  // namespace

TEST_CASE("a Verlet list finds the brute-force neighbours until a particle has moved half its skin",
          "[grid]") {
  const Vec2 lo(0, 0), hi(1.0, 0.6);
  const Real R = 0.045, skin = 0.2 * R;
  for (int k : {1, 2}) {
    INFO("cells_per_support " << k);
    Particles<2> p;
    random_particles(p, 1500, lo, hi, 42);
    p.enable_neighbor_list();
    CellGrid<2> g(lo, hi, R, false, k, skin);
    REQUIRE(g.uses_list());
    CHECK(g.cell_size(0) == Approx((R + skin) / k));
    g.update(p);
    CHECK(g.list_valid(p));
    const auto expected = brute_force(p, R);
    CHECK(from_grid(g, p, R) == expected);
    // Candidates within R + skin: about (1 + 0.2)^2 = 1.44 per neighbour, against the 3x3
    // stencil's 9 (2R)^2 / (pi R^2) = 2.9.
    const Real per_neighbor = Real(g.list_entries()) / Real(expected.size());
    CHECK(per_neighbor > 1.2);
    CHECK(per_neighbor < 1.7);
    // Every particle moved by less than skin / 2: the list still holds, and is exact.
    jiggle(p, Real(0.499) * skin, 3);
    CHECK(g.list_valid(p));
    const auto moved = brute_force(p, R);
    CHECK(moved != expected);  // the moves changed the pairs, so the check below has teeth
    CHECK(from_grid(g, p, R) == moved);
    int max_batches = 0;
    check_batches_match(g, p, &max_batches);
    // One particle a little beyond skin / 2: stale; a refresh re-sorts and gathers again.
    p.x[100] = p.x_list[100] + Vec2(Real(0.51) * skin, 0);
    CHECK_FALSE(g.list_valid(p));
    CHECK(g.refresh_list(p, true));
    CHECK(g.sorted());
    CHECK(g.list_valid(p));
    CHECK_FALSE(g.refresh_list(p, true));  // nothing moved since
    CHECK(from_grid(g, p, R) == brute_force(p, R));
  }
}

TEST_CASE("a Verlet list goes stale when particles are added, removed or re-ordered", "[grid]") {
  const Vec2 lo(0, 0), hi(1.0, 0.6);
  const Real R = 0.045;
  Particles<2> p;
  random_particles(p, 800, lo, hi, 5);
  p.enable_neighbor_list();
  CellGrid<2> g(lo, hi, R, false, 1, 0.1 * R);
  g.update(p);
  REQUIRE(g.list_valid(p));
  p.push_back(Vec2(0.5, 0.3), Vec2::Zero(), 1000, 1, 0, Kind::fluid, 9999);
  CHECK_FALSE(g.list_valid(p));
  g.refresh_list(p, false);
  CHECK(g.list_valid(p));
  CHECK(from_grid(g, p, R) == brute_force(p, R));
  // Removing only the last particle leaves every other index as it was: still stale.
  const Index last = p.size() - 1;
  p.erase_if([&](Index i) { return i == last; });
  CHECK_FALSE(g.list_valid(p));
  g.refresh_list(p, true);
  CHECK(g.list_valid(p));
  // A permutation from outside the grid (here: reversing the storage).
  std::vector<Index> reversed(static_cast<std::size_t>(p.size()));
  std::iota(reversed.rbegin(), reversed.rend(), Index(0));
  p.permute(reversed);
  CHECK_FALSE(g.list_valid(p));
  // A NaN position counts as moved.
  g.refresh_list(p, true);
  p.x[7][1] = std::numeric_limits<Real>::quiet_NaN();
  CHECK_FALSE(g.list_valid(p));
}

TEST_CASE("a restart gathers the same Verlet list from the saved reference state", "[grid]") {
  for (bool periodic : {false, true}) {
    INFO("periodic " << periodic);
    const Vec2 lo(0, 0), hi(0.5, 0.3);
    const Real R = 0.06, skin = 0.15 * R;
    Particles<2> p;
    random_particles(p, 600, lo, hi, 11);
    p.enable_neighbor_list();
    CellGrid<2> g(lo, hi, R, periodic, 1, skin);
    g.update(p);
    // The state moves on (the list stays valid), then is "saved" into q and restored into a
    // fresh grid, whose binning of the saved positions is not the run's.
    jiggle(p, Real(0.45) * skin, 8);
    if (periodic) CHECK(from_grid(g, p, R, 0.5) == brute_force(p, R, 0.5));
    Particles<2> q;
    q.enable_neighbor_list();
    for (Index i = 0; i < p.size(); ++i)
      q.push_back(p.x[i], p.v[i], p.rho[i], p.m[i], p.phase[i], p.kind[i], p.group[i]);
    q.x_list = p.x_list;
    q.list_slot = p.list_slot;
    CellGrid<2> fresh(lo, hi, R, periodic, 1, skin);
    fresh.bin(q.x);  // binned at the current positions, not at the list's reference positions
    fresh.restore_list(q);
    CHECK(fresh.list_valid(q));
    CHECK(fresh.list_entries() == g.list_entries());
    CHECK(neighbor_order(fresh, q) == neighbor_order(g, p));
  }
}

TEST_CASE("a periodic x too narrow for cells of support + skin gets the skin that fits", "[grid]") {
  const Real R = 0.06;
  // 0.2 m holds three cells of 0.0667 m: the skin shrinks from 0.012 to 0.0067 m.
  CellGrid<2> g(Vec2(0, 0), Vec2(0.2, 0.3), R, true, 1, 0.2 * R);
  REQUIRE(g.uses_list());
  CHECK(g.skin() == Approx(0.2 / 3 - R).epsilon(1e-6));
  Particles<2> p;
  random_particles(p, 300, Vec2(0, 0), Vec2(0.2, 0.3), 4);
  p.enable_neighbor_list();
  g.update(p);
  jiggle(p, Real(0.49) * g.skin(), 2);
  CHECK(g.list_valid(p));
  CHECK(from_grid(g, p, R, 0.2) == brute_force(p, R, 0.2));
  // 0.18 m holds three cells of the support alone: no room for a skin, no list.
  CellGrid<2> narrow(Vec2(0, 0), Vec2(0.18, 0.3), R, true, 1, 0.2 * R);
  CHECK_FALSE(narrow.uses_list());
  CHECK(narrow.skin() == 0);
}
