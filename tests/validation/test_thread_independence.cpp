// Results do not depend on the number of threads: a short dam-break run with 1 and 2 threads
// gives bit-identical particle states (gather loops, no atomics, deterministic sort).
#include <omp.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/simulation.hpp>

using namespace sph;

namespace {

struct State {
  std::vector<Vec2> x, v;
  std::vector<Real> rho, p;
};

State run_with_threads(int threads, const SceneConfig& cfg, int steps) {
  omp_set_num_threads(threads);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  for (int k = 0; k < steps; ++k) sim.step(cfg.time.end);
  const auto& p = sim.particles();
  return {p.x, p.v, p.rho, p.p};
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("1 and 2 threads give identical particle states", "[validation][threads]") {
  const int max_threads = omp_get_max_threads();
  for (const char* visc : {"strain_rate", "morris"}) {
    const auto cfg =
        load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/dam_break.toml",
                          {"discretisation.dx=0.01", "numerics.artificial_viscosity=0.01",
                           std::string("numerics.viscosity_operator=\"") + visc + "\""});
    const State one = run_with_threads(1, cfg, 300);
    const State two = run_with_threads(2, cfg, 300);
    INFO("viscosity operator " << visc);
    CHECK(same_bytes(one.x, two.x));
    CHECK(same_bytes(one.v, two.v));
    CHECK(same_bytes(one.rho, two.rho));
    CHECK(same_bytes(one.p, two.p));
    // The run did move: the column has started to collapse.
    Real vmax = 0;
    for (const auto& v : one.v) vmax = std::max(vmax, v.norm());
    CHECK(vmax > 0.1);
  }
  omp_set_num_threads(max_threads);
}
