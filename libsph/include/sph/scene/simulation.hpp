#pragma once
/// A running scene: particles, cell grid, kernel and model, advanced by the symplectic scheme or
/// the leapfrog ([numerics] integrator).
/// The step reads like the algorithm; every pass is a free function with one job.
#include <chrono>
#include <cmath>
#include <limits>
#include <sph/boundary/dummy_particles.hpp>
#include <sph/integrate/leapfrog.hpp>
#include <sph/integrate/symplectic.hpp>
#include <sph/integrate/time_step.hpp>
#include <sph/neighbors/cell_grid.hpp>
#include <sph/scene/builder.hpp>
#include <sph/terms/apparent_viscosity.hpp>
#include <sph/terms/continuity_momentum.hpp>
#include <sph/terms/equation_of_state.hpp>
#include <sph/terms/implicit_viscosity.hpp>
#include <sph/terms/turbulent_viscosity.hpp>
#include <sph/terms/viscous_stress.hpp>
#include <sph/terms/wall_distance.hpp>
#include <sph/terms/wall_function.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

/// Wall-clock seconds spent in each pass, accumulated over the run.
struct PassTimes {
  double grid = 0, sort = 0, boundary = 0, rheology = 0, stress = 0, rates = 0, integrate = 0,
         viscous_solve = 0, turbulence = 0;
  double total() const noexcept {
    return grid + sort + boundary + rheology + stress + rates + integrate + viscous_solve +
           turbulence;
  }
};

template <int D, class K>
class Simulation {
 public:
  /// A scene in C++: `fill(particles, model)` appends the particles (scene/lattice.hpp helps) to
  /// a store with the fields the model needs switched on.
  template <class Fill>
  Simulation(Model<D> model, const K& kernel, SimulationOptions<D> options, Fill&& fill)
      : opt_(std::move(options)),
        model_(std::move(model)),
        W_(kernel),
        open_(opt_.open_boundaries, opt_.domain_min[0], opt_.domain_max[0], model_.dx,
              model_.eos.size()),
        grid_(grid_min(opt_, open_), grid_max(opt_, open_), grid_support(kernel, model_),
              opt_.periodic_x, opt_.cells_per_support, opt_.skin * grid_support(kernel, model_)),
        t_(opt_.start_time) {
    static_assert(D == 2, "scenes are 2D");
    if (std::abs(kernel.h - model_.h) > 1e-12 * model_.h)
      throw std::invalid_argument(
          std::string("Simulation: kernel ") + K::name + " with h = " + std::to_string(kernel.h) +
          " m does not match the model's h = " + std::to_string(model_.h) + " m");
    enable_model_fields(model_, p_);
    if (leapfrog()) p_.enable_carried_rates();
    if (grid_.uses_list()) p_.enable_neighbor_list();
    if (model_.saturated_sediment())
      pore_ = PorePressureColumns<D>(opt_.domain_min[0], opt_.domain_max[0], model_.dx, model_.h);
    if (model_.turbulence.closure == Turbulence::mixing_length)
      distance_ = WallDistance<D>(grid_min(opt_, open_), grid_max(opt_, open_), model_.dx);
    fill(p_, static_cast<const Model<D>&>(model_));
    open_.fill(p_, model_.eos, -model_.gravity[1], t_);
    control_ = opt_.step;
    if (leapfrog()) control_.viscous_stability = Real(0.5);
    implicit_control_ = opt_.implicit;
    split_ = opt_.implicit_excess;
    for (std::size_t k = 0; k < model_.eos.size(); ++k)
      if (model_.is_implicit(static_cast<int>(k)))
        rho_implicit_ = std::min(rho_implicit_, model_.eos[k].rho0);
    gate_removed_.assign(opt_.gates.size(), false);
    remove_due_gates();
    grid_.update(p_);
    update_pressure(p_, model_);
  }

  /// A scene file's scene (its [discretisation] kernel and h must be `kernel`'s).
  Simulation(const SceneConfig& cfg, const K& kernel)
      : Simulation(make_model(checked_size(cfg)), kernel,
                   simulation_options(checked_kernel(cfg, kernel)),
                   [&cfg](Particles<D>& p, const Model<D>& m) { fill_particles(cfg, m, p); }) {}

