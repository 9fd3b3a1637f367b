// Results do not depend on the number of threads: short runs with 1 and 2 threads give
// bit-identical particle states (gather loops, no atomics, deterministic sort): the dam break
// with both viscosity operators, and sediment scenes (a saturated sand bed with its pore-pressure
// columns, Zech's dam break over sand with evolving h and a gate, both also with the implicit
// viscous solve, the leapfrog, a Verlet list), there over every registered field.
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

/// Every registered field's bytes after `steps` steps with `threads` threads.
std::vector<std::pair<std::string, std::vector<char>>> all_fields(int threads,
                                                                  const SceneConfig& cfg,
                                                                  int steps) {
  omp_set_num_threads(threads);
  Simulation<2, CubicSpline<2>> sim(cfg, CubicSpline<2>(cfg.h()));
  for (int k = 0; k < steps; ++k) sim.step(cfg.time.end);
  std::vector<std::pair<std::string, std::vector<char>>> f;
  sim.particles().registry().for_each_bytes(
      [&](const std::string& name, const void* data, std::size_t bytes) {
        const char* c = static_cast<const char*>(data);
        f.emplace_back(name, std::vector<char>(c, c + bytes));
      });
  return f;
}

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

TEST_CASE("1 and 2 threads give identical sediment states in every field",
          "[validation][threads]") {
  const int max_threads = omp_get_max_threads();
  const std::string dir = std::string(SPH_SOURCE_DIR) + "/configs/";
  struct Case {
    const char* file;
    std::vector<std::string> sets;
  };
  const std::vector<Case> cases = {
      {"bed_at_rest.toml", {}},
      {"bed_at_rest.toml", {"neighbors.skin=0"}},  // the cell grid without the Verlet list
      {"zech_dambreak.toml",
       {"discretisation.dx=0.02", "time.start=-0.004", "discretisation.evolving_h=true"}},
      // The implicit viscous solve: its sums are fixed-order (sph/core/fixed_order_sum.hpp).
      {"bed_at_rest.toml",
       {"numerics.viscous_integration=\"implicit\"", "phases.sand.viscosity_cap=1e5"}},
      {"zech_dambreak.toml",
       {"discretisation.dx=0.02", "time.start=-0.004", "discretisation.evolving_h=true",
        "numerics.viscous_integration=\"implicit\""}},
      // The leapfrog (its carried rates are fields too), with the implicit viscous solve.
      {"zech_dambreak.toml",
       {"discretisation.dx=0.02", "time.start=-0.004", "discretisation.evolving_h=true",
        "numerics.integrator=\"leapfrog\"", "numerics.viscous_integration=\"implicit_excess\""}},
      // A Verlet list (its reference state is fields too), through the gate's removal.
      {"zech_dambreak.toml",
       {"discretisation.dx=0.02", "time.start=-0.004", "neighbors.skin=0.15"}},
  };
  for (const auto& c : cases) {
    const auto cfg = load_scene_config(dir + c.file, c.sets);
    const auto one = all_fields(1, cfg, 220);
    const auto two = all_fields(2, cfg, 220);
    REQUIRE(one.size() == two.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      INFO(c.file << ": field " << one[k].first);
      CHECK(one[k].first == two[k].first);
      CHECK(one[k].second == two[k].second);
    }
  }
  omp_set_num_threads(max_threads);
}
