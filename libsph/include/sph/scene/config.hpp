#pragma once
/// The scene file as plain data: what a TOML scene says, validated, with every default filled in.
/// Parsing (toml++) lives in src/scene/config.cpp; physics headers never see TOML.
/// Every key, its unit, default and allowed range is documented in docs/config.md.
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sph/boundary/boundary_history.hpp>
#include <sph/core/error.hpp>
#include <sph/core/methods.hpp>
#include <sph/core/types.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

/// [domain]: the box particles live in. Periodic in x if asked (channel flows).
struct DomainConfig {
  Vec2 min{0, 0}, max{1, 1};  ///< [m], required, max > min
  bool periodic_x = false;    ///< wrap particles and neighbours across x = min/max
};

/// [time]: simulated interval and output cadence.
struct TimeConfig {
  Real start = 0.0;                ///< [s] may be negative: settle first, remove gates at t = 0
  Real end = 1.0;                  ///< [s] > start
  Real output_interval = 0.1;      ///< [s] > 0: time between HDF5 snapshots
  Real timeseries_interval = 0.0;  ///< [s] >= 0: time between timeseries.csv rows (0: every step)
  Real progress_interval = 5.0;    ///< [s of wall time] > 0: time between progress lines
};

/// [discretisation]: particle spacing and kernel.
struct DiscretisationConfig {
  Real dx = 0.01;                       ///< [m] initial particle spacing, > 0
  Real h_over_dx = 1.3;                 ///< [-] smoothing length h = h_over_dx * dx, in [0.9, 3]
  std::string kernel = "cubic_spline";  ///< "cubic_spline" (seed eq. 3) | "wendland_c2"
  /// h_i = h (rho0 / rho_i)^(1/D) per particle (seed eq. 4 in its consistent form), pairs use
  /// (h_i + h_j) / 2; off: h constant. docs/theory.md section 1.
  bool evolving_h = false;
  /// [dx] initial fluid positions moved by a seeded uniform offset in [-a, a]^D, a = this * dx,
  /// in [0, 0.1]; 0: none. Ensembles of runs differ by perturbation_seed.
  Real perturbation = 0;
  int perturbation_seed = 0;  ///< [-] in [0, 1e6]
};

/// [numerics]: integrator, time-step control and stabilisation terms.
struct NumericsConfig {
  Integrator integrator = Integrator::symplectic;   ///< "symplectic"
  TimeStepMode time_step = TimeStepMode::adaptive;  ///< "adaptive" | "fixed"
  Real dt = 1e-5;                                   ///< [s] the step when time_step = "fixed", > 0
  Real cfl = 0.2;                                   ///< [-] acoustic CFL number, (0, 1]
  Real force_factor = 0.25;                         ///< [-] dt <= f sqrt(h / |a|max), (0, 1]
  Real viscous_factor = 0.125;                      ///< [-] dt <= f h^2 / nu_max, (0, 0.5]
  /// "fourtakas" | "molteni_colagrossi" | "none"
  DensityDiffusion density_diffusion = DensityDiffusion::fourtakas;
  Real delta = 0.1;                 ///< [-] density-diffusion coefficient, [0, 1]
  Real artificial_viscosity = 0.0;  ///< [-] Monaghan alpha, [0, 10]; 0 = off
  /// "morris" (Laplacian of eq. 9) | "strain_rate" (eqs 9-11)
  ViscosityOperator viscosity_operator = ViscosityOperator::morris;
  BoundaryMethod boundary = BoundaryMethod::adami;  ///< "adami" (dummy particles) | "dynamic" (DBC)
  /// "explicit" | "implicit" | "implicit_excess": the viscous term of the hbp phases (and of
  /// Newtonian phases whose explicit viscous step is below the acoustic one) by backward Euler
  /// (theory.md 13)
  ViscousIntegration viscous_integration = ViscousIntegration::explicit_;
  Real viscous_tolerance = 1e-6;     ///< [-] relative residual of the implicit solve, (0, 0.1]
  int viscous_max_iterations = 500;  ///< BiCGStab iterations per solve, [1, 100000]
  int viscous_picard_updates = 0;    ///< apparent-viscosity updates per step, [0, 5]
  /// "contiguous" | "highest": the bed surface of the column pore-pressure model (theory.md 11)
  PoreSurface pore_surface = PoreSurface::contiguous;
  /// "none" | "sps" | "mixing_length": the Newtonian phases' eddy viscosity (theory.md 15)
  Turbulence turbulence = Turbulence::none;
  Real smagorinsky_constant = 0.12;  ///< [-] C_s of "sps", (0, 1]
  /// [m] the cap of the mixing length kappa d, >= 0; 0: 0.09 times the depth of the scene's
  /// deepest block of water (Escudier's 0.09 delta with the flow depth as delta)
  Real mixing_length_max = 0;
  /// "laminar" | "wall_function": the water's shear stress on sediment beds (theory.md 15)
  BedShear bed_shear = BedShear::laminar;
  /// True if the stiff phases' viscous term may be integrated implicitly (any non-explicit choice).
  bool implicit_viscosity() const noexcept {
    return viscous_integration != ViscousIntegration::explicit_;
  }
};

