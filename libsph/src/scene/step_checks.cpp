// The [checks] after every step (see sph/scene/step_checks.hpp).
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <sph/io/hdf5_snapshot.hpp>
#include <sph/scene/step_checks.hpp>

namespace sph {

namespace {

/// The particle that sets the CFL (largest |v|) or force (largest |a|) limit.
Index limiting_particle(const Particles<2>& p, DtLimit limit) {
  Index best = -1;
  Real top = -1;
  for (Index i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const Real q = limit == DtLimit::force ? p.a[i].squaredNorm() : p.v[i].squaredNorm();
    if (q > top) {
      top = q;
      best = i;
    }
  }
  return best;
}

}  // namespace

StepChecks::StepChecks(const SceneConfig& cfg, std::string dir, std::string program)
    : cfg_(cfg), dir_(std::move(dir)), program_(std::move(program)) {
  lim_.density_min = cfg.checks.density_min;
  lim_.density_max = cfg.checks.density_max;
  lim_.lo = cfg.domain.min;
  lim_.hi = cfg.domain.max;
  lim_.periodic_x = cfg.domain.periodic_x;
  lim_.wall_tolerance = cfg.checks.wall_tolerance * cfg.discretisation.dx;
  lim_.t_ref = cfg.time.start;
}

std::string StepChecks::describe(const Particles<2>& p, Index i) const {
  const int ph = p.phase[i];
  const std::string phase =
      ph >= 0 && ph < static_cast<int>(cfg_.phases.size()) ? cfg_.phases[ph].name : "?";
  return fmt::format(
      "particle {} (row {} of failed_state.h5, id {}; {}, phase {}, group {}) at x = ({:.6g}, "
      "{:.6g}) m, v = ({:.4g}, {:.4g}) m/s, rho = {:.6g} kg/m^3",
      i, i, p.id[i],
      p.is_fluid(i)  ? "fluid"
      : p.is_wall(i) ? "wall"
                     : "buffer",
      phase, p.group[i], p.x[i][0], p.x[i][1], p.v[i][0], p.v[i][1], p.rho[i]);
}

void StepChecks::fail(const Particles<2>& p, const StepState& s, RunFolder& folder,
                      const std::string& what) const {
  const std::string path = (std::filesystem::path(dir_) / "failed_state.h5").string();
  io::write_snapshot(path, s.time, s.step, p.size(), p.registry().output_views(),
                     cfg_.phase_names());
  const std::string msg = fmt::format(
      "numerical failure at step {}, t = {:.9g} s (last dt = {:.4g} s, limited by {}): {}; the "
      "state is in {}",
      s.step, s.time, s.dt, to_string(s.limit), what, path);
  folder.update_record([&](io::JsonObject& run) { run.set("failure", msg); });
  throw NumericalFailure(msg);
}

void StepChecks::after_step(Particles<2>& p, const Model<2>& model, const StepState& s,
                            Real limit_dt, RunFolder& folder, Index initial_fluid) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& c = cfg_.checks;
  const HealthReport h = check_health(p, model, lim_, s.time);
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (h.non_finite >= 0)
    fail(p, s, folder, "NaN or Inf in the state or rates of " + describe(p, h.non_finite));
  if (h.wall >= 0)
    fail(p, s, folder,
         fmt::format("wall {} is more than checks.wall_tolerance = {} dx from its prescribed "
                     "path (start position + velocity x time)",
                     describe(p, h.wall), c.wall_tolerance));
  if (h.density >= 0)
    fail(p, s, folder,
         fmt::format("density of {} outside [checks.density_min, checks.density_max] = [{}, {}] "
                     "rho0 ({} kg/m^3)",
                     describe(p, h.density), c.density_min, c.density_max,
                     model.eos[p.phase[h.density]].rho0));
  if (!s.viscous.converged)
    fail(p, s, folder,
         fmt::format("the implicit viscous solve did not converge: relative residual {:.3g} after "
                     "{} iterations (numerics.viscous_tolerance = {}, "
                     "numerics.viscous_max_iterations = {}) over {} particles; the largest "
                     "residual at {}",
                     s.viscous.residual, s.viscous.iterations, cfg_.numerics.viscous_tolerance,
                     cfg_.numerics.viscous_max_iterations, s.viscous.unknowns,
                     s.viscous.worst >= 0 ? describe(p, s.viscous.worst) : std::string("?")));
  const bool remove = c.outside == OutsideAction::remove;
  if (h.outside >= 0 && !remove)
    fail(p, s, folder,
         fmt::format("{} fluid particle(s) left the domain [{}, {}] x [{}, {}] m, the first {} "
                     "(checks.outside = \"remove\" removes them instead)",
                     h.outside_count, lim_.lo[0], lim_.hi[0], lim_.lo[1], lim_.hi[1],
                     describe(p, h.outside)));
  if (!(limit_dt >= c.dt_min && limit_dt > 0)) {  // NaN fails both
    const Index k = limiting_particle(p, s.limit);
    const bool named = k >= 0 && (s.limit == DtLimit::cfl || s.limit == DtLimit::force);
    fail(p, s, folder,
         fmt::format("time step {:.4g} s (limited by {}) is below checks.dt_min = {} s{}", limit_dt,
                     to_string(s.limit), c.dt_min,
                     named ? fmt::format("; the limiting {}: {}",
                                         s.limit == DtLimit::force ? "acceleration" : "speed",
                                         describe(p, k))
                           : std::string()));
  }
  if (h.outside_count == 0) return;
  Removals& r = folder.removals();
  p.erase_if([&](Index i) {
    if (!p.is_fluid(i) || !outside_domain<2>(p.x[i], lim_)) return false;
    const Vec2& x = p.x[i];
    const bool px = lim_.periodic_x;
    const int side = !px && x[0] < lim_.lo[0]   ? 0
                     : !px && x[0] > lim_.hi[0] ? 1
                     : x[1] < lim_.lo[1]        ? 2
                                                : 3;
    ++r.by_side[side];
    r.mass[p.phase[i]] += p.m[i];
    return true;
  });
  const Real frac = Real(r.total()) / Real(std::max<Index>(initial_fluid, 1));
  if (frac > c.max_removed_fraction)
    fail(p, s, folder,
         fmt::format("{} of {} fluid particles ({:.3g}%) have left the domain and been removed, "
                     "more than checks.max_removed_fraction = {}",
                     r.total(), initial_fluid, 100 * frac, c.max_removed_fraction));
  if (frac >= warn_fraction_) {
    fmt::print(stderr,
               "{}: warning: {} fluid particles ({:.3g}% of {}) removed by t = {:.6g} s (through "
               "x_min {}, x_max {}, y_min {}, y_max {})\n",
               program_, r.total(), 100 * frac, initial_fluid, s.time, r.by_side[0], r.by_side[1],
               r.by_side[2], r.by_side[3]);
    while (warn_fraction_ <= frac) warn_fraction_ *= 10;
  }
}

}  // namespace sph
