// The fused pair pass reads its neighbours from packed records (PairRecord, PairViscosityRecord)
// that it refills at every call: a workspace carried between calls, even one left larger and
// full of another scene's values, gives the bytes a fresh one gives, for water and for a
// saturated sand bed (apparent viscosity, Adami walls with ghost velocities).
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

struct Rates {
  std::vector<Vec2> a;
  std::vector<Real> drho;
};

template <bool Apparent>
Rates rates(Simulation<2, CubicSpline<2>>& sim, PairWorkspace* ws) {
  auto& p = sim.particles();
  if (pair_pass_is_general(sim.model(), p.has_stress()))
    continuity_and_momentum<Apparent, false, true>(sim.grid(), p, sim.kernel(), sim.model(), 0, ws);
  else
    continuity_and_momentum<Apparent, false, false>(sim.grid(), p, sim.kernel(), sim.model(), 0,
                                                    ws);
  return {p.a, p.drho};
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <bool Apparent>
void check_scene(const std::string& file, const std::vector<std::string>& overrides, bool general) {
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/" + file, overrides);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  for (int k = 0; k < 20; ++k) sim.step(cfg.time.end);
  REQUIRE(sim.particles().has_apparent_viscosity() == Apparent);
  REQUIRE(pair_pass_is_general(sim.model(), sim.particles().has_stress()) == general);
  const Rates fresh = rates<Apparent>(sim, nullptr);
  // A stale workspace: more records than particles, every value NaN.
  const Index n = sim.particles().size();
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  PairWorkspace stale;
  stale.records.assign(static_cast<std::size_t>(n) + 100,
                       PairRecord{{nan, nan}, {nan, nan}, nan, nan, nan, nan});
  stale.viscosity.assign(static_cast<std::size_t>(n) + 100, PairViscosityRecord{nan, nan});
  const Rates reused = rates<Apparent>(sim, &stale);
  CHECK(same_bytes(fresh.a, reused.a));
  CHECK(same_bytes(fresh.drho, reused.drho));
  // The rates are the physics', not zeros: gravity dominates a column at rest.
  Real amax = 0;
  for (const auto& a : fresh.a) amax = std::max(amax, a.norm());
  CHECK(amax > 1);
}

}  // namespace

TEST_CASE("pair pass: a reused, stale workspace gives the rates a fresh one gives",
          "[pair_terms]") {
  SECTION("water dam break") {
    check_scene<false>("dam_break.toml", {"discretisation.dx=0.02"}, false);
  }
  SECTION("saturated sand bed, strain-rate operator") {
    check_scene<true>("bed_at_rest.toml", {}, true);
  }
  SECTION("saturated sand bed, Morris operator") {
    check_scene<true>("bed_at_rest.toml",
                      {"numerics.viscosity_operator=\"morris\"", "numerics.artificial_viscosity=0"},
                      false);
  }
}

TEST_CASE("pair pass: work_range splits the rows into contiguous ranges of equal work",
          "[pair_terms]") {
  // Rows of uneven work: a wall block (0), a dense block (30), a free surface (8).
  const Index n = 1003;
  const auto row_work = [](Index i) { return i < 200 ? 0.0 : (i < 700 ? 30.0 : 8.0); };
  for (int nt : {1, 2, 3, 7}) {
    std::vector<double> block(static_cast<std::size_t>(nt), 0.0);
    for (int t = 0; t < nt; ++t)
      for (Index i = n * t / nt; i < n * (t + 1) / nt; ++i) block[t] += row_work(i);
    double total = 0;
    for (double w : block) total += w;
    Index expect_first = 0;
    for (int t = 0; t < nt; ++t) {
      const auto [first, last] = work_range(n, t, nt, block.data(), row_work);
      CHECK(first == expect_first);  // contiguous, in thread order, from row 0
      double w = 0;
      for (Index i = first; i < last; ++i) w += row_work(i);
      CHECK(std::abs(w - total / nt) <= 30.0);  // within one row's work of the share
      expect_first = last;
    }
    CHECK(expect_first == n);  // every row, once
  }
}