/// [phases.NAME]: a fluid phase with its own equation of state and rheology.
/// rheology = "hbp" makes it a Herschel-Bulkley-Papanastasiou fluid (docs/theory.md section 9),
/// with dynamic_viscosity as its consistency K [Pa s^n] and a yield stress that is constant or
/// from Drucker-Prager on the effective pressure.
struct PhaseConfig {
  std::string name;                    ///< the table's key, e.g. "water"
  Real rho0 = 1000.0;                  ///< [kg/m^3] reference density, (0, 1e5]
  Real c0 = 20.0;                      ///< [m/s] numerical speed of sound, (0, 1e5]
  Real dynamic_viscosity = 1e-3;       ///< [Pa s] mu (hbp: consistency K [Pa s^n]), [0, 1e6]
  std::string rheology = "newtonian";  ///< "newtonian" | "hbp" | "carreau"
  // rheology = "hbp" (and power_index for "carreau") only:
  Real power_index = 1;                            ///< [-] n, [0.2, 2] (carreau: [0.2, 1])
  Real papanastasiou_m = 100;                      ///< [s] m, [0, 1e6]
  Real viscosity_cap = 0;                          ///< [Pa s] eta_max, required for hbp, (0, 1e9]
  std::string yield_criterion = "drucker_prager";  ///< "drucker_prager" | "constant"
  Real yield_stress = 0;     ///< [Pa] tau_y for yield_criterion = "constant", [0, 1e7]
  Real friction_angle = 30;  ///< [deg] phi for Drucker-Prager, [0, 60]
  Real cohesion = 0;         ///< [Pa] c for Drucker-Prager, [0, 1e7]
  std::string dp_matching =
      "plane_strain";  ///< "plane_strain" | "compression_cone" | "mohr_coulomb"
  /// "mean" (tau_y = a p' + kappa) | "trace" (the seed's eq. 20 as printed: a J1' + kappa with
  /// J1' = 3 p', three times the friction)
  std::string dp_pressure = "mean";
  /// "consistent" (tau = 2 eta e with the HBP law in gdot) | "paper" (the seed's eqs. 12-14 as
  /// printed: twice the stress, m halved; docs/theory.md section 9)
  std::string hbp_convention = "consistent";
  /// "none" | "shields": bed-surface particles stay at the cap until the log-law bed shear of the
  /// water above exceeds the grains' critical Shields stress (scenes with water)
  std::string erosion_threshold = "none";
  Real grain_diameter = 1.5e-3;  ///< [m] d50 for the Shields threshold, (0, 0.1]
  Real critical_shields = 0;     ///< [-] theta_c, [0, 0.3]; 0: Soulsby & Whitehouse (1997) of d50
  /// [dx] p' >= floor * dx * (rho0 - rho0_water) |g|: the buoyant weight of that depth, [0, 10]
  Real effective_pressure_floor = 0.5;
  Real porosity = 0.4;                        ///< [-] pore fraction of the sediment, [0, 0.9]
  std::string suspension_viscosity = "vand";  ///< "vand" | "none" (scenes with pore water)
  Real suspension_fraction = 0.5;             ///< [-] kernel sediment fraction below which
                                              ///< a particle is suspended, [0, 1]
  // rheology = "carreau" only (dynamic_viscosity is the zero-shear viscosity eta_0):
  Real carreau_time = 1;        ///< [s] relaxation time lambda, (0, 1e6]
  Real viscosity_infinite = 0;  ///< [Pa s] eta_inf, [0, dynamic_viscosity]
};

