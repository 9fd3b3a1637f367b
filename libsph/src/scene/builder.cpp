// Scene filling: particles on a dx lattice from the validated SceneConfig.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sph/core/error.hpp>
#include <sph/scene/builder.hpp>
#include <stdexcept>
#include <string>

namespace sph {

int tank_layers(const SceneConfig& cfg, const WallConfig& w) {
  return tank_layers(cfg.h(), cfg.discretisation.dx, w.layers);
}

namespace {

/// Per phase, 1 if viscous_integration = "implicit" treats it: every hbp phase (its cap sets the
/// explicit step), and a Newtonian phase whose explicit viscous step C_v h^2 / nu is below the
/// acoustic one C_cfl h / c0 of the fastest phase (docs/theory.md section 13).
std::vector<Real> implicit_phases(const SceneConfig& cfg, const Model<2>& m) {
  std::vector<Real> f(cfg.phases.size(), 0);
  if (!cfg.numerics.implicit_viscosity()) return f;
  Real c0 = 0;
  for (const auto& e : m.eos) c0 = std::max(c0, e.c0);
  const Real dt_cfl = cfg.numerics.cfl * m.h / c0;
  for (std::size_t k = 0; k < cfg.phases.size(); ++k) {
    const Real nu = m.mu[k] / m.eos[k].rho0;
    const bool stiff = nu > 0 && cfg.numerics.viscous_factor * m.h * m.h / nu < dt_cfl;
    f[k] = m.rheology[k].per_particle() || stiff ? 1 : 0;
  }
  return f;
}

}  // namespace

Model<2> make_model(const SceneConfig& cfg) {
  Model<2> m;
  for (const auto& ph : cfg.phases) {
    m.eos.emplace_back(ph.rho0, ph.c0);
    m.mu.push_back(ph.dynamic_viscosity);
    PhaseRheology r;
    r.law = rheology_from_config(ph);
    m.rheology.push_back(r);
  }
  m.gravity = cfg.gravity;
  m.h = cfg.h();
  m.dx = cfg.discretisation.dx;
  m.evolving_h = cfg.discretisation.evolving_h;
  // The first Newtonian phase fills the pores of every sediment bed (docs/theory.md section 11).
  for (std::size_t k = 0; k < cfg.phases.size() && m.pore_phase < 0; ++k)
    if (cfg.phases[k].rheology == "newtonian") m.pore_phase = static_cast<int>(k);
  const Real rho_pore = m.pore_phase >= 0 ? cfg.phases[m.pore_phase].rho0 : 0;
  const Real g = std::abs(cfg.gravity[1]);
  for (std::size_t k = 0; k < cfg.phases.size(); ++k) {
    const PhaseConfig& ph = cfg.phases[k];
    PhaseRheology& r = m.rheology[k];
    if (!r.per_particle()) continue;
    r.porosity = ph.porosity;
    r.p_eff_floor = ph.effective_pressure_floor * m.dx * std::max(ph.rho0 - rho_pore, Real(0)) * g;
    r.suspension = r.suspends() && m.pore_phase >= 0 && ph.suspension_viscosity == "vand" &&
                   ph.suspension_fraction > 0;
    r.suspension_fraction = ph.suspension_fraction;
    if (m.pore_phase >= 0) r.vand.mu_fluid = cfg.phases[m.pore_phase].dynamic_viscosity;
    r.bed_roughness = Real(2.5) * ph.grain_diameter;
    r.shields = ph.erosion_threshold == "shields" && m.pore_phase >= 0;
    if (r.shields)
      r.shields_threshold = ShieldsThreshold::make(
          ph.grain_diameter, ph.rho0, ph.porosity, rho_pore,
          cfg.phases[m.pore_phase].dynamic_viscosity / rho_pore, g, ph.critical_shields);
  }
  m.diffusion = cfg.numerics.density_diffusion;
  m.delta = cfg.numerics.delta;
  m.alpha_av = cfg.numerics.artificial_viscosity;
  m.viscosity = cfg.numerics.viscosity_operator;
  m.boundary = cfg.numerics.boundary;
  m.pore_surface = cfg.numerics.pore_surface;
  m.implicit_viscous = implicit_phases(cfg, m);
  m.bed_wall_function = cfg.numerics.bed_shear == BedShear::wall_function;
  m.turbulence.closure = cfg.numerics.turbulence;
  m.turbulence.sps = {cfg.numerics.smagorinsky_constant, m.dx};
  Real depth = 0;  // the deepest block of a Newtonian phase (water) [m]
  for (const auto& b : cfg.blocks) {
    const int k = cfg.phase_index(b.phase);
    if (k >= 0 && m.is_newtonian(k)) depth = std::max(depth, b.max[1] - b.min[1]);
  }
  m.turbulence.mixing.length_max =
      cfg.numerics.mixing_length_max > 0 ? cfg.numerics.mixing_length_max : Real(0.09) * depth;
  for (std::size_t k = 0; k < cfg.walls.size(); ++k)
    if (cfg.walls[k].roughness > 0) {
      const auto g = static_cast<std::size_t>(wall_group(cfg, k));
      if (m.wall_roughness.size() <= g) m.wall_roughness.resize(g + 1, 0);
      m.wall_roughness[g] = cfg.walls[k].roughness;
    }
  return m;
}

SimulationOptions<2> simulation_options(const SceneConfig& cfg) {
  SimulationOptions<2> o;
  o.domain_min = cfg.domain.min;
  o.domain_max = cfg.domain.max;
  o.periodic_x = cfg.domain.periodic_x;
  o.cells_per_support = cfg.neighbors.cells_per_support;
  o.sort_interval = cfg.neighbors.sort_interval;
  o.skin = cfg.neighbors.skin;
  o.start_time = cfg.time.start;
  o.step.fixed = cfg.numerics.time_step == TimeStepMode::fixed;
  o.step.dt_fixed = cfg.numerics.dt;
  o.step.cfl = cfg.numerics.cfl;
  o.step.force = cfg.numerics.force_factor;
  o.step.viscous = cfg.numerics.viscous_factor;
  o.integrator = cfg.numerics.integrator;
  o.implicit.tolerance = cfg.numerics.viscous_tolerance;
  o.implicit.max_iterations = cfg.numerics.viscous_max_iterations;
  o.implicit.picard_updates = cfg.numerics.viscous_picard_updates;
  o.implicit_excess = cfg.numerics.viscous_integration == ViscousIntegration::implicit_excess;
  for (std::size_t k = 0; k < cfg.gates.size(); ++k)
    o.gates.push_back({gate_group(cfg, k), cfg.gates[k].remove_time});
  for (std::size_t k = 0; k < cfg.open_boundaries.size(); ++k) {
    const OpenBoundaryConfig& b = cfg.open_boundaries[k];
    o.open_boundaries.push_back({.type = b.type,
                                 .side = b.side,
                                 .from = b.from,
                                 .to = b.to,
                                 .layers = b.layers,
                                 .velocity = b.velocity,
                                 .depth = b.depth,
                                 .phase = cfg.phase_index(b.phase),
                                 .group = open_boundary_group(cfg, k)});
  }
  o.identity = cfg.physics_json;
  return o;
}

namespace {

double rectangle_points(const Vec2& lo, const Vec2& hi, Real dx) {
  return lattice_points(lo[0], hi[0], dx) * lattice_points(lo[1], hi[1], dx);
}

}  // namespace

double estimated_particle_count(const SceneConfig& cfg) {
  const Real dx = cfg.discretisation.dx;
  const Real pi = std::acos(Real(-1));
  double n = 0;
  for (const auto& b : cfg.blocks) n += rectangle_points(b.min, b.max, dx);
  for (const auto& w : cfg.walls) {
    const int layers = tank_layers(cfg, w);
    if (w.shape == WallShape::rectangle) {
      n += rectangle_points(w.min, w.max, dx);
    } else if (w.shape == WallShape::circle) {
      n += std::min(2 * pi * w.radius * layers / dx, pi * w.radius * w.radius / (dx * dx) + 1);
    } else {  // a tank: the outer box less the fluid box
      const Real t = layers * dx;
      const Real side = cfg.domain.periodic_x ? 0 : t;
      const Vec2 lo(w.min[0] - side, w.min[1] - t);
      const Vec2 hi(w.max[0] + side, w.max[1] + (w.open_top ? 0 : t));
      n += std::max(0.0, rectangle_points(lo, hi, dx) - rectangle_points(w.min, w.max, dx));
    }
  }
  for (const auto& g : cfg.gates) n += rectangle_points(g.min, g.max, dx);
  return n;
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return static_cast<double>(pages) * static_cast<double>(page);
  return std::numeric_limits<double>::infinity();
}

void check_scene_fits(const SceneConfig& cfg, double particles, double available) {
  const double need = particles * kBytesPerParticle;
  if (need <= available) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "%.3g m makes about %.3g particles, which need about %.3g GB of memory (%.0f B "
                "per particle); this machine has %.3g GB available. Raise discretisation.dx (the "
                "memory grows as dx^-2) or make the scene smaller",
                cfg.discretisation.dx, particles, need / 1e9, kBytesPerParticle, available / 1e9);
  throw ConfigError(cfg.source, "discretisation.dx", text);
}