  /// One step of the scene's integrator, clipped to end at `t_max` at the latest.
  void step(Real t_max) {
    if (leapfrog())
      leapfrog_step(t_max);
    else
      symplectic_step(t_max);
  }

  /// One symplectic step; dt from the rates at the start of the step, clipped to `t_max`.
  void symplectic_step(Real t_max) {
    remove_due_gates();
    prepare_neighbors(true);
    const bool implicit = model_.implicit();
    rates_of_step_start();
    limit_ = next_time_step(p_, model_, control_);
    const Real dt = std::min(limit_.dt, t_max - t_);
    const bool wall_rho = model_.boundary == BoundaryMethod::dynamic;
    timed(times_.integrate, [&] {
      save_state(p_);
      predict(p_, dt / 2, wall_rho);
      wrap();
    });
    // The cell grid keeps the bins of the step's start; a Verlet list must hold for x^(n+1/2).
    if (grid_.uses_list()) prepare_neighbors(false);
    compute_rates();
    if (implicit) timed(times_.viscous_solve, [&] { solve_viscous(dt); });
    timed(times_.integrate, [&] {
      if (implicit)  // the solved particles' new velocities are in p.v already
        correct(p_, dt, wall_rho,
                [this](Index i) SPH_INLINE { return implicitly_viscous(p_, model_, i); });
      else
        correct(p_, dt, wall_rho);
      wrap();
    });
    finish_step(dt);
  }

  /// One leapfrog step (integrate/leapfrog.hpp); dt from the rates the last step evaluated at
  /// its end state (the first step evaluates them first), clipped to `t_max`. The grid bins the
  /// drifted positions, so the evaluation's neighbour sets are exact.
  /// With implicit viscosity the implicit particles kick with a(n) + a_visc (the last solve's
  /// viscous acceleration) and take their new velocity from the backward-Euler solve of
  /// v' = v + dt/2 (a_E(n) + a_E(n+1)) + dt a_visc(v') instead of the second kick.
  void leapfrog_step(Real t_max) {
    remove_due_gates();
    const bool implicit = model_.implicit();
    if (!rates_carried_) {
      prepare_neighbors(false);
      rates_of_step_start();
      rates_carried_ = true;
    }
    limit_ = next_time_step(p_, model_, control_);
    const Real dt = std::min(limit_.dt, t_max - t_);
    const bool wall_rho = model_.boundary == BoundaryMethod::dynamic;
    timed(times_.integrate, [&] {
      kick_drift(p_, dt, wall_rho);
      wrap();
    });
    prepare_neighbors(true);
    if (implicit && split_) mu_carry_ = carried_viscosity();
    compute_rates();
    if (implicit)
      timed(times_.viscous_solve, [&] {
        leapfrog_viscous_start(dt);
        solve_viscous(dt);
      });
    timed(times_.integrate, [&] {
      if (implicit)
        kick(p_, dt, wall_rho,
             [this](Index i) SPH_INLINE { return implicitly_viscous(p_, model_, i); });
      else
        kick(p_, dt, wall_rho);
    });
    if (implicit) add_lagged_viscous_acceleration();  // the next kick's and dt's a(n+1)
    finish_step(dt);
  }

