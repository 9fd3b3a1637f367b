#pragma once
/// What the implicit viscous solve (terms/implicit_viscosity.hpp) reports: per step, and summed
/// over a run (timeseries.csv and run.json, docs/config.md).
#include <sph/core/types.hpp>

namespace sph {

/// The settings of the implicit solve ([numerics] viscous_* keys, docs/config.md).
struct ImplicitViscosityControl {
  Real tolerance = 1e-6;     ///< [-] relative mass-weighted residual
  int max_iterations = 500;  ///< BiCGStab iterations before the solve counts as failed
  int picard_updates = 0;    ///< re-evaluations of the apparent viscosity at the solved velocity
};

/// The outcome of one step's solve (or of none: iterations 0, converged).
struct ViscousSolveStats {
  int iterations = 0;     ///< BiCGStab iterations (all solves of the step)
  Real residual = 0;      ///< [-] final relative residual
  bool converged = true;  ///< residual <= tolerance within max_iterations
  Index unknowns = 0;     ///< particles in the solve
  Index worst = -1;       ///< particle with the largest residual when not converged
};

/// Sums over a run (restart state).
struct ViscousTotals {
  long solves = 0;      ///< steps with a solve
  long iterations = 0;  ///< BiCGStab iterations
  int max_iterations = 0;
  void add(const ViscousSolveStats& s) noexcept {
    ++solves;
    iterations += s.iterations;
    if (s.iterations > max_iterations) max_iterations = s.iterations;
  }
};

}  // namespace sph
