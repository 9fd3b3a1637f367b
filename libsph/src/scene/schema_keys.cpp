// The scene schema's keys outside [phases.NAME]: the top level, [domain] to [numerics],
// [[open_boundaries]] and [output] to [neighbors] (schema.hpp); the shapes ([[blocks]], [[walls]],
// [[gates]]) are in schema_shape_keys.cpp.
#include "schema.hpp"

namespace sph::config_detail {

using K = KeyType;

namespace {

/// An open boundary's velocity or depth as read: a constant, a table of [time, value] pairs,
/// "table" (filled from the CSV file once the whole entry is read) or "extrapolate".
BoundaryHistory history_of(const KeyValue& v) {
  if (const Real* x = std::get_if<Real>(&v)) return BoundaryHistory::constant(*x);
  if (const auto* pairs = std::get_if<std::vector<Vec2>>(&v)) {
    std::vector<Real> t, values;
    for (const Vec2& q : *pairs) {
      t.push_back(q.x());
      values.push_back(q.y());
    }
    return BoundaryHistory::table(std::move(t), std::move(values));
  }
  BoundaryHistory h;
  if (std::get<std::string>(v) == "table") h.mode = BoundaryHistory::Mode::table;
  return h;
}

}  // namespace

std::vector<KeySpec> keys_before_phases() {
  using N = NumericsConfig;
  return {
      {.table = "",
       .name = "title",
       .type = K::string,
       .def = std::string(),
       .meaning = "a name for the case, copied to the outputs",
       .store = to(&SceneConfig::title)},
      // [domain]
      {.table = "domain",
       .name = "min",
       .type = K::vec2,
       .unit = "m",
       .meaning = "lower-left corner of the box particles live in",
       .store = to(&DomainConfig::min)},
      {.table = "domain",
       .name = "max",
       .type = K::vec2,
       .unit = "m",
       .meaning = "upper-right corner",
       .doc_allowed = "each component > `min`",
       .store = to(&DomainConfig::max)},
      {.table = "domain",
       .name = "periodic_x",
       .type = K::boolean,
       .def = false,
       .meaning = "wrap particles and neighbours across x = min.x / max.x",
       .store = to(&DomainConfig::periodic_x)},
      // [time]
      {.table = "time",
       .name = "start",
       .unit = "s",
       .def = 0.0,
       .range = any_value(),
       .meaning = "start time; settle with t < 0 and remove gates at t = 0",
       .doc_allowed = "any (may be negative)",
       .store = to(&TimeConfig::start)},
      {.table = "time",
       .name = "end",
       .unit = "s",
       .meaning = "end time",
       .doc_allowed = "> `start`",
       .store = to(&TimeConfig::end),
       .range_of =
           [](const SceneConfig& c, const void*) {
             return Range{Bound{c.time.start, false, "(time.start)"}, {}};
           }},
      {.table = "time",
       .name = "output_interval",
       .unit = "s",
       .def = 0.1,
       .range = above(0),
       .meaning = "simulated time between snapshots",
       .store = to(&TimeConfig::output_interval)},
      {.table = "time",
       .name = "timeseries_interval",
       .unit = "s",
       .def = 0.0,
       .range = at_least(0),
       .meaning = "simulated time between `timeseries.csv` rows; 0 = every step",
       .store = to(&TimeConfig::timeseries_interval)},
      {.table = "time",
       .name = "progress_interval",
       .unit = "s",
       .def = 5.0,
       .range = above(0),
       .meaning = "wall-clock time between progress lines",
       .doc_unit = "s (wall time)",
       .store = to(&TimeConfig::progress_interval)},
      // [gravity]
      {.table = "gravity",
       .name = "g",
       .type = K::vec2,
       .unit = "m/s^2",
       .def = Vec2(0, -9.81),
       .meaning = "body acceleration",
       .doc_allowed = "each component in [-1000, 1000]",
       .store = to(&SceneConfig::gravity)},
      // [discretisation]
      {.table = "discretisation",
       .name = "dx",
       .unit = "m",
       .meaning = "initial particle spacing",
       .doc_allowed = "> 0 and < the smallest domain extent min(max - min)",
       .store = to(&DiscretisationConfig::dx),
       .range_of =
           [](const SceneConfig& c, const void*) {
             const Real extent = (c.domain.max - c.domain.min).minCoeff();
             return Range{Bound{0, false, {}},
                          Bound{extent, false, "(the smallest domain extent)"}};
           }},
      {.table = "discretisation",
       .name = "h_over_dx",
       .def = 1.3,
       .range = closed(0.9, 3.0),
       .meaning = "smoothing length h = h_over_dx * dx",
       .store = to(&DiscretisationConfig::h_over_dx)},
      {.table = "discretisation",
       .name = "kernel",
       .type = K::choice,
       .choices = {"cubic_spline", "wendland_c2"},
       .meaning = "smoothing kernel: the seed's cubic spline (eq. 3), or Wendland C2 (use "
                  "h_over_dx >= 2 with it: docs/theory.md)",
       .store = to(&DiscretisationConfig::kernel)},
      {.table = "discretisation",
       .name = "evolving_h",
       .type = K::boolean,
       .def = false,
       .meaning = "per-particle h_i = h (rho0 / rho_i)^(1/D), clamped to [h/1.1, 1.1 h], pairs "
                  "at (h_i + h_j)/2 (the seed's eq. 4 in its consistent form; theory.md section "
                  "1); written to snapshots as `h`",
       .store = to(&DiscretisationConfig::evolving_h)},
      {.table = "discretisation",
       .name = "perturbation",
       .unit = "dx",
       .def = 0.0,
       .range = closed(0.0, 0.1),
       .meaning = "initial fluid positions moved by a seeded uniform random offset of up to this "
                  "fraction of dx in each direction (an ensemble's members: perturbation_seed); "
                  "0: the lattice as it is",
       .store = to(&DiscretisationConfig::perturbation)},
      {.table = "discretisation",
       .name = "perturbation_seed",
       .type = K::integer,
       .def = 0,
       .lo = 0,
       .hi = 1000000,
       .meaning = "seed of the initial perturbation: each seed gives other offsets, the same on "
                  "every machine and thread count",
       .store = to(&DiscretisationConfig::perturbation_seed)},
      // [numerics]
      {.table = "numerics",
       .name = "integrator",
       .type = K::choice,
       .choices = choices_of<Integrator>(),
       .meaning = "time integrator: the symplectic position Verlet (two force evaluations per "
                  "step) or the kick-drift-kick leapfrog (one: about half the wall time per "
                  "simulated second; its explicit viscous dt limit is halved). docs/theory.md "
                  "section 6, accuracy in docs/performance.md",
       .store = to_method(&N::integrator)},
      {.table = "numerics",
       .name = "time_step",
       .type = K::choice,
       .choices = choices_of<TimeStepMode>(),
       .meaning = "time-step control",
       .store = to_method(&N::time_step)},
      {.table = "numerics",
       .name = "dt",
       .unit = "s",
       .def = 1e-5,
       .range = left_open(0, 1),
       .meaning = "the step when `time_step = \"fixed\"`; checked but unused when adaptive",
       .store = to(&N::dt)},
      {.table = "numerics",
       .name = "cfl",
       .def = 0.2,
       .range = left_open(0, 1),
       .meaning = "acoustic CFL number",
       .store = to(&N::cfl)},
      {.table = "numerics",
       .name = "force_factor",
       .def = 0.25,
       .range = left_open(0, 1),
       .meaning = "dt <= force_factor * sqrt(h / max\\|a\\|)",
       .store = to(&N::force_factor)},
      {.table = "numerics",
       .name = "viscous_factor",
       .def = 0.125,
       .range = left_open(0, 0.5),
       .meaning = "dt <= viscous_factor * h^2 / max nu",
       .store = to(&N::viscous_factor)},
      {.table = "numerics",
       .name = "density_diffusion",
       .type = K::choice,
       .choices = choices_of<DensityDiffusion>(),
       .meaning = "density-diffusion term",
       .store = to_method(&N::density_diffusion)},
      {.table = "numerics",
       .name = "delta",
       .def = 0.1,
       .range = closed(0, 1),
       .meaning = "density-diffusion coefficient",
       .store = to(&N::delta)},
      {.table = "numerics",
       .name = "artificial_viscosity",
       .def = 0.0,
       .range = closed(0, 10),
       .meaning = "Monaghan alpha; 0 = off",
       .store = to(&N::artificial_viscosity)},
      {.table = "numerics",
       .name = "viscosity_operator",
       .type = K::choice,
       .choices = choices_of<ViscosityOperator>(),
       .meaning = "discretisation of the Newtonian stress of eq. 9: Morris et al. (1997) "
                  "Laplacian, or the divergence of the SPH strain-rate stress of eqs. 10-11 "
                  "(docs/theory.md)",
       .store = to_method(&N::viscosity_operator)},
      {.table = "numerics",
       .name = "boundary",
       .type = K::choice,
       .choices = choices_of<BoundaryMethod>(),
       .meaning = "wall model: dummy particles (Adami) or dynamic boundary conditions",
       .store = to_method(&N::boundary)},
      {.table = "numerics",
       .name = "viscous_integration",
       .type = K::choice,
       .choices = choices_of<ViscousIntegration>(),
       .meaning =
           "the viscous term of the stiff phases (every `hbp` phase; a Newtonian phase whose "
           "explicit viscous step is below the acoustic one): explicit (their cap sets dt), "
           "backward Euler with a BiCGStab solve (`\"implicit\"`), or explicit up to the "
           "viscosity the step carries and backward Euler for the excess (`\"implicit_excess\"`, "
           "the measured better choice); needs `viscosity_operator = \"morris\"`; a yield-stress "
           "flow that starts and stops quickly (a collapsing column) needs `cfl` about 0.05 for "
           "its deposit to dx level (docs/validation.md, \"Implicit viscosity\"). docs/theory.md "
           "section 13",
       .store = to_method(&N::viscous_integration)},
      {.table = "numerics",
       .name = "viscous_tolerance",
       .def = 1e-6,
       .range = left_open(0, 0.1),
       .meaning = "implicit solve: relative mass-weighted residual at which it has converged",
       .store = to(&N::viscous_tolerance)},
      {.table = "numerics",
       .name = "viscous_max_iterations",
       .type = K::integer,
       .def = 500,
       .lo = 1,
       .hi = 100000,
       .meaning = "implicit solve: BiCGStab iterations after which the run fails (exit 6, "
                  "naming the particle with the largest residual)",
       .store = to(&N::viscous_max_iterations)},
      {.table = "numerics",
       .name = "viscous_picard_updates",
       .type = K::integer,
       .def = 0,
       .lo = 0,
       .hi = 5,
       .meaning = "implicit solve: re-evaluations of the apparent viscosity at the solved "
                  "velocity per step",
       .store = to(&N::viscous_picard_updates)},
      {.table = "numerics",
       .name = "pore_surface",
       .type = K::choice,
       .choices = choices_of<PoreSurface>(),
       .meaning = "the bed surface of the column pore-pressure model (scenes with sediment in "
                  "pore water): the top of each column's contiguous bed, grains above a gap of "
                  "1.5 dx (suspended) not counted, or the highest sediment grain of the column "
                  "(the model before issue 14). docs/theory.md section 11",
       .store = to_method(&N::pore_surface)},
      {.table = "numerics",
       .name = "turbulence",
       .type = K::choice,
       .choices = choices_of<Turbulence>(),
       .meaning = "eddy viscosity of the Newtonian phases: none (laminar), Smagorinsky's "
                  "sub-particle-scale closure nu_t = (C_s dx)^2 \\|S\\| (Dalrymple & Rogers "
                  "2006), or the mixing length nu_t = min(kappa d, l_max)^2 \\|S\\| with d the "
                  "distance to the nearest wall or bed. docs/theory.md section 15",
       .store = to_method(&N::turbulence)},
      {.table = "numerics",
       .name = "smagorinsky_constant",
       .def = 0.12,
       .range = left_open(0, 1),
       .meaning = "C_s of `turbulence = \"sps\"`",
       .store = to(&N::smagorinsky_constant)},
      {.table = "numerics",
       .name = "mixing_length_max",
       .unit = "m",
       .def = 0.0,
       .range = closed(0, 1e3),
       .meaning = "the cap l_max of the mixing length kappa d (`turbulence = \"mixing_length\"`); "
                  "0: 0.09 times the depth of the deepest block of a Newtonian phase",
       .store = to(&N::mixing_length_max)},
      {.table = "numerics",
       .name = "bed_shear",
       .type = K::choice,
       .choices = choices_of<BedShear>(),
       .meaning = "the shear stress the water exerts on a saturated sediment bed: the pair "
                  "viscosity across the interface (laminar), or the rough-wall log law at the "
                  "bed surface with k_s = 2.5 `grain_diameter`, applied to the surface grains and "
                  "opposite on the water (it replaces the pair viscosity between water and bed; "
                  "needs `viscosity_operator = \"morris\"`). docs/theory.md section 15",
       .store = to_method(&N::bed_shear)},
  };
}

std::vector<KeySpec> keys_after_phases() {
  std::vector<KeySpec> k = shape_keys();
  std::vector<KeySpec> more = {
      // [[open_boundaries]]
      {.table = "open_boundaries",
       .name = "type",
       .type = K::choice,
       .choices = choices_of<OpenBoundaryType>(),
       .meaning = "water enters (at the set velocity and depth) or leaves",
       .store = to_method(&OpenBoundaryConfig::type)},
      {.table = "open_boundaries",
       .name = "side",
       .type = K::choice,
       .choices = {"x_min", "x_max"},
       .meaning = "the side of the domain it lies on: x = `domain.min` or `domain.max` x",
       .store =
           [](void* s, const KeyValue& v) {
             static_cast<OpenBoundaryConfig*>(s)->side =
                 std::get<std::string>(v) == "x_max" ? 1 : 0;
           }},
      {.table = "open_boundaries",
       .name = "from",
       .unit = "m",
       .range = any_value(),
       .meaning = "lower end of the segment along y; depths are measured above it",
       .doc_allowed = ">= `domain.min` y",
       .store = to(&OpenBoundaryConfig::from)},
      {.table = "open_boundaries",
       .name = "to",
       .unit = "m",
       .range = any_value(),
       .meaning = "upper end of the segment along y",
       .doc_allowed = "> `from`, <= `domain.max` y",
       .store = to(&OpenBoundaryConfig::to)},
      {.table = "open_boundaries",
       .name = "layers",
       .type = K::integer,
       .def = 0,
       .lo = 0,
       .hi = 20,
       .note = " (0: enough layers to cover the kernel support 2h)",
       .meaning = "buffer thickness outside the side in particle layers; 0 = enough to cover the "
                  "kernel support 2h",
       .store = to(&OpenBoundaryConfig::layers)},
      {.table = "open_boundaries",
       .name = "velocity",
       .type = K::number_or_word,
       .unit = "m/s",
       .range = any_value(),
       .choices = {"extrapolate", "table"},
       .meaning = "normal velocity along the flow (into the domain at an inflow): a constant, "
                  "[time, value] pairs, the `velocity_m_per_s` column of `table`, or from the "
                  "fluid (zero gradient)",
       .doc_allowed = "a number or pairs (an inflow: >= 0), `\"extrapolate\"` (not at an "
                      "inflow), `\"table\"`",
       .store =
           [](void* s, const KeyValue& v) {
             static_cast<OpenBoundaryConfig*>(s)->velocity = history_of(v);
           }},
      {.table = "open_boundaries",
       .name = "depth",
       .type = K::number_or_word,
       .unit = "m",
       .range = above(0),
       .choices = {"extrapolate", "table"},
       .meaning = "water depth above `from`, which sets the buffer's surface and hydrostatic "
                  "pressure: a constant, [time, value] pairs, the `depth_m` column of `table`, "
                  "or none (the outflow holds the pressure from the density)",
       .doc_allowed = "a number or pairs > 0 with `from` + depth <= `to`, `\"extrapolate\"` "
                      "(not at an inflow), `\"table\"`",
       .store =
           [](void* s, const KeyValue& v) {
             static_cast<OpenBoundaryConfig*>(s)->depth = history_of(v);
           }},
      {.table = "open_boundaries",
       .name = "table",
       .type = K::string,
       .def = std::string(),
       .meaning = "CSV file (relative to the scene file) with columns `time_s`, `depth_m`, "
                  "`velocity_m_per_s`, times strictly increasing, interpolated linearly and held "
                  "beyond its ends; read where `velocity` or `depth` is `\"table\"`",
       .doc_allowed = "a readable CSV file",
       .store = to(&OpenBoundaryConfig::table)},
      {.table = "open_boundaries",
       .name = "phase",
       .type = K::string,
       .def = std::string(),
       .meaning = "the Newtonian phase that flows through; \"\" = the first Newtonian phase",
       .doc_allowed = "a Newtonian phase of `[phases]`",
       .store = to(&OpenBoundaryConfig::phase)},
      // [output]
      {.table = "output",
       .name = "snapshots",
       .type = K::boolean,
       .def = true,
       .meaning = "write HDF5 snapshots and the XDMF index",
       .store = to(&OutputConfig::snapshots)},
      // [checkpoint]
      {.table = "checkpoint",
       .name = "interval",
       .unit = "s",
       .def = 0.0,
       .range = at_least(0),
       .meaning = "simulated time between checkpoints; 0 = none by simulated time",
       .store = to(&CheckpointConfig::interval)},
      {.table = "checkpoint",
       .name = "wall_interval",
       .unit = "s",
       .def = 1800.0,
       .range = at_least(0),
       .meaning = "wall-clock time between checkpoints; 0 = none by wall time",
       .doc_unit = "s (wall time)",
       .store = to(&CheckpointConfig::wall_interval)},
      {.table = "checkpoint",
       .name = "keep",
       .type = K::integer,
       .def = 2,
       .lo = 1,
       .hi = 1000,
       .meaning = "newest checkpoints kept; older ones are deleted",
       .store = to(&CheckpointConfig::keep)},
      // [checks]
      {.table = "checks",
       .name = "density_min",
       .unit = "rho0",
       .def = 0.5,
       .range = left_open(0, 1),
       .meaning = "lowest fluid density, relative to the particle's phase rho0",
       .store = to(&ChecksConfig::density_min)},
      {.table = "checks",
       .name = "density_max",
       .unit = "rho0",
       .def = 2.0,
       .range = closed(1, 100),
       .meaning = "highest fluid density, relative to rho0",
       .store = to(&ChecksConfig::density_max)},
      {.table = "checks",
       .name = "dt_min",
       .unit = "s",
       .def = 1e-9,
       .range = at_least(0),
       .meaning = "a step whose dt limit (CFL, force or viscous) is below this is a failure",
       .store = to(&ChecksConfig::dt_min)},
      {.table = "checks",
       .name = "wall_tolerance",
       .unit = "dx",
       .def = 0.01,
       .range = left_open(0, 100),
       .meaning = "a wall particle further than this from its prescribed path is a failure",
       .store = to(&ChecksConfig::wall_tolerance)},
      {.table = "checks",
       .name = "outside",
       .type = K::choice,
       .choices = choices_of<OutsideAction>(),
       .meaning = "a fluid particle outside the domain: a failure, or removed from the run",
       .store = to_method(&ChecksConfig::outside)},
      {.table = "checks",
       .name = "max_removed_fraction",
       .unit = "-",
       .def = 0.01,
       .range = closed(0, 1),
       .meaning = "with `outside = \"remove\"`: the run fails once more than this fraction of "
                  "the initial fluid particles has been removed",
       .store = to(&ChecksConfig::max_removed_fraction)},
      // [diagnostics]
      {.table = "diagnostics",
       .name = "front",
       .type = K::boolean,
       .def = false,
       .meaning = "record the surge-front position along +x (column `front_x_m` of "
                  "`timeseries.csv`)",
       .store = to(&DiagnosticsConfig::front)},
      {.table = "diagnostics",
       .name = "front_bin",
       .unit = "dx",
       .def = 2.0,
       .range = closed(1, 10),
       .meaning = "bin width of the contiguous-run front detection, in units of dx",
       .store = to(&DiagnosticsConfig::front_bin)},
      // [neighbors]
      {.table = "neighbors",
       .name = "cells_per_support",
       .type = K::integer,
       .def = 1,
       .lo = 1,
       .hi = 3,
       .note = " (cells of support / k: 1 gives a 3x3 stencil, 2 a 5x5)",
       .meaning = "cells of support / k, searched with a (2k+1) x (2k+1) stencil: fewer "
                  "candidates per particle, more cell ranges. The same pairs are summed in "
                  "another order, so results change at round-off level only",
       .store = to(&NeighborsConfig::cells_per_support)},
      {.table = "neighbors",
       .name = "sort_interval",
       .type = K::integer,
       .def = 1,
       .lo = 1,
       .hi = 1000,
       .note = " (steps between Morton re-sorts)",
       .meaning = "Morton re-sort of the particle storage every k steps. The grid still bins "
                  "every step; in between it reaches each cell's particles through its sorted "
                  "index list, so every particle sees the same neighbours. Within a cell they "
                  "come in the storage order of the last sort, so sums change at round-off "
                  "level only (tested: 1e-16 m after 470 steps). Snapshots list the particles "
                  "in storage order",
       .doc_unit = "steps",
       .store = to(&NeighborsConfig::sort_interval)},
      {.table = "neighbors",
       .name = "skin",
       .def = 0.2,
       .range = closed(0, 1),
       .meaning =
           "Verlet-list skin, as a fraction of the kernel support; 0 = off. With a "
           "skin the grid gathers each particle's candidates within support + skin "
           "once and reuses them, filtered at the support, until a particle has moved "
           "skin / 2 (then it re-bins, re-sorts and gathers again; sort_interval is "
           "not used). Every particle sees the same neighbours as without a list, in "
           "the order of the last gather, so sums change at round-off level only. A periodic "
           "domain narrower than 3 (support + skin) gets the skin that fits",
       .doc_unit = "kernel support",
       .store = to(&NeighborsConfig::skin)},
  };
  k.insert(k.end(), more.begin(), more.end());
  return k;
}

}  // namespace sph::config_detail
