// Particles on a dx lattice: fluid blocks, tanks, wall rectangles, circles (scene/lattice.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/scene/lattice.hpp>

namespace sph {

namespace {

/// lattice_points as an int: the fill loops' count.
int lattice_count(Real lo, Real hi, Real dx) {
  return static_cast<int>(lattice_points(lo, hi, dx));
}

/// Walls take the first phase as their reference (density of dummy particles, EOS inverse).
constexpr std::int32_t kWallPhase = 0;

/// One wall particle with the geometry of the no-slip extrapolation: the unit normal of the
/// nearest wall surface (pointing into the fluid) and the particle's depth behind it.
void add_wall(Particles<2>& p, const Model<2>& model, const Vec2& x, const Vec2& v,
              std::int32_t group, const Vec2& normal, Real depth) {
  const Real rho_w = model.eos[kWallPhase].rho0;
  p.push_back(x, v, rho_w, rho_w * model.dx * model.dx, kWallPhase, Kind::wall, group);
  if (p.has_wall_velocity()) {
    p.wall_normal.back() = normal;
    p.wall_depth.back() = depth;
  }
}

}  // namespace

void enable_model_fields(const Model<2>& model, Particles<2>& p) {
  if (model.viscous() && model.viscosity == ViscosityOperator::strain_rate) p.enable_stress();
  if (model.turbulence.on()) p.enable_apparent_viscosity(FieldRole::persistent);
  if (model.non_newtonian()) p.enable_apparent_viscosity();
  if (model.wall_function()) p.enable_bed_shear();
  for (std::size_t k = 0; k < model.rheology.size(); ++k)
    if (model.is_sediment(static_cast<int>(k))) p.enable_effective_pressure();
  if (model.boundary == BoundaryMethod::adami) p.enable_wall_velocity();
  if (model.evolving_h) p.enable_smoothing_length();
  if (model.implicit()) p.enable_implicit_viscosity();
}

void add_fluid_blocks(Particles<2>& p, const Model<2>& model, const std::vector<FluidBlock>& blocks,
                      std::int32_t first_group, const std::vector<Disc>& holes) {
  auto in_hole = [&](const Vec2& x) {
    return std::any_of(holes.begin(), holes.end(),
                       [&](const Disc& d) { return (x - d.center).norm() < d.radius; });
  };
  const Real dx = model.dx;
  const Real area = dx * dx;
  const Real gy = -model.gravity[1];  // downward gravity magnitude [m/s^2]
  std::int32_t group = first_group;
  for (const auto& b : blocks) {
    const Tait& eos = model.eos.at(static_cast<std::size_t>(b.phase));
    const int nx = lattice_count(b.min[0], b.max[0], dx),
              ny = lattice_count(b.min[1], b.max[1], dx);
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < nx; ++kx) {
        const Vec2 x(b.min[0] + (kx + 0.5) * dx, b.min[1] + (ky + 0.5) * dx);
        if (in_hole(x)) continue;
        Real rho = eos.rho0;
        // Hydrostatic start (downward gravity only): p = rho0 g (y_top - y) plus the weight of
        // the blocks stacked above in the same column (water over a bed), rho from the EOS.
        if (b.hydrostatic && gy > 0) {
          Real p_h = eos.rho0 * gy * (b.max[1] - x[1]);
          for (const auto& o : blocks) {
            if (&o == &b || x[0] < o.min[0] || x[0] > o.max[0] || o.min[1] < b.max[1] - 1e-9)
              continue;
            p_h += model.eos[static_cast<std::size_t>(o.phase)].rho0 * gy * (o.max[1] - o.min[1]);
          }
          rho = eos.density(p_h);
        }
        p.push_back(x, b.velocity, rho, rho * area, b.phase, Kind::fluid, group);
      }
    ++group;
  }
}

