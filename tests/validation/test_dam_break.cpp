// Dry-bed dam break (Martin & Moyce 1952; Koshizuka & Oka 1996): the surge front Z = x/a against
// T = t sqrt(2g/a) must lie between the experimental curve minus 0.1 and Ritter's inviscid bound
// Z = 1 + 2T for 0.5 <= T <= 2.5. The scene is configs/dam_break.toml at dx = a/25.
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sph/diag/front.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;

namespace {

struct Curve {
  std::vector<Real> T, Z;
  Real at(Real t) const {  // linear interpolation
    for (std::size_t k = 1; k < T.size(); ++k)
      if (t <= T[k]) return Z[k - 1] + (Z[k] - Z[k - 1]) * (t - T[k - 1]) / (T[k] - T[k - 1]);
    return Z.back();
  }
};

Curve read_curve(const std::string& file) {
  std::ifstream in(std::string(SPH_TEST_DATA_DIR) + "/" + file);
  REQUIRE(in.good());
  Curve c;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Real t, z;
    if (s >> t >> z) {
      c.T.push_back(t);
      c.Z.push_back(z);
    }
  }
  return c;
}

}  // namespace

namespace {

/// The surge front at T = 0.5, 0.75, ..., 2.5 with the given overrides of configs/dam_break.toml
/// (dx = a/25, cubic spline), printed against the references: Z = x_front / a of the binned
/// detector (bins of 2 dx, as the references are read) and of the exact particle chain (no bins,
/// for comparing two runs).
struct Fronts {
  std::vector<Real> binned, exact;
};
Fronts surge_fronts(const std::vector<std::string>& overrides, const Curve& mm, const Curve& ko) {
  std::vector<std::string> o = {"discretisation.dx=0.01", "time.end=0.3"};
  o.insert(o.end(), overrides.begin(), overrides.end());
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/dam_break.toml", o);
  const Real a = cfg.blocks[0].max[0] - cfg.blocks[0].min[0];
  const Real scale = std::sqrt(2 * 9.81 / a);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  Fronts Z;
  for (Real T = 0.5; T <= 2.5 + 1e-9; T += 0.25) {
    const Real t = T / scale;
    while (sim.time() < t) sim.step(t);
    const Real dx = cfg.discretisation.dx;
    Z.binned.push_back(front_position(sim.particles(), 0.0, 2 * dx) / a);
    Z.exact.push_back(leading_particle_x(sim.particles(), 2 * dx) / a);
    fmt::print(
        "dam break dx = a/{:.0f}, {}: T = {:.2f}  Z = {:.3f}, exact {:.4f}  (Martin & Moyce "
        "{:.3f}, "
        "Koshizuka & Oka {:.3f}, Ritter {:.3f})\n",
        a / dx, to_string(cfg.numerics.integrator), T, Z.binned.back(), Z.exact.back(), mm.at(T),
        ko.at(T), 1 + 2 * T);
  }
  return Z;
}

/// The largest |Z_a - Z_b| of the exact (leading-particle) fronts of two runs [a].
Real worst_front_difference(const Fronts& a, const Fronts& b) {
  REQUIRE(a.exact.size() == b.exact.size());
  Real worst = 0;
  for (std::size_t k = 0; k < a.exact.size(); ++k)
    worst = std::max(worst, std::abs(a.exact[k] - b.exact[k]));
  return worst;
}

}  // namespace

TEST_CASE("dam-break surge front between Martin & Moyce - 0.1 and Ritter",
          "[validation][dam_break]") {
  const Curve mm = read_curve("lethe_martin_moyce_n2eq2.txt");
  const Curve ko = read_curve("pysph_ko_data.txt");
  REQUIRE(mm.T.size() > 10);
  const auto Z = surge_fronts({}, mm, ko).binned;
  REQUIRE(Z.size() == 9);
  for (std::size_t k = 0; k < Z.size(); ++k) {
    const Real T = 0.5 + 0.25 * static_cast<Real>(k);
    INFO("T = " << T << ", Z = " << Z[k]);
    CHECK(Z[k] >= mm.at(T) - 0.1);
    CHECK(Z[k] <= 1 + 2 * T);
  }
}

TEST_CASE("dam-break surge front: the leapfrog integrator keeps the symplectic front",
          "[validation][dam_break][leapfrog]") {
  // One force evaluation per step instead of two, at the same CFL: the front must stay inside
  // the same bounds and within dx / 10 of the symplectic front (measured: 0.2 mm)
  // (docs/performance.md, "Accuracy effect of speed options").
  const Curve mm = read_curve("lethe_martin_moyce_n2eq2.txt");
  const Curve ko = read_curve("pysph_ko_data.txt");
  const auto Zs = surge_fronts({}, mm, ko);
  const auto Zl = surge_fronts({"numerics.integrator=\"leapfrog\""}, mm, ko);
  REQUIRE(Zl.binned.size() == Zs.binned.size());
  for (std::size_t k = 0; k < Zl.binned.size(); ++k) {
    const Real T = 0.5 + 0.25 * static_cast<Real>(k);
    INFO("T = " << T << ", Z leapfrog = " << Zl.binned[k] << ", symplectic " << Zs.binned[k]);
    CHECK(Zl.binned[k] >= mm.at(T) - 0.1);
    CHECK(Zl.binned[k] <= 1 + 2 * T);
  }
  const Real worst = worst_front_difference(Zl, Zs);
  fmt::print("dam break: leapfrog against symplectic front, worst |dZ| = {:.4f} ({:.1f} mm)\n",
             worst, worst * 250);
  CHECK(worst < 0.004);  // dx / 10 = 1 mm
}

TEST_CASE("dam-break surge front: the Verlet list leaves the cell grid's front as it is",
          "[validation][dam_break][neighbors]") {
  // The same neighbour sets, summed in the order of the list's last gather: the front may move
  // only by round-off grown over the run (measured: 1.3e-14 a, 3e-12 mm), so the bound of
  // 1e-8 a (2.5 nm) leaves six orders for other compilers and flags and is still five below
  // dx (docs/performance.md, "Accuracy effect of speed options").
  const Curve mm = read_curve("lethe_martin_moyce_n2eq2.txt");
  const Curve ko = read_curve("pysph_ko_data.txt");
  const auto Zc = surge_fronts({"neighbors.skin=0"}, mm, ko);
  const auto Zv = surge_fronts({"neighbors.skin=0.2"}, mm, ko);
  const Real worst = worst_front_difference(Zv, Zc);
  fmt::print("dam break: Verlet list against cell grid front, worst |dZ| = {:.3g} ({:.3g} mm)\n",
             worst, worst * 250);
  CHECK(worst < 1e-8);
}
