#pragma once
/// What a Simulation needs besides its model, kernel and particles: the box, the neighbour
/// search, the step control and the gates.
#include <cstdint>
#include <sph/boundary/open_boundary.hpp>
#include <sph/core/types.hpp>
#include <sph/integrate/time_step.hpp>
#include <sph/integrate/viscous_solve_stats.hpp>
#include <string>
#include <vector>

namespace sph {

/// Wall particles of one group removed once t >= remove_time (a dam-break gate).
struct TimedRemoval {
  std::int32_t group = 0;
  Real remove_time = 0;  ///< [s]
};

/// What a Simulation needs besides its model, kernel and particles. A scene file fills it
/// (simulation_options); a code that builds its scene in C++ fills it itself.
template <int D>
struct SimulationOptions {
  Vec<D> domain_min = Vec<D>::Zero(), domain_max = Vec<D>::Ones();  ///< [m] the particles' box
  bool periodic_x = false;    ///< wrap particles and neighbours across x
  int cells_per_support = 1;  ///< neighbour cells per kernel support, [1, 3]
  int sort_interval = 1;      ///< [steps] between Morton re-sorts of the storage
  /// [-] Verlet-list skin as a fraction of the kernel support (0: the cell grid every step).
  Real skin = 0.2;
  Real start_time = 0;                             ///< [s]
  Integrator integrator = Integrator::symplectic;  ///< two evaluations per step, or leapfrog's one
  TimeStepControl step;                            ///< fixed or adaptive dt and its factors
  ImplicitViscosityControl implicit;  ///< the implicit viscous solve (model.implicit_viscous)
  bool implicit_excess = false;  ///< implicit only for the viscosity the explicit step cannot carry
  std::vector<TimedRemoval> gates;
  /// Inflow and outflow boundaries on the x sides of the domain (boundary/open_boundary.hpp).
  std::vector<OpenBoundarySpec> open_boundaries;
  /// What a checkpoint must match to resume this simulation (a scene: its physics_json).
  std::string identity;
};

}  // namespace sph