void add_tank(Particles<2>& p, const Model<2>& model, const TankWalls& w, bool periodic_x,
              std::int32_t group) {
  const Real dx = model.dx;
  // Lattice points of the outer box that are not inside the inner box.
  const Real t = tank_layers(model.h, dx, w.layers) * dx;
  const bool sides = !periodic_x;
  const Vec2 lo(w.min[0] - (sides ? t : 0), w.min[1] - t);
  const Vec2 hi(w.max[0] + (sides ? t : 0), w.max[1] + (w.open_top ? 0 : t));
  const int nx = lattice_count(lo[0], hi[0], dx), ny = lattice_count(lo[1], hi[1], dx);
  for (int ky = 0; ky < ny; ++ky)
    for (int kx = 0; kx < nx; ++kx) {
      const Vec2 x(lo[0] + (kx + 0.5) * dx, lo[1] + (ky + 0.5) * dx);
      const bool in_x = x[0] > w.min[0] && x[0] < w.max[0];
      const bool in_y = x[1] > w.min[1] && (w.open_top || x[1] < w.max[1]);
      if (in_x && in_y) continue;
      // Outside the fluid box: the nearest point of the box is on the wall surface.
      const Vec2 top(w.max[0], w.open_top ? std::numeric_limits<Real>::max() : w.max[1]);
      const Vec2 nearest = x.cwiseMax(w.min).cwiseMin(top);
      const Real d = (nearest - x).norm();
      const Vec2 n = d > 0 ? Vec2((nearest - x) / d) : Vec2(0, 1);
      add_wall(p, model, x, w.velocity, group, n, d);
    }
}

void add_wall_rectangle(Particles<2>& p, const Model<2>& model, const Vec2& min, const Vec2& max,
                        const Vec2& velocity, std::int32_t group) {
  const Real dx = model.dx;
  const int nx = lattice_count(min[0], max[0], dx), ny = lattice_count(min[1], max[1], dx);
  const Vec2 normal[4] = {Vec2(-1, 0), Vec2(1, 0), Vec2(0, -1), Vec2(0, 1)};
  for (int ky = 0; ky < ny; ++ky)
    for (int kx = 0; kx < nx; ++kx) {
      const Vec2 x(min[0] + (kx + 0.5) * dx, min[1] + (ky + 0.5) * dx);
      // Inside a solid rectangle: the nearest face is the surface.
      const Real dist[4] = {x[0] - min[0], max[0] - x[0], x[1] - min[1], max[1] - x[1]};
      int k = 0;
      for (int q = 1; q < 4; ++q)
        if (dist[q] < dist[k]) k = q;
      add_wall(p, model, x, velocity, group, normal[k], dist[k]);
    }
}

void add_wall_circle(Particles<2>& p, const Model<2>& model, const Vec2& center, Real radius,
                     int layers, const Vec2& velocity, std::int32_t group) {
  const Real dx = model.dx;
  const Real pi = std::acos(Real(-1));
  const int n = tank_layers(model.h, dx, layers);
  for (int k = 0; k < n; ++k) {
    const Real r = radius - (k + 0.5) * dx;
    if (r <= dx / 4) {  // the rest of the disc: one particle at the centre
      add_wall(p, model, center, velocity, group, Vec2(0, 1), radius);
      break;
    }
    const int m = std::max(1, static_cast<int>(std::lround(2 * pi * r / dx)));
    const Real turn = k % 2 == 1 ? Real(0.5) : Real(0);
    for (int j = 0; j < m; ++j) {
      const Real a = 2 * pi * (j + turn) / m;
      const Vec2 e(std::cos(a), std::sin(a));
      add_wall(p, model, center + r * e, velocity, group, e, radius - r);
    }
  }
}

namespace {
/// SplitMix64 (Steele, Lea & Flood 2014): a well-mixed 64-bit hash of a counter.
std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
/// A uniform number in [-1, 1) from the top 53 bits of a hash.
Real symmetric_unit(std::uint64_t h) {
  return 2 * static_cast<Real>(h >> 11) * (Real(1) / static_cast<Real>(1ULL << 53)) - 1;
}
}  // namespace

void perturb_fluid_positions(Particles<2>& p, Real amplitude, std::uint64_t seed) {
  if (amplitude <= 0) return;
  const std::uint64_t base = splitmix64(seed);
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const std::uint64_t k = base ^ (2 * static_cast<std::uint64_t>(i));
    p.x[i][0] += amplitude * symmetric_unit(splitmix64(k));
    p.x[i][1] += amplitude * symmetric_unit(splitmix64(k + 1));
  }
}

}  // namespace sph