  /// Pressure from the EOS, wall state, [apparent viscosity], [viscous stress], then continuity
  /// and momentum.
  void compute_rates() {
    timed(times_.boundary, [&] {
      update_pressure(p_, model_);
      if (model_.evolving_h) update_smoothing_length(p_, model_);
      if (model_.boundary == BoundaryMethod::adami) dummy_wall_state(grid_, p_, W_, model_);
    });
    // The wall function's stress first: the Shields gate reads it, the pair pass its cut.
    const bool wall_function = model_.wall_function();
    const bool saturated = model_.saturated_sediment();
    // The bed's wall function reads the pore-pressure columns' bed surface (its normals).
    const bool pore_first = wall_function && model_.bed_wall_function && saturated;
    if (pore_first) timed(times_.rheology, [&] { pore_.update(p_, model_); });
    if (wall_function)
      timed(times_.turbulence, [&] {
        wall_function_stress(grid_, p_, W_, model_, wall_function_, pore_first ? &pore_ : nullptr);
      });
    const bool apparent = p_.has_apparent_viscosity();
    if (apparent)
      timed(times_.rheology, [&] {
        if (saturated && !pore_first) pore_.update(p_, model_);
        apparent_viscosity(grid_, p_, W_, model_, saturated ? &pore_ : nullptr);
      });
    if (model_.turbulence.on())
      timed(times_.turbulence, [&] {
        if (model_.turbulence.closure == Turbulence::mixing_length)
          distance_.update(p_, model_, wall_distance_);
        turbulent_viscosity(grid_, p_, W_, model_, wall_distance_);
      });
    if (p_.has_stress()) timed(times_.stress, [&] { viscous_stress(grid_, p_, W_, model_); });
    timed(times_.rates, [&] {
      const bool general = pair_pass_is_general(model_, p_.has_stress());
      const Real* side = wall_function && model_.bed_wall_function && apparent
                             ? wall_function_.side.data()
                             : nullptr;
      const auto rates = [&]<bool Apparent, bool Evolving>() {
        if (general)
          continuity_and_momentum<Apparent, Evolving, true>(grid_, p_, W_, model_, mu_carry_,
                                                            &pair_workspace_, side);
        else
          continuity_and_momentum<Apparent, Evolving, false>(grid_, p_, W_, model_, mu_carry_,
                                                             &pair_workspace_, side);
      };
      const bool evolving = model_.evolving_h;
      if (apparent && evolving)
        rates.template operator()<true, true>();
      else if (apparent)
        rates.template operator()<true, false>();
      else if (evolving)
        rates.template operator()<false, true>();
      else
        rates.template operator()<false, false>();
    });
    if (wall_function)
      timed(times_.turbulence,
            [&] { add_wall_function_force(grid_, p_, W_, model_, wall_function_); });
  }

  /// The rough walls' log-law stress of the last evaluation (terms/wall_function.hpp).
  const WallFunctionState<D>& wall_function() const noexcept { return wall_function_; }
  /// The wall distance of every particle at the last evaluation [m] (mixing length only).
  const std::vector<Real>& wall_distance() const noexcept { return wall_distance_; }

  /// The implicit viscous solve of the last step (scenes with an implicit phase).
  const ViscousSolveStats& viscous_solve() const noexcept { return last_solve_; }
  /// The implicit viscous solves of the run so far (restart state).
  const ViscousTotals& viscous_totals() const noexcept { return totals_; }
  void restore_viscous_totals(const ViscousTotals& t) noexcept { totals_ = t; }

  Particles<D>& particles() noexcept { return p_; }
  const Particles<D>& particles() const noexcept { return p_; }
  const CellGrid<D>& grid() const noexcept { return grid_; }
  const Model<D>& model() const noexcept { return model_; }
  const SimulationOptions<D>& options() const noexcept { return opt_; }
  const K& kernel() const noexcept { return W_; }
  /// The pore-pressure columns of the last evaluation (scenes with a saturated sediment bed).
  const PorePressureColumns<D>& pore_pressure() const noexcept { return pore_; }
  Real time() const noexcept { return t_; }
  Real last_dt() const noexcept { return dt_; }
  DtLimit last_limit() const noexcept { return limit_.limit; }
  long steps() const noexcept { return steps_; }
  const PassTimes& pass_times() const noexcept { return times_; }
  /// The open boundaries and what they have let through (restart state: counters()).
  const OpenBoundaries<D>& open_boundaries() const noexcept { return open_; }
  void restore_open_boundaries(std::vector<OpenBoundaryCounters> c) {
    open_.restore_counters(std::move(c));
  }
  /// Which [[gates]] have been removed (restart).
  const std::vector<bool>& gates_removed() const noexcept { return gate_removed_; }
  /// The dt limit of the last step, unclipped by the end time [s] (restart).
  Real last_limit_dt() const noexcept { return limit_.dt; }
  /// Restart: the clock and gate state of a checkpoint. The particles are restored through their
  /// registry beforehand; the next step() bins and sorts them as an uninterrupted run would.
  void restore_clock(Real t, Real dt, long steps, StepLimit limit, std::vector<bool> gates) {
    if (gates.size() != gate_removed_.size())
      throw std::invalid_argument("Simulation::restore_clock: " + std::to_string(gates.size()) +
                                  " gates, the scene has " + std::to_string(gate_removed_.size()));
    t_ = t;
    dt_ = dt;
    steps_ = steps;
    limit_ = limit;
    gate_removed_ = std::move(gates);
    // The leapfrog's rates of the saved state are restored with the particles.
    rates_carried_ = leapfrog() && steps > 0;
    // The Verlet list the saved run had, from the restored reference state.
    if (grid_.uses_list()) grid_.restore_list(p_);
  }
  /// How often the Verlet list was (re)built ([neighbors] skin > 0; 0 without one).
  long list_builds() const noexcept { return list_builds_; }
  bool leapfrog() const noexcept { return opt_.integrator == Integrator::leapfrog; }
  /// Pair interactions (i, j) with r < support in the current configuration (diagnostic, slow).
  long count_pairs() const {
    long c = 0;
    for (Index i = 0; i < p_.size(); ++i)
      grid_.for_each_neighbor(p_.x, i, [&](Index, const Vec<D>&, Real) { ++c; });
    return c;
  }

