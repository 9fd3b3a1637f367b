#pragma once
/// Turning a validated SceneConfig into particles and a Model (2D scenes).
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/lattice.hpp>
#include <sph/scene/simulation_options.hpp>

namespace sph {

/// The Model a scene describes: per-phase Tait EOS and viscosity, gravity, h, options.
Model<2> make_model(const SceneConfig& cfg);

/// Fills blocks, tank and rectangle walls and gates through scene/lattice.hpp (particles at
/// min + (k + 1/2) dx, mass rho dx^2). Group ids: blocks 0..B-1, walls B..B+W-1, gates B+W.. .
void fill_particles(const SceneConfig& cfg, const Model<2>& model, Particles<2>& p);

/// About how many particles fill_particles makes, counted from the lattices without making them
/// (blocks without their holes, every wall and gate; open-boundary buffers not included).
double estimated_particle_count(const SceneConfig& cfg);

/// Peak memory per particle of a run [B]: 468-472 B measured at 1-2 x 10^6 particles with the
/// Verlet list and the pair records (docs/performance.md), rounded up.
inline constexpr double kBytesPerParticle = 500;

/// The memory this machine has available now [B]: MemAvailable of /proc/meminfo, else the
/// physical memory, else infinity (no check).
double available_memory_bytes();

/// Throws ConfigError, naming the scene's source and discretisation.dx, when `particles` at
/// kBytesPerParticle would need more than `available` bytes: a scene too large for the machine
/// fails before it allocates, with the particle count and the memory it would need (the
/// Simulation's scene constructor calls it first).
void check_scene_fits(const SceneConfig& cfg, double particles, double available);

/// The same for this machine: the scene's estimated_particle_count against
/// available_memory_bytes(), the check every app makes before it writes anything.
void check_scene_fits(const SceneConfig& cfg);

/// The options a validated scene describes (domain, [neighbors], [numerics] step and solve
/// control, [[gates]], its physics_json as the checkpoint identity).
SimulationOptions<2> simulation_options(const SceneConfig& cfg);

/// Group id of gate k in a scene.
inline std::int32_t gate_group(const SceneConfig& cfg, std::size_t k) {
  return static_cast<std::int32_t>(cfg.blocks.size() + cfg.walls.size() + k);
}

/// Group id of the buffer particles of open boundary k (an [[open_boundaries]] entry).
inline std::int32_t open_boundary_group(const SceneConfig& cfg, std::size_t k) {
  return static_cast<std::int32_t>(cfg.blocks.size() + cfg.walls.size() + cfg.gates.size() + k);
}

/// Group id of wall k (a [[walls]] entry) in a scene.
inline std::int32_t wall_group(const SceneConfig& cfg, std::size_t k) {
  return static_cast<std::int32_t>(cfg.blocks.size() + k);
}

/// Number of wall layers of a tank: its `layers`, or enough to cover the kernel support.
int tank_layers(const SceneConfig& cfg, const WallConfig& w);

}  // namespace sph
