// Open boundaries (boundary/open_boundary.hpp): a still tank between a closed inflow and an
// outflow stays hydrostatic, and an open channel fed at a set velocity and depth and drained at
// the same depth carries that depth and discharge along its length; the fluid mass balance
// (inside + out - in = initial) holds to round-off and the particle count balance exactly, also
// in the timeseries.csv of the steady-current scene configs/open_channel.toml.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sph/io/checkpoint.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/lattice.hpp>
#include <sph/scene/restart.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/simulation.hpp>
#include <sstream>
#include <string>

#include "pressure_profile.hpp"

using namespace sph;

namespace {

constexpr Real kG = 9.81, kRho = 1000;

struct Channel {
  Real L = 1.0, H = 0.2, dx = 0.02, U = 0;  ///< [m], [m], [m], [m/s]
  int layers = 4;
  Real alpha = 0;  ///< artificial viscosity (its bed friction would slow a flat-bed channel)
};

/// Water over a flat bed y < 0 that runs under both buffers; inflow at x = 0 (velocity U, depth
/// H), outflow at x = L (depth H, velocity held from the fluid).
Simulation<2, CubicSpline<2>> channel(const Channel& c) {
  Model<2> model;
  const int water = model.add_phase(Tait(kRho, 20.0), {.mu = 1e-3});
  model.gravity = {0, -kG};
  model.dx = c.dx;
  model.h = 1.3 * c.dx;
  model.alpha_av = c.alpha;
  SimulationOptions<2> opt;
  opt.domain_min = {0, -5 * c.dx};
  opt.domain_max = {c.L, 2 * c.H};
  OpenBoundarySpec in;
  in.type = OpenBoundaryType::inflow;
  in.side = 0;
  in.from = 0;
  in.to = 2 * c.H;
  in.layers = c.layers;
  in.velocity = BoundaryHistory::constant(c.U);
  in.depth = BoundaryHistory::constant(c.H);
  in.phase = water;
  in.group = 2;
  OpenBoundarySpec out = in;
  out.type = OpenBoundaryType::outflow;
  out.side = 1;
  out.velocity = {};
  out.group = 3;
  opt.open_boundaries = {in, out};
  const Real reach = (c.layers + 6) * c.dx;
  return Simulation<2, CubicSpline<2>>(
      model, CubicSpline<2>(model.h), opt, [&](Particles<2>& p, const Model<2>& m) {
        add_fluid_blocks(p, m,
                         {{.phase = water,
                           .min = {0, 0},
                           .max = {c.L, c.H},
                           .velocity = {c.U, 0},
                           .hydrostatic = true}});
        add_wall_rectangle(p, m, {-reach, -4 * c.dx}, {c.L + reach, 0}, {0, 0}, 1);
      });
}

/// The fluid inside (kind fluid) and what the boundaries have let through.
struct Balance {
  Real inside = 0, in = 0, out = 0;  ///< [kg/m]
  long count = 0, entered = 0, left = 0;
};
Balance balance(const Simulation<2, CubicSpline<2>>& sim) {
  Balance b;
  const auto& p = sim.particles();
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) {
      b.inside += p.m[i];
      ++b.count;
    }
  for (const auto& c : sim.open_boundaries().counters()) {
    for (Real m : c.mass_in) b.in += m;
    for (Real m : c.mass_out) b.out += m;
    b.entered += c.entered;
    b.left += c.left;
  }
  return b;
}

/// Depth [m] and discharge [m^2/s] at x0: the fluid volume and volume flux under a hat weight
/// of half-width a (a whole number of dx), over its integral a. On a lattice of spacing dx the
/// hat's samples sum to a / dx whatever the lattice's offset, so a column of particles moving
/// through does not make the measure jump as a box would.
struct Section {
  Real depth = 0, discharge = 0;
};
Section section(const Particles<2>& p, Real x0, Real a) {
  Section s;
  for (Index i = 0; i < p.size(); ++i) {
    const Real w = 1 - std::abs(p.x[i][0] - x0) / a;
    if (!p.is_fluid(i) || w <= 0) continue;
    const Real V = p.m[i] / p.rho[i];
    s.depth += w * V / a;
    s.discharge += w * V * p.v[i][0] / a;
  }
  return s;
}

}  // namespace

