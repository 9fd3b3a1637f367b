#pragma once
/// Turning a validated SceneConfig into particles and a Model (2D scenes).
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>
#include <sph/scene/config.hpp>

namespace sph {

/// The Model a scene describes: per-phase Tait EOS and viscosity, gravity, h, options.
Model<2> make_model(const SceneConfig& cfg);

/// Fills blocks (fluid, on a dx lattice at min + (k + 1/2) dx, density hydrostatic below the
/// block top if asked, mass rho dx^2), tank and rectangle walls and gates (walls, mass rho0 dx^2).
/// Group ids: blocks 0..B-1, walls B..B+W-1, gates B+W.. .
void fill_particles(const SceneConfig& cfg, const Model<2>& model, Particles<2>& p);

/// Group id of gate k in a scene.
inline std::int32_t gate_group(const SceneConfig& cfg, std::size_t k) {
  return static_cast<std::int32_t>(cfg.blocks.size() + cfg.walls.size() + k);
}

/// Group id of wall k (a [[walls]] entry) in a scene.
inline std::int32_t wall_group(const SceneConfig& cfg, std::size_t k) {
  return static_cast<std::int32_t>(cfg.blocks.size() + k);
}

/// Number of wall layers of a tank: its `layers`, or enough to cover the kernel support.
int tank_layers(const SceneConfig& cfg, const WallConfig& w);

}  // namespace sph
