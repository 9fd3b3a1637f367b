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

TEST_CASE("dam-break surge front between Martin & Moyce - 0.1 and Ritter",
          "[validation][dam_break]") {
  const Curve mm = read_curve("lethe_martin_moyce_n2eq2.txt");
  const Curve ko = read_curve("pysph_ko_data.txt");
  REQUIRE(mm.T.size() > 10);
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/dam_break.toml",
                                     {"discretisation.dx=0.01", "time.end=0.3"});
  const Real a = cfg.blocks[0].max[0] - cfg.blocks[0].min[0];
  const Real scale = std::sqrt(2 * 9.81 / a);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  int checked = 0;
  for (Real T = 0.5; T <= 2.5 + 1e-9; T += 0.25) {
    const Real t = T / scale;
    while (sim.time() < t) sim.step(t);
    const Real Z = (front_position(sim.particles(), 0.0, 2 * cfg.discretisation.dx) - 0.0) / a;
    fmt::print(
        "dam break dx = a/{:.0f}: T = {:.2f}  Z = {:.3f}  (Martin & Moyce {:.3f}, Koshizuka & Oka "
        "{:.3f}, Ritter {:.3f})\n",
        a / cfg.discretisation.dx, T, Z, mm.at(T), ko.at(T), 1 + 2 * T);
    INFO("T = " << T << ", Z = " << Z);
    CHECK(Z >= mm.at(T) - 0.1);
    CHECK(Z <= 1 + 2 * T);
    ++checked;
  }
  CHECK(checked == 9);
}
