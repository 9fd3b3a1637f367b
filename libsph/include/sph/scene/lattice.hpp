#pragma once
/// Particles on a dx lattice, for codes that build a scene in C++: fluid blocks (hydrostatic if
/// asked, with circular holes), tanks, solid wall rectangles and circular walls (pipes). A scene
/// file's [[blocks]], [[walls]] and [[gates]] are filled by exactly these (scene/builder.hpp), so
/// both ways give the same particles.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sph/model/model.hpp>
#include <sph/particles/particles.hpp>
#include <vector>

namespace sph {

/// A rectangle of fluid of one phase, particles at min + (k + 1/2) dx.
struct FluidBlock {
  int phase = 0;              ///< index into the model's phases
  Vec2 min{0, 0}, max{0, 0};  ///< [m]
  Vec2 velocity{0, 0};        ///< [m/s]
  /// Density from the hydrostatic pressure below the block top, plus the weight of the blocks
  /// of the same list stacked above it (water over a bed); rho from the phase's EOS.
  bool hydrostatic = true;
};

/// A box of wall particles `layers` thick around the fluid-side extent min..max.
struct TankWalls {
  Vec2 min{0, 0}, max{0, 0};  ///< [m] inner (fluid-side) extent
  int layers = 0;             ///< [-] thickness in particles; 0 = enough to cover the support 2h
  bool open_top = true;       ///< no lid
  Vec2 velocity{0, 0};        ///< [m/s] prescribed wall velocity
};

/// A Particles store with the fields `model` needs (stress, apparent viscosity, wall geometry,
/// ...) switched on. Fill it before the Simulation takes it, or let the Simulation call a filler.
void enable_model_fields(const Model<2>& model, Particles<2>& p);

/// A disc [m]: a hole that fluid blocks leave out (a pipe's wall and the gap of dx/2 around it).
struct Disc {
  Vec2 center{0, 0};
  Real radius = 0;
};

/// Appends the blocks in order; block k gets group first_group + k. Lattice points strictly
/// inside one of the `holes` are left out.
void add_fluid_blocks(Particles<2>& p, const Model<2>& model, const std::vector<FluidBlock>& blocks,
                      std::int32_t first_group = 0, const std::vector<Disc>& holes = {});

/// Lattice points lo + (k + 1/2) dx inside [lo, hi] (a half-open count, robust to round-off),
/// in double: a scene's dx may ask for more points than an int holds (estimated_particle_count).
inline double lattice_points(Real lo, Real hi, Real dx) {
  return std::max(0.0, std::floor((hi - lo) / dx + 1e-9));
}

/// Wall layers of a tank: `layers`, or the fewest of spacing dx that cover the support 2h [m].
inline int tank_layers(Real h, Real dx, int layers) {
  return layers > 0 ? layers : static_cast<int>(std::ceil(2 * h / dx - 1e-9));
}

/// Appends a tank's wall particles (no side walls if periodic_x) with group `group`. Walls take
/// phase 0 as their reference (density, EOS inverse).
void add_tank(Particles<2>& p, const Model<2>& model, const TankWalls& tank, bool periodic_x,
              std::int32_t group);

/// Appends a filled rectangle of wall particles (a deck, a gate) with group `group`.
void add_wall_rectangle(Particles<2>& p, const Model<2>& model, const Vec2& min, const Vec2& max,
                        const Vec2& velocity, std::int32_t group);

/// Appends a circular wall (a pipe) of surface radius `radius` [m] around `center` [m]: `layers`
/// concentric rings (0: enough to cover the support 2h) at radii radius - (k + 1/2) dx, k = 0, 1,
/// ..., each with round(2 pi r / dx) particles evenly spaced (odd rings turned by half a spacing),
/// so each particle stands for about dx^2 of the annulus; rings that would lie within dx/4 of the
/// centre are replaced by one particle at the centre. Normal: radial, out of the disc; depth:
/// radius - r. The fluid next to it is cut back to radius + dx/2 (add_fluid_blocks' holes).
void add_wall_circle(Particles<2>& p, const Model<2>& model, const Vec2& center, Real radius,
                     int layers, const Vec2& velocity, std::int32_t group);

/// Moves every fluid particle by an offset drawn uniformly from [-amplitude, amplitude]^2 [m],
/// a function of (seed, particle index) only (SplitMix64), so a seed gives the same offsets on
/// every machine and thread count. The members of an ensemble differ by the seed; an amplitude
/// far below dx leaves the lattice's density and pressure consistent to O(amplitude / dx).
void perturb_fluid_positions(Particles<2>& p, Real amplitude, std::uint64_t seed);

}  // namespace sph