TEST_CASE("a still tank between a closed inflow and an outflow stays hydrostatic",
          "[open_boundary]") {
  const Channel c{.L = 0.6, .H = 0.2, .dx = 0.01, .U = 0, .alpha = 0.1};
  auto sim = channel(c);
  const Balance b0 = balance(sim);
  const Real t_end = 1.0;
  while (sim.time() < t_end) sim.step(t_end);
  const Balance b1 = balance(sim);
  const auto& p = sim.particles();
  const Real worst =
      test::worst_layer_error(p, c.H, c.dx, [&](Real y) { return kRho * kG * (c.H - y); });
  Real v2 = 0;
  for (Index i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) v2 += p.v[i].squaredNorm();
  const Real rms = std::sqrt(v2 / Real(b1.count));
  INFO("worst layer error " << worst << ", rms speed " << rms << " m/s, entered " << b1.entered
                            << ", left " << b1.left);
  CHECK(worst < 0.03);                                 // as the closed tank (test_hydrostatic)
  CHECK(rms < 0.01 * std::sqrt(kG * c.H));             // at rest: 1% of the wave speed
  CHECK(b1.count + b1.left - b1.entered == b0.count);  // exact
  CHECK(std::abs(b1.inside + b1.out - b1.in - b0.inside) <= 1e-12 * b0.inside);
}

TEST_CASE("an open channel keeps its inflow depth and discharge for 20 flow-through times",
          "[open_boundary]") {
  const Channel c{.L = 1.0, .H = 0.2, .dx = 0.02, .U = 1.0};
  auto sim = channel(c);
  const Balance b0 = balance(sim);
  const Real flow_through = c.L / c.U, t_start = 2 * flow_through,
             t_end = t_start + 20 * flow_through;
  Real worst_depth = 0, worst_q = 0;
  long samples = 0;
  for (Real t_next = t_start; t_next <= t_end + 1e-9; t_next += flow_through / 2) {
    while (sim.time() < t_next) sim.step(t_next);
    for (Real x0 : {0.25 * c.L, 0.5 * c.L, 0.75 * c.L}) {
      const Section s = section(sim.particles(), x0, 5 * c.dx);
      worst_depth = std::max(worst_depth, std::abs(s.depth / c.H - 1));
      worst_q = std::max(worst_q, std::abs(s.discharge / (c.U * c.H) - 1));
    }
    ++samples;
  }
  const Balance b1 = balance(sim);
  INFO("worst depth error " << worst_depth << ", worst discharge error " << worst_q << " over "
                            << samples << " samples; entered " << b1.entered << ", left " << b1.left
                            << ", " << b1.count << " inside");
  CHECK(worst_depth < 0.02);
  CHECK(worst_q < 0.02);
  CHECK(b1.entered > 0);
  CHECK(b1.count + b1.left - b1.entered == b0.count);  // exact
  CHECK(std::abs(b1.inside + b1.out - b1.in - b0.inside) <= 1e-12 * (b0.inside + b1.in));
}

