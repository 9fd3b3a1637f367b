#pragma once
/// The resolved physical and numerical model of a scene, as the passes see it: per-phase
/// equations of state and viscosities, gravity, and the stabilisation options as enums
/// (converted once from the scene's method names). The floor above the physics headers (eos/,
/// rheology/) and below the passes (terms/, integrate/); core/ stays free of physics.
#include <algorithm>
#include <limits>
#include <sph/core/methods.hpp>
#include <sph/core/types.hpp>
#include <sph/eos/tait.hpp>
#include <sph/rheology/constitutive_models.hpp>
#include <sph/rheology/eddy_viscosity.hpp>
#include <sph/rheology/log_law.hpp>
#include <sph/rheology/shields.hpp>
#include <sph/rheology/vand_suspension.hpp>
#include <variant>
#include <vector>

namespace sph {

/// The rheology of one phase: its constitutive model (rheology/constitutive_models.hpp) and, for
/// a per-particle (HBP) model, the sediment-bed properties the apparent-viscosity pass uses.
struct PhaseRheology {
  Rheology law;          ///< the constitutive model
  Real p_eff_floor = 0;  ///< [Pa] lower bound of the effective pressure (bed-surface noise)
  Real porosity = 0;     ///< [-] pore volume fraction of a saturated sediment particle
  /// Suspension of entrained sediment (scenes with pore water): a particle whose kernel-weighted
  /// sediment fraction phi is below suspension_fraction takes the Vand viscosity at c = (1-n) phi.
  bool suspension = false;
  Real suspension_fraction = 0.5;  ///< [-]
  VandSuspension vand;
  /// The surface-erosion threshold (erosion_threshold = "shields", scenes with pore water).
  bool shields = false;
  ShieldsThreshold shields_threshold;
  /// [m] equivalent sand roughness k_s = 2.5 d50 of the bed's surface for the wall function
  /// (Model::bed_wall_function; Nikuradse's k_s of a flat sand bed)
  Real bed_roughness = 0;

  /// True if the model needs the per-particle apparent viscosity (HBP).
  bool per_particle() const noexcept {
    return std::visit([](const auto& m) { return m.per_particle; }, law);
  }
  /// True if its yield stress depends on the effective pressure of a saturated bed (sediment).
  bool effective_pressure() const noexcept {
    return std::visit([](const auto& m) { return m.effective_pressure; }, law);
  }
  /// True if, entrained in pore water, it becomes a Vand suspension (the HBP sediments).
  bool suspends() const noexcept {
    return std::visit([](const auto& m) { return m.suspends; }, law);
  }
  /// The largest apparent viscosity it can have [Pa s].
  Real eta_max() const noexcept {
    return std::visit([](const auto& m) { return m.eta_max(); }, law);
  }
};

/// The eddy viscosity of the Newtonian phases ([numerics] turbulence;
/// terms/turbulent_viscosity.hpp).
struct TurbulenceModel {
  Turbulence closure = Turbulence::none;
  Smagorinsky sps;      ///< closure = sps (its delta is the model's dx)
  MixingLength mixing;  ///< closure = mixing_length
  bool on() const noexcept { return closure != Turbulence::none; }
};

template <int D>
struct Model {
  std::vector<Tait> eos;  ///< per phase
  std::vector<Real> mu;   ///< dynamic viscosity per phase [Pa s] (hbp: the consistency K)
  std::vector<PhaseRheology> rheology;  ///< per phase
  Vec<D> gravity = Vec<D>::Zero();      ///< [m/s^2]
  Real h = 0;                           ///< smoothing length [m]
  Real dx = 0;                          ///< initial particle spacing [m]
  DensityDiffusion diffusion = DensityDiffusion::fourtakas;
  Real delta = 0.1;   ///< density-diffusion coefficient [-]
  Real alpha_av = 0;  ///< Monaghan artificial viscosity alpha [-]; 0 = off
  ViscosityOperator viscosity = ViscosityOperator::morris;
  BoundaryMethod boundary = BoundaryMethod::adami;
  int pore_phase = -1;  ///< the Newtonian phase filling the pores of sediment beds; -1: dry
  /// The bed surface of the column pore-pressure model (terms/pore_pressure.hpp).
  PoreSurface pore_surface = PoreSurface::contiguous;
  bool evolving_h = false;  ///< per-particle h_i = h (rho0 / rho_i)^(1/D), see smoothing_length
  /// Per phase: 1 if its viscous term is integrated implicitly (terms/implicit_viscosity.hpp), 0
  /// if explicitly. Sized with the phases; all 0 in explicit scenes.
  std::vector<Real> implicit_viscous;
  TurbulenceModel turbulence;  ///< the Newtonian phases' eddy viscosity; none by default
  /// Equivalent sand roughness k_s [m] of the walls, by particle group; 0 (or a group past the
  /// end): a smooth no-slip wall. A rough wall has no pair viscosity with the fluid and exerts
  /// the log-law shear stress instead (terms/wall_function.hpp).
  std::vector<Real> wall_roughness;
  /// [numerics] bed_shear = "wall_function": the water's stress on the sediment beds is the log
  /// law's at their surface (each sediment phase's bed_roughness), not the pair viscosity.
  bool bed_wall_function = false;
  static constexpr Real h_ratio_max = 1.1;  ///< evolving h is clamped to [h / 1.1, 1.1 h]