 private:
  /// A scene too large for this machine's memory fails here, before the grid or a particle is
  /// allocated (check_scene_fits: the particle count and the memory it would need).
  static const SceneConfig& checked_size(const SceneConfig& cfg) {
    check_scene_fits(cfg);
    return cfg;
  }
  /// The scene's kernel must be K (its h is checked against the model's by the constructor).
  static const SceneConfig& checked_kernel(const SceneConfig& cfg, const K&) {
    if (cfg.discretisation.kernel != K::name)
      throw std::invalid_argument(std::string("Simulation: kernel ") + K::name +
                                  " does not match the scene's " + cfg.discretisation.kernel);
    return cfg;
  }
  /// The neighbour grid covers the domain and the open boundaries' buffers outside it.
  static Vec<D> grid_min(const SimulationOptions<D>& o, const OpenBoundaries<D>& ob) {
    Vec<D> lo = o.domain_min;
    lo[0] -= ob.reach(0);
    return lo;
  }
  static Vec<D> grid_max(const SimulationOptions<D>& o, const OpenBoundaries<D>& ob) {
    Vec<D> hi = o.domain_max;
    hi[0] += ob.reach(1);
    return hi;
  }
  void finish_step(Real dt) {
    t_ += dt;
    dt_ = dt;
    ++steps_;
    open_.update(p_, model_.eos, -model_.gravity[1], t_, dt);
    // A Verlet list stays exact for the end state too (diagnostics read it between steps).
    if (grid_.uses_list()) prepare_neighbors(true);
  }
  /// The support the grid searches [m]: the kernel's, or its largest with an evolving h.
  static Real grid_support(const K& kernel, const Model<D>& model) {
    return kernel.support() * (model.evolving_h ? Model<D>::h_ratio_max : 1);
  }
  /// Makes the neighbour search exact for the positions now. The cell grid bins them, and
  /// re-sorts the storage when `may_sort` and [neighbors] sort_interval says so; a Verlet list
  /// ([neighbors] skin) is rebuilt only once it has gone stale, re-sorting when `may_sort`
  /// (never between a step's save of its start state and its corrector; its check, binning,
  /// sort and gather all count as grid time).
  void prepare_neighbors(bool may_sort) {
    if (!grid_.uses_list()) {
      timed(times_.grid, [&] { grid_.bin(p_.x); });
      // Between re-sorts the grid reaches the particles through its index list ([neighbors]).
      if (may_sort && steps_ % opt_.sort_interval == 0)
        timed(times_.sort, [&] { grid_.reorder(p_); });
      return;
    }
    timed(times_.grid, [&] { list_builds_ += grid_.refresh_list(p_, may_sort) ? 1 : 0; });
  }
  void wrap() {
    if (opt_.periodic_x) wrap_periodic_x(p_, opt_.domain_min[0], grid_.period_x());
  }
  void remove_due_gates() {
    for (std::size_t k = 0; k < opt_.gates.size(); ++k) {
      if (gate_removed_[k] || t_ < opt_.gates[k].remove_time) continue;
      const std::int32_t g = opt_.gates[k].group;
      p_.erase_if([&](Index i) { return p_.group[i] == g; });
      gate_removed_[k] = true;
    }
  }
  /// viscous_integration = "implicit_excess": the pair viscosity [Pa s] the explicit pass can
  /// carry at this step, 2 C_v h^2 rho0 / dt_a: the pair viscosity 2 eta of a phase at the
  /// explicit limit eta = C_v h^2 rho0 / dt_a, with dt_a the fixed step or the acoustic limit
  /// C_cfl h / (c_max + |v|_max) of the state now (the step cannot exceed it) and rho0 the
  /// lightest implicit phase's. The pair viscosity above it goes to the implicit solve.
  Real carried_viscosity() const {
    const Real dt_a = control_.fixed ? control_.dt_fixed
                                     : acoustic_limit(fluid_maxima(p_, model_), model_.h, control_);
    return 2 * control_.viscous_stability * control_.viscous * model_.h * model_.h * rho_implicit_ /
           dt_a;
  }
  /// The rates a step starts from: [the viscosity the explicit pass carries,] the evaluation,
  /// [the implicit particles' lagged viscous acceleration].
  void rates_of_step_start() {
    const bool implicit = model_.implicit();
    if (implicit && split_) mu_carry_ = carried_viscosity();
    compute_rates();
    if (implicit) add_lagged_viscous_acceleration();
  }
  /// The predictor's viscous term of the implicit particles: the viscous acceleration of the
  /// last solve (zero at the start), so that v* = v + dt/2 (a(n) + a_visc).
  void add_lagged_viscous_acceleration() {
    const Index n = p_.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      if (implicitly_viscous(p_, model_, i)) p_.a[i] += p_.a_visc[i];
  }
  /// The leapfrog's implicit particles: the solve starts from v~ = v0 + dt a (terms/
  /// implicit_viscosity.hpp), so v0 becomes v^h - dt/2 (a_visc + a_E(n+1)), which makes v~ =
  /// v + dt/2 (a_E(n) + a_E(n+1)): the first kick's lagged viscous part is replaced by the solve.
  void leapfrog_viscous_start(Real dt) {
    const Index n = p_.size();
    const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      if (implicitly_viscous(p_, model_, i)) p_.v0[i] -= half * (p_.a_visc[i] + p_.a[i]);
  }
  /// The backward-Euler viscous solve of the corrector, with `picard_updates` re-evaluations of
  /// the apparent viscosity at the solved velocity.
  void solve_viscous(Real dt) {
    last_solve_ = implicit_.solve(grid_, p_, W_, model_, dt, implicit_control_, mu_carry_);
    for (int k = 0; k < implicit_control_.picard_updates && p_.has_apparent_viscosity(); ++k) {
      timed(times_.rheology, [&] {
        apparent_viscosity(grid_, p_, W_, model_, model_.saturated_sediment() ? &pore_ : nullptr);
      });
      const int before = last_solve_.iterations;
      last_solve_ = implicit_.solve(grid_, p_, W_, model_, dt, implicit_control_, mu_carry_);
      last_solve_.iterations += before;
    }
    totals_.add(last_solve_);
  }
  template <class F>
  void timed(double& acc, F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    acc += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  SimulationOptions<D> opt_;
  Model<D> model_;
  K W_;
  Particles<D> p_;
  OpenBoundaries<D> open_;
  CellGrid<D> grid_;
  PorePressureColumns<D> pore_;
  PairWorkspace pair_workspace_;     ///< the pair pass's neighbour records
  WallDistance<D> distance_;         ///< the mixing length's distance transform
  std::vector<Real> wall_distance_;  ///< [m] per particle, from distance_
  WallFunctionState<D> wall_function_;
  TimeStepControl control_;
  StepLimit limit_{0, DtLimit::cfl};
  Real t_ = 0, dt_ = 0;
  long steps_ = 0;
  std::vector<bool> gate_removed_;
  PassTimes times_;
  ImplicitViscosity<D> implicit_;
  ImplicitViscosityControl implicit_control_;
  ViscousSolveStats last_solve_;
  ViscousTotals totals_;
  bool split_ = false;          ///< viscous_integration = "implicit_excess"
  Real mu_carry_ = 0;           ///< [Pa s] see carried_viscosity
  bool rates_carried_ = false;  ///< leapfrog: p.a and p.drho hold the rates of the current state
  long list_builds_ = 0;        ///< Verlet list (re)builds after the constructor's
  Real rho_implicit_ = std::numeric_limits<Real>::infinity();  ///< lightest implicit rho0
};

}  // namespace sph
