// Scene filling: particles on a dx lattice from the validated SceneConfig.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/scene/builder.hpp>
#include <stdexcept>

namespace sph {

namespace {

DensityDiffusion diffusion_of(const std::string& s) {
  if (s == "fourtakas") return DensityDiffusion::fourtakas;
  if (s == "molteni_colagrossi") return DensityDiffusion::molteni_colagrossi;
  return DensityDiffusion::none;
}

/// Lattice points lo + (k + 1/2) dx inside [lo, hi] (a half-open count, robust to round-off).
int lattice_count(Real lo, Real hi, Real dx) {
  return std::max(0, static_cast<int>(std::floor((hi - lo) / dx + 1e-9)));
}

}  // namespace

int tank_layers(const SceneConfig& cfg, const WallConfig& w) {
  if (w.layers > 0) return w.layers;
  return static_cast<int>(std::ceil(2 * cfg.h() / cfg.discretisation.dx - 1e-9));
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
  }
  m.diffusion = diffusion_of(cfg.numerics.density_diffusion);
  m.delta = cfg.numerics.delta;
  m.alpha_av = cfg.numerics.artificial_viscosity;
  m.viscosity = cfg.numerics.viscosity_operator == "morris" ? ViscosityOperator::morris
                                                            : ViscosityOperator::strain_rate;
  m.boundary = cfg.numerics.boundary == "dynamic" ? BoundaryMethod::dynamic : BoundaryMethod::adami;
  m.implicit_viscous = implicit_phases(cfg, m);
  return m;
}

void fill_particles(const SceneConfig& cfg, const Model<2>& model, Particles<2>& p) {
  const Real dx = cfg.discretisation.dx;
  const Real area = dx * dx;
  const Real gy = -cfg.gravity[1];  // downward gravity magnitude [m/s^2]
  std::int32_t group = 0;
  for (const auto& b : cfg.blocks) {
    const int ph = cfg.phase_index(b.phase);
    if (ph < 0) throw std::invalid_argument("block phase '" + b.phase + "' is not defined");
    const Tait& eos = model.eos[ph];
    const int nx = lattice_count(b.min[0], b.max[0], dx),
              ny = lattice_count(b.min[1], b.max[1], dx);
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < nx; ++kx) {
        const Vec2 x(b.min[0] + (kx + 0.5) * dx, b.min[1] + (ky + 0.5) * dx);
        Real rho = eos.rho0;
        // Hydrostatic start (downward gravity only): p = rho0 g (y_top - y) plus the weight of
        // the blocks stacked above in the same column (water over a bed), rho from the EOS.
        if (b.hydrostatic && gy > 0) {
          Real p_h = eos.rho0 * gy * (b.max[1] - x[1]);
          for (const auto& o : cfg.blocks) {
            if (&o == &b || x[0] < o.min[0] || x[0] > o.max[0] || o.min[1] < b.max[1] - 1e-9)
              continue;
            p_h += cfg.phases[cfg.phase_index(o.phase)].rho0 * gy * (o.max[1] - o.min[1]);
          }
          rho = eos.density(p_h);
        }
        p.push_back(x, b.velocity, rho, rho * area, ph, Kind::fluid, group);
      }
    ++group;
  }
  // Walls take the first phase as their reference (density of dummy particles, EOS inverse).
  const std::int32_t wall_phase = 0;
  const Real rho_w = model.eos[wall_phase].rho0;
  // Wall geometry for the no-slip extrapolation: the unit normal of the nearest wall surface
  // (pointing into the fluid) and the particle's depth behind it.
  auto add_wall = [&](const Vec2& x, const Vec2& v, std::int32_t g, const Vec2& normal,
                      Real depth) {
    p.push_back(x, v, rho_w, rho_w * area, wall_phase, Kind::wall, g);
    if (p.has_wall_velocity()) {
      p.wall_normal.back() = normal;
      p.wall_depth.back() = depth;
    }
  };
  // Inside a solid rectangle: the nearest face is the surface.
  auto solid_surface = [](const Vec2& x, const Vec2& lo, const Vec2& hi, Vec2& n, Real& d) {
    const Real dist[4] = {x[0] - lo[0], hi[0] - x[0], x[1] - lo[1], hi[1] - x[1]};
    const Vec2 normal[4] = {Vec2(-1, 0), Vec2(1, 0), Vec2(0, -1), Vec2(0, 1)};
    int k = 0;
    for (int q = 1; q < 4; ++q)
      if (dist[q] < dist[k]) k = q;
    n = normal[k];
    d = dist[k];
  };
  Vec2 n;
  Real d;
  for (const auto& w : cfg.walls) {
    if (w.shape == "rectangle") {
      const int nx = lattice_count(w.min[0], w.max[0], dx),
                ny = lattice_count(w.min[1], w.max[1], dx);
      for (int ky = 0; ky < ny; ++ky)
        for (int kx = 0; kx < nx; ++kx) {
          const Vec2 x(w.min[0] + (kx + 0.5) * dx, w.min[1] + (ky + 0.5) * dx);
          solid_surface(x, w.min, w.max, n, d);
          add_wall(x, w.velocity, group, n, d);
        }
    } else {  // tank: lattice points of the outer box that are not inside the inner box
      const Real t = tank_layers(cfg, w) * dx;
      const bool sides = !cfg.domain.periodic_x;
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
          d = (nearest - x).norm();
          n = d > 0 ? Vec2((nearest - x) / d) : Vec2(0, 1);
          add_wall(x, w.velocity, group, n, d);
        }
    }
    ++group;
  }
  for (const auto& g : cfg.gates) {
    const int nx = lattice_count(g.min[0], g.max[0], dx),
              ny = lattice_count(g.min[1], g.max[1], dx);
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < nx; ++kx) {
        const Vec2 x(g.min[0] + (kx + 0.5) * dx, g.min[1] + (ky + 0.5) * dx);
        solid_surface(x, g.min, g.max, n, d);
        add_wall(x, Vec2::Zero(), group, n, d);
      }
    ++group;
  }
}

}  // namespace sph