void check_scene_fits(const SceneConfig& cfg) {
  check_scene_fits(cfg, estimated_particle_count(cfg), available_memory_bytes());
}

void fill_particles(const SceneConfig& cfg, const Model<2>& model, Particles<2>& p) {
  std::vector<FluidBlock> blocks;
  for (const auto& b : cfg.blocks) {
    const int ph = cfg.phase_index(b.phase);
    if (ph < 0) throw std::invalid_argument("block phase '" + b.phase + "' is not defined");
    blocks.push_back({ph, b.min, b.max, b.velocity, b.hydrostatic});
  }
  // A circle wall cuts its disc and a gap of dx/2 out of the blocks: the fluid next to it starts
  // at least dx/2 from its surface, dx from its outer ring, as next to a rectangle.
  std::vector<Disc> holes;
  for (const auto& w : cfg.walls)
    if (w.shape == WallShape::circle)
      holes.push_back({w.center, w.radius + cfg.discretisation.dx / 2});
  add_fluid_blocks(p, model, blocks, 0, holes);
  perturb_fluid_positions(p, cfg.discretisation.perturbation * cfg.discretisation.dx,
                          static_cast<std::uint64_t>(cfg.discretisation.perturbation_seed));
  for (std::size_t k = 0; k < cfg.walls.size(); ++k) {
    const WallConfig& w = cfg.walls[k];
    if (w.shape == WallShape::rectangle)
      add_wall_rectangle(p, model, w.min, w.max, w.velocity, wall_group(cfg, k));
    else if (w.shape == WallShape::circle)
      add_wall_circle(p, model, w.center, w.radius, w.layers, w.velocity, wall_group(cfg, k));
    else
      add_tank(p, model, {w.min, w.max, w.layers, w.open_top, w.velocity}, cfg.domain.periodic_x,
               wall_group(cfg, k));
  }
  for (std::size_t k = 0; k < cfg.gates.size(); ++k)
    add_wall_rectangle(p, model, cfg.gates[k].min, cfg.gates[k].max, Vec2::Zero(),
                       gate_group(cfg, k));
}

}  // namespace sph
