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