  /// Appends a phase, explicitly integrated, and returns its index: `mu` [Pa s] is the viscosity
  /// the pair pass reads (a Newtonian phase's mu, an HBP phase's consistency K).
  int add_phase(const Tait& e, Real mu_k, const Rheology& law) {
    eos.push_back(e);
    mu.push_back(mu_k);
    PhaseRheology r;
    r.law = law;
    rheology.push_back(r);
    implicit_viscous.push_back(0);
    return static_cast<int>(eos.size()) - 1;
  }
  /// A Newtonian phase (water).
  int add_phase(const Tait& e, const Newtonian& law) { return add_phase(e, law.mu, law); }

  /// True if phase k is a sediment (Drucker-Prager) phase.
  bool is_sediment(int k) const noexcept { return rheology[k].effective_pressure(); }
  /// True if phase k is Newtonian (water): the phase a wall function samples.
  bool is_newtonian(int k) const noexcept {
    return std::holds_alternative<Newtonian>(rheology[k].law);
  }
  /// True if phase k carries the eddy viscosity: a Newtonian phase of a turbulent scene.
  bool is_turbulent(int k) const noexcept { return turbulence.on() && is_newtonian(k); }
  /// The roughness k_s [m] of the walls of particle group g (0: smooth).
  Real roughness(std::int32_t g) const noexcept {
    return g >= 0 && g < static_cast<std::int32_t>(wall_roughness.size()) ? wall_roughness[g] : 0;
  }
  /// True if any wall is rough.
  bool rough_walls() const noexcept {
    for (Real k : wall_roughness)
      if (k > 0) return true;
    return false;
  }
  /// True if a wall function runs: rough walls, or the log-law stress on saturated beds.
  bool wall_function() const noexcept {
    return rough_walls() || (bed_wall_function && saturated_sediment());
  }
  /// True if a sediment phase sits in pore water (the effective pressure needs the pore model).
  bool saturated_sediment() const noexcept {
    if (pore_phase < 0) return false;
    for (std::size_t k = 0; k < rheology.size(); ++k)
      if (is_sediment(static_cast<int>(k))) return true;
    return false;
  }

  Real eta2() const noexcept { return Real(0.01) * h * h; }  ///< regularisation of 1/r^2 [m^2]
  bool viscous() const noexcept {
    for (Real m : mu)
      if (m > 0) return true;
    return non_newtonian();
  }
  /// True if any phase needs the per-particle apparent viscosity (HBP).
  bool non_newtonian() const noexcept {
    for (const auto& r : rheology)
      if (r.per_particle()) return true;
    return false;
  }
  /// True if any phase is integrated with the implicit viscous solve.
  bool implicit() const noexcept {
    for (Real f : implicit_viscous)
      if (f > 0) return true;
    return false;
  }
  bool is_implicit(int k) const noexcept {
    return k < static_cast<int>(implicit_viscous.size()) && implicit_viscous[k] > 0;
  }
  /// Largest kinematic viscosity any particle can have [m^2/s], for the viscous time step.
  Real max_kinematic_viscosity() const noexcept {
    Real nu = 0;
    for (std::size_t k = 0; k < mu.size(); ++k) {
      // A Newtonian phase's viscosity is mu[k] (the pair tables read it there).
      const Real eta =
          (k < rheology.size() && rheology[k].per_particle()) ? rheology[k].eta_max() : mu[k];
      nu = std::max(nu, eta / eos[k].rho0);
    }
    return nu;
  }
  /// The kinematic viscosity that sets the explicit viscous step [m^2/s]: the largest of the
  /// explicitly integrated phases. A pair of an implicit and an explicit particle stays explicit;
  /// its pair viscosity 4 eta_i mu_j / (eta_i + mu_j) is below 4 mu_j, twice a pair of the
  /// explicit phase, on the implicit particle's density: 2 mu_j / rho0_i bounds it.
  Real explicit_kinematic_viscosity() const noexcept {
    if (!implicit()) return max_kinematic_viscosity();
    Real nu = 0, mu_explicit = 0, rho_implicit = std::numeric_limits<Real>::infinity();
    for (std::size_t k = 0; k < mu.size(); ++k) {
      if (is_implicit(static_cast<int>(k))) {
        rho_implicit = std::min(rho_implicit, eos[k].rho0);
        continue;
      }
      nu = std::max(nu, mu[k] / eos[k].rho0);
      mu_explicit = std::max(mu_explicit, mu[k]);
    }
    return std::max(nu, 2 * mu_explicit / rho_implicit);
  }
};

}  // namespace sph