/// [[blocks]]: a rectangle filled with fluid particles on a dx lattice.
struct BlockConfig {
  std::string phase;          ///< name of a [phases.NAME] table, required
  Vec2 min{0, 0}, max{0, 0};  ///< [m] required, inside the domain, max > min
  Vec2 velocity{0, 0};        ///< [m/s] initial velocity
  bool hydrostatic = true;    ///< initial density from the hydrostatic pressure below the block top
};

/// [[walls]]: boundary particles. A "tank" is a box of `layers` particle layers around the inner
/// extent min..max (floor and side walls, lid unless open_top); a "rectangle" is a filled region;
/// a "circle" is an annulus of `layers` concentric rings inside the radius (a pipe), which cuts a
/// hole of radius + dx/2 into the fluid blocks it overlaps (scene/lattice.hpp, add_wall_circle).
struct WallConfig {
  WallShape shape = WallShape::tank;  ///< "tank" | "rectangle" | "circle"
  Vec2 min{0, 0}, max{0, 0};  ///< [m] tank: inner (fluid-side) extent; rectangle: filled region
  Vec2 center{0, 0};          ///< [m] circle: centre
  Real radius = 0;            ///< [m] circle: radius of the wall surface, > 0
  int layers = 0;             ///< [-] tank / circle wall thickness in particles; 0 = cover 2h
  bool open_top = true;       ///< tank without a lid
  Vec2 velocity{0, 0};        ///< [m/s] prescribed wall velocity (moving lid, Couette)
  /// [m] equivalent sand roughness k_s, >= 0: > 0 replaces the wall's pair viscosity by the
  /// rough-wall log-law stress (terms/wall_function.hpp); 0: no-slip
  Real roughness = 0;
};

/// [[gates]]: a filled rectangle of wall particles removed when t >= remove_time.
struct GateConfig {
  Vec2 min{0, 0}, max{0, 0};  ///< [m]
  Real remove_time = 0.0;     ///< [s]
};

/// [[probes]]: points where the fluid's pressure and velocity are sampled (diag/probes.hpp),
/// written to probes.csv: `count` points evenly spaced from `start` to `end` (one point at
/// `start` when count = 1), every `interval` of simulated time.
struct ProbeConfig {
  std::string name;  ///< in probes.csv; default probe_K
  Vec2 start{0, 0};  ///< [m]
  Vec2 end = Vec2::Constant(
      std::numeric_limits<Real>::quiet_NaN());  ///< [m] the line's other end; unset: `start`
  int count = 1;                                ///< [-] points on the line, [1, 10000]
  Real interval = 0.01;                         ///< [s] between samples, > 0
  std::string interpolation = "shepard";        ///< "shepard" or "linear" (diag/probes.hpp)
  /// The k-th point of the line.
  Vec2 point(int k) const {
    return count == 1 ? start : Vec2(start + (end - start) * (Real(k) / Real(count - 1)));
  }
};

/// [[open_boundaries]]: an inflow or outflow on a side of the domain (boundary/open_boundary.hpp,
/// docs/config.md "Open boundaries"). Velocity and depth are each a constant, a column of
/// `table` (a CSV file of time_s, depth_m, velocity_m_per_s) or taken from the fluid.
struct OpenBoundaryConfig {
  OpenBoundaryType type = OpenBoundaryType::inflow;
  int side = 0;              ///< 0: x = domain.min.x ("x_min"), 1: x = domain.max.x ("x_max")
  Real from = 0, to = 0;     ///< [m] the segment along y, inside the domain's y extent
  int layers = 0;            ///< [-] buffer layers, [0, 20]; 0 = cover the kernel support 2h
  BoundaryHistory velocity;  ///< [m/s] along the flow (into the domain at an inflow)
  BoundaryHistory depth;     ///< [m] water depth above `from`
  std::string phase;         ///< the Newtonian phase that flows through
  std::string table;         ///< the CSV file as the scene names it ("" = none)
};