TEST_CASE(
    "open boundaries: a restart is bit-exact through creation and removal, and 1 and 2 "
    "threads agree",
    "[open_boundary]") {
  const Channel c{.L = 0.5, .H = 0.1, .dx = 0.02, .U = 1.0};
  const Real t_save = 0.3, t_end = 0.6;  // about 15 columns enter before and after the save
  // Every particle's state, kind and group, and the counts of the inflow, in storage order.
  const auto state = [](const Simulation<2, CubicSpline<2>>& sim) {
    std::vector<Real> out;
    const auto& p = sim.particles();
    for (Index i = 0; i < p.size(); ++i)
      out.insert(out.end(), {p.x[i][0], p.x[i][1], p.v[i][0], p.v[i][1], p.rho[i], Real(p.kind[i]),
                             Real(p.group[i]), Real(p.id[i])});
    out.push_back(Real(sim.open_boundaries().counters()[0].entered));
    out.push_back(Real(p.next_id()));
    return out;
  };
  const auto run = [&](int threads, bool restart) {
    omp_set_num_threads(threads);
    auto sim = channel(c);
    const Index n0 = sim.particles().size();
    while (sim.time() < t_save) sim.step(t_save);
    if (!restart) {
      while (sim.time() < t_end) sim.step(t_end);
      // Every id once; the inflow's particles numbered on from the initial ones.
      const auto& p = sim.particles();
      std::vector<std::int32_t> ids(p.id.begin(), p.id.end());
      std::sort(ids.begin(), ids.end());
      CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
      CHECK(p.next_id() == n0 + sim.open_boundaries().counters()[0].entered);
      CHECK(ids.back() < p.next_id());
      return state(sim);
    }
    io::CheckpointData d;
    save_simulation(d, sim);
    auto resumed = channel(c);
    restore_simulation(d, resumed);
    while (resumed.time() < t_end) resumed.step(t_end);
    return state(resumed);
  };
  const int max_threads = omp_get_max_threads();
  const auto straight = run(1, false);
  CHECK(straight.back() > 0);        // particles were created
  CHECK(run(1, true) == straight);   // bit for bit
  CHECK(run(2, false) == straight);  // the same on 2 threads
  omp_set_num_threads(max_threads);
}

TEST_CASE("configs/open_channel.toml: timeseries.csv balances the fluid mass to round-off",
          "[open_boundary]") {
  const auto cfg = load_scene_config(std::string(SPH_SOURCE_DIR) + "/configs/open_channel.toml",
                                     {"time.end=1.0", "output.snapshots=false"});
  const std::string dir =
      (std::filesystem::temp_directory_path() / "sph_test_open_channel").string();
  std::filesystem::remove_all(dir);
  run_scene(cfg, RunOptions{.output_dir = dir, .progress = false});
  std::ifstream in(dir + "/timeseries.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t m = col("mass_water_kg_per_m"), mi = col("mass_in_water_kg_per_m"),
                    mo = col("mass_out_water_kg_per_m"), n = col("fluid_particles"),
                    ne = col("entered_particles"), nl = col("left_particles");
  Real m0 = -1, worst = 0, last_in = 0;
  long n0 = -1, rows = 0, count_errors = 0;
  for (std::string row; std::getline(in, row);) {
    std::vector<std::string> cells;
    for (std::stringstream ss(row); std::getline(ss, line, ',');) cells.push_back(line);
    const Real mass = std::stod(cells[m]), mass_in = std::stod(cells[mi]),
               mass_out = std::stod(cells[mo]);
    const long count = std::stol(cells[n]), entered = std::stol(cells[ne]),
               left = std::stol(cells[nl]);
    if (m0 < 0) {
      m0 = mass;
      n0 = count;
    }
    worst = std::max(worst, std::abs(mass + mass_out - mass_in - m0) / (m0 + mass_in));
    count_errors += count + left - entered != n0;
    last_in = mass_in;
    ++rows;
  }
  INFO(rows << " rows; worst relative mass balance " << worst << "; mass in " << last_in
            << " kg/m");
  CHECK(rows >= 20);
  CHECK(worst <= 1e-13);
  CHECK(count_errors == 0);
  // 1 s at U H rho0 = 100 kg/m/s (the lattice enters at U; rho0 dx^2 per particle)
  CHECK(last_in == Approx(100.0).epsilon(0.03));
  std::filesystem::remove_all(dir);
}