/// [output]: what a run writes.
struct OutputConfig {
  bool snapshots = true;  ///< HDF5 snapshots + XDMF index
};

/// [checkpoint]: restart files in RUN/checkpoints/ (docs/config.md, "Checkpoints").
struct CheckpointConfig {
  Real interval = 0;          ///< [s] of simulated time between checkpoints, >= 0; 0 = off
  Real wall_interval = 1800;  ///< [s] of wall time between checkpoints, >= 0; 0 = off
  int keep = 2;               ///< [-] newest checkpoints kept, [1, 1000]
};

/// [checks]: numerical-failure detection after every step and the handling of fluid particles
/// that leave the domain (docs/config.md, "Checks").
struct ChecksConfig {
  Real density_min = 0.5;      ///< [rho0] lowest fluid density, (0, 1]
  Real density_max = 2.0;      ///< [rho0] highest fluid density, [1, 100]
  Real dt_min = 1e-9;          ///< [s] smallest time step, >= 0
  Real wall_tolerance = 0.01;  ///< [dx] wall particle off its prescribed path, (0, 100]
  OutsideAction outside = OutsideAction::stop;  ///< fluid particle outside: "stop" | "remove"
  Real max_removed_fraction = 0.01;             ///< [-] of the initial fluid particles, [0, 1]
};

/// [neighbors]: how the cell grid finds neighbours. Speed only: the neighbour set is exact either
/// way (docs/performance.md measures both keys).
struct NeighborsConfig {
  int cells_per_support = 1;  ///< [-] cells of support / k, a (2k + 1)^2 stencil, in [1, 3]
  int sort_interval = 1;      ///< [steps] Morton re-sort of the storage every k steps, [1, 1000]
  Real skin = 0.2;            ///< [support] Verlet-list skin, [0, 1]; 0: the cell grid every step
};

/// [diagnostics]: case-specific measurements written to timeseries.csv.
struct DiagnosticsConfig {
  bool front = false;    ///< surge front position along +x (column front_x_m)
  Real front_bin = 2.0;  ///< [dx] bin width of the contiguous-run front detection, [1, 10]
};

/// A key of a scene template's table: a number in a range, or a string.
struct TemplateKey {
  std::string name;
  bool is_string = false;
  Real default_number = 0;     ///< numbers: the default
  std::string default_string;  ///< strings: the default
  /// Numbers: the allowed range lo..hi, each end open (excluded) or closed.
  Real lo = -std::numeric_limits<Real>::infinity(), hi = std::numeric_limits<Real>::infinity();
  bool lo_open = false, hi_open = false;
  std::string unit;         ///< for messages, e.g. "m"
  std::string meaning;      ///< for the doc's reference table
  std::string doc_allowed;  ///< the doc's "Allowed" where it says more than the range
};

/// The validated keys of a template's table (defaults filled in), and the scene's
/// discretisation.dx and h_over_dx as given (unvalidated: absent, or any number) for templates that
/// align their geometry to the lattice.
struct TemplateValues {
  std::map<std::string, Real, std::less<>> numbers;
  std::map<std::string, std::string, std::less<>> strings;
  std::optional<Real> dx;         ///< [m] discretisation.dx if it is a positive finite number
  std::optional<Real> h_over_dx;  ///< discretisation.h_over_dx if it is a positive finite number
  Real number(std::string_view key) const;  ///< throws std::out_of_range for an unknown key
  const std::string& string(std::string_view key) const;
};

/// An error of a template's values that no single range can state (e.g. one key against
/// another): the reader reports it at `key`'s node as a ConfigError.
class TemplateError : public std::runtime_error {
 public:
  TemplateError(std::string key, const std::string& msg)
      : std::runtime_error(msg), key(std::move(key)) {}
  std::string key;
};

/// A scene template: a top-level table (e.g. the bridge-scour apps' [bridge]) whose keys
/// generate other tables of the scene. The reader validates the template's keys, then parses
/// what `expand` returns (TOML text of the generated tables, e.g. [domain] and [[blocks]]) into
/// the scene as if the file had them, before reading the rest. Tables in `generates` are refused
/// alongside the template. Templates live with the apps that define them (apps/common/).
struct SceneTemplate {
  std::string table;                   ///< the top-level key, e.g. "bridge"
  std::vector<TemplateKey> keys;       ///< its keys
  std::vector<std::string> generates;  ///< the tables it generates
  std::string what;                    ///< for messages, e.g. "the bridge template"
  std::function<std::string(const TemplateValues&)> expand;
};

/// A whole scene, validated. `resolved_json` is the full resolved config (defaults and
/// overrides applied) as a JSON object, for run.json.
struct SceneConfig {
  std::string source;  ///< the file it came from (or a name given to parse_scene_config)
  std::string title;
  DomainConfig domain;
  TimeConfig time;
  Vec2 gravity{0, -9.81};  ///< [m/s^2] [gravity] g
  DiscretisationConfig discretisation;
  NumericsConfig numerics;
  std::vector<PhaseConfig> phases;  ///< in the order the file gives them; index = phase id
  std::vector<BlockConfig> blocks;
  std::vector<WallConfig> walls;
  std::vector<GateConfig> gates;
  std::vector<OpenBoundaryConfig> open_boundaries;
  std::vector<ProbeConfig> probes;
  OutputConfig output;
  CheckpointConfig checkpoint;
  ChecksConfig checks;
  DiagnosticsConfig diagnostics;
  NeighborsConfig neighbors;
  /// The values of each template table the scene used, by table name (e.g. "bridge").
  std::map<std::string, TemplateValues, std::less<>> templates;
  std::string resolved_json;
  /// resolved_json without the keys a resumed run may change (time.end, time.progress_interval,
  /// [checkpoint]): a checkpoint resumes only a scene with the same physics_json.
  std::string physics_json;

  Real h() const noexcept { return discretisation.h_over_dx * discretisation.dx; }
  /// The phases' names, phase k's at k (the snapshots' `phase_names` attribute).
  std::vector<std::string> phase_names() const {
    std::vector<std::string> names;
    for (const auto& ph : phases) names.push_back(ph.name);
    return names;
  }
  int phase_index(std::string_view name) const noexcept {
    for (std::size_t k = 0; k < phases.size(); ++k)
      if (phases[k].name == name) return static_cast<int>(k);
    return -1;
  }
};

/// Parses and validates a scene file; `overrides` are "dotted.key=value" strings (values in TOML
/// syntax, e.g. `time.end=0.5`, `phases.water.c0=30`, `blocks[0].max=[1.0, 2.0]`) applied before
/// validation; `templates` are the scene templates the file may use. Throws ConfigError naming
/// the file, line, key and allowed range on any problem.
SceneConfig load_scene_config(const std::string& path,
                              const std::vector<std::string>& overrides = {},
                              const std::vector<SceneTemplate>& templates = {});

/// As load_scene_config, from text in memory; `source` names it in error messages.
SceneConfig parse_scene_config(std::string_view text, const std::string& source,
                               const std::vector<std::string>& overrides = {},
                               const std::vector<SceneTemplate>& templates = {});

/// The reference table of scene keys of `table` ("top" for the top level, "numerics", "phases",
/// "phases.hbp", "phases.carreau", "blocks", ...) as Markdown, generated from the schema's key
/// table: key, type, unit, default, allowed values, meaning. Throws std::invalid_argument.
std::string config_reference_table(std::string_view table);

/// The reference table of a scene template's keys, in the same form.
std::string template_reference_table(const SceneTemplate& t);

/// `markdown` (docs/config.md) with the table after each line `<!-- schema: TABLE -->` up to the
/// next `<!-- /schema -->` regenerated from the schema (config_reference_table) or, for a
/// template's table, from `templates`; a marked table of a template not given is kept as it is.
std::string refresh_config_reference(std::string_view markdown,
                                     const std::vector<SceneTemplate>& templates = {});

}  // namespace sph
