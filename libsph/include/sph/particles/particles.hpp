#pragma once
/// Structure-of-arrays particle storage. Every field is a contiguous std::vector registered once
/// in a FieldRegistry; optional fields are registered (and sized) only when a scene enables them.
#include <cstdint>
#include <numeric>
#include <sph/particles/field_registry.hpp>
#include <vector>

namespace sph {

template <int D>
class Particles {
 public:
  // Persistent state (written to snapshots).
  std::vector<Vec<D>> x;  ///< position [m]
  std::vector<Vec<D>> v;  ///< velocity [m/s]
  std::vector<Real> rho;  ///< density [kg/m^3]
  std::vector<Real> p;    ///< pressure [Pa]
  std::vector<Real> m;    ///< mass [kg] (per metre of width in 2D)
  std::vector<std::int32_t>
      phase;               ///< index into the scene's phases (walls: their reference phase)
  std::vector<Kind> kind;  ///< fluid or wall
  std::vector<std::int32_t> group;  ///< which scene object (block, wall, gate) created it
  /// A particle's own number, 0, 1, 2, ... in the order particles were created: it moves with the
  /// particle through sorting and removal, is checkpointed, and is never given twice (a particle
  /// an inflow appends gets the next one), so a particle can be followed between snapshots.
  std::vector<std::int32_t> id;

  // Rates and saved stage state (scratch).
  std::vector<Vec<D>> a;       ///< acceleration dv/dt [m/s^2]
  std::vector<Real> drho;      ///< drho/dt [kg/m^3/s]
  std::vector<Vec<D>> x0, v0;  ///< state at the start of the step
  std::vector<Real> rho0;

  // Optional fields: empty unless enabled.
  std::vector<Mat<D>> tau;  ///< viscous (deviatoric) stress [Pa]  (strain-rate viscosity)
  std::vector<Real> eta;    ///< apparent dynamic viscosity [Pa s]  (non-Newtonian phases)
  std::vector<Real> p_eff;  ///< mean effective (skeleton) pressure [Pa]  (Drucker-Prager phases)
  std::vector<Real> h;      ///< per-particle smoothing length [m]  (evolving h)
  /// Log-law shear stress on a surface particle of a rough wall or bed [Pa] (wall function)
  std::vector<Real> tau_b;
  std::vector<Vec<D>> vw;  ///< wall ghost velocity for no-slip [m/s] (dummy-particle walls)
  std::vector<Vec<D>>
      wall_normal;               ///< unit normal of the wall surface, into the fluid (dummy walls)
  std::vector<Real> wall_depth;  ///< distance of a wall particle behind the wall surface [m]
  /// The no-slip ratio d_w / d~ of the wall pass [-] (dummy walls; dummy_wall_state): the ghost
  /// velocity is v_w - wall_ratio (v~ - v_w); the implicit viscous solve uses the same ratio.
  std::vector<Real> wall_ratio;
  std::vector<Vec<D>> x_ref;  ///< position at the start of the run [m] (wall-motion check)
  /// Viscous acceleration of the last implicit viscous solve [m/s^2] (implicit viscosity): the
  /// predictor's viscous term and the solver's warm start, so it is state (persistent).
  std::vector<Vec<D>> a_visc;
  /// The Verlet list's reference state (CellGrid with a skin): each particle's position when the
  /// list was built [m], and its storage index then (-1 for a particle appended since). Persistent
  /// and checkpointed, so that whether the list is still valid is particle state.
  std::vector<Vec<D>> x_list;
  std::vector<Index> list_slot;

  Particles() {
    reg_.add("x", x, FieldRole::persistent, true, "m");
    reg_.add("v", v, FieldRole::persistent, true, "m/s");
    reg_.add("rho", rho, FieldRole::persistent, true, "kg/m^3");
    reg_.add("p", p, FieldRole::persistent, true, "Pa");
    reg_.add("m", m, FieldRole::persistent, true, "kg/m");  // per metre of width (2D)
    reg_.add("phase", phase, FieldRole::persistent, true);
    reg_.add("kind", kind, FieldRole::persistent, true);
    reg_.add("group", group, FieldRole::persistent, true);
    reg_.add("id", id, FieldRole::persistent, true);
    reg_.add("a", a, FieldRole::scratch, false, "m/s^2");
    reg_.add("drho", drho, FieldRole::scratch, false, "kg/m^3/s");
    reg_.add("x0", x0, FieldRole::scratch, false, "m");
    reg_.add("v0", v0, FieldRole::scratch, false, "m/s");
    reg_.add("rho0", rho0, FieldRole::scratch, false, "kg/m^3");
  }
  Particles(const Particles&) = delete;  // the registry holds references to the members
  Particles& operator=(const Particles&) = delete;

  void enable_stress() { enable(tau, "tau", tau_on_, "Pa"); }
  /// Dummy-particle walls: ghost velocity (scratch) and the wall geometry (persistent).
  void enable_wall_velocity() {
    if (vw_on_) return;
    reg_.add("wall_normal", wall_normal, FieldRole::persistent, false);
    reg_.add("wall_depth", wall_depth, FieldRole::persistent, false, "m");
    wall_normal.resize(size(), Vec<D>::Zero());
    wall_depth.resize(size(), 0);
    reg_.add("wall_ratio", wall_ratio, FieldRole::scratch, false);
    enable(vw, "vw", vw_on_, "m/s");
  }
  bool has_stress() const noexcept { return tau_on_; }
  /// Per-particle apparent viscosity, written to snapshots as "eta". Persistent (checkpointed) in
  /// turbulent scenes, where the next step's viscous limit reads it.
  void enable_apparent_viscosity(FieldRole role = FieldRole::scratch) {
    if (eta_on_) return;
    reg_.add("eta", eta, role, true, "Pa s");
    eta_on_ = true;
    resize_scratch();
  }
  bool has_apparent_viscosity() const noexcept { return eta_on_; }
  /// Per-particle effective pressure p' that sets the yield stress, written as "p_eff".
  void enable_effective_pressure() {
    if (peff_on_) return;
    reg_.add("p_eff", p_eff, FieldRole::scratch, true, "Pa");
    peff_on_ = true;
    resize_scratch();
  }
  bool has_effective_pressure() const noexcept { return peff_on_; }
  /// The wall function's shear stress on each surface particle, written as "tau_b" (0 elsewhere).
  void enable_bed_shear() {
    if (taub_on_) return;
    reg_.add("tau_b", tau_b, FieldRole::scratch, true, "Pa");
    taub_on_ = true;
    resize_scratch();
  }
  bool has_bed_shear() const noexcept { return taub_on_; }
  /// Per-particle smoothing length (evolving h), written as "h".
  void enable_smoothing_length() {
    if (h_on_) return;
    reg_.add("h", h, FieldRole::scratch, true, "m");
    h_on_ = true;
    resize_scratch();
  }
  bool has_smoothing_length() const noexcept { return h_on_; }
  bool has_wall_velocity() const noexcept { return vw_on_; }
  /// The current positions as reference (persistent, not written to snapshots): the run driver
  /// checks that wall particles follow x_ref + v t.
  void enable_reference_position() {
    if (xref_on_) return;
    reg_.add("x_ref", x_ref, FieldRole::persistent, false, "m");
    x_ref = x;
    xref_on_ = true;
  }
  bool has_reference_position() const noexcept { return xref_on_; }
  /// The Verlet list's reference fields (not written to snapshots); the grid fills them.
  void enable_neighbor_list() {
    if (list_on_) return;
    reg_.add("x_list", x_list, FieldRole::persistent, false, "m");
    reg_.add("list_slot", list_slot, FieldRole::persistent, false);
    x_list.resize(size(), Vec<D>::Zero());
    list_slot.assign(size(), -1);
    list_on_ = true;
  }
  bool has_neighbor_list() const noexcept { return list_on_; }
  /// Implicit viscosity: the viscous acceleration of the last solve, zero at the start.
  void enable_implicit_viscosity() {
    if (avisc_on_) return;
    reg_.add("a_visc", a_visc, FieldRole::persistent, false, "m/s^2");
    a_visc.resize(size(), Vec<D>::Zero());
    avisc_on_ = true;
  }
  bool has_implicit_viscosity() const noexcept { return avisc_on_; }
  /// The leapfrog integrator carries the rates (a, drho) and the half-kicked state (v0, rho0)
  /// from one step to the next: they become persistent, so sorting and removal keep them with
  /// their particles (a particle appended later starts with zero rates).
  void enable_carried_rates() {
    if (carried_on_) return;
    for (const char* name : {"a", "drho", "v0", "rho0"}) reg_.make_persistent(name);
    carried_on_ = true;
  }

  Index size() const noexcept { return static_cast<Index>(x.size()); }
  bool is_fluid(Index i) const noexcept { return kind[i] == Kind::fluid; }
  bool is_wall(Index i) const noexcept { return kind[i] == Kind::wall; }

  /// Appends one particle; rates and optional fields are zero.
  void push_back(const Vec<D>& xi, const Vec<D>& vi, Real rhoi, Real mi, std::int32_t ph, Kind k,
                 std::int32_t grp) {
    x.push_back(xi);
    v.push_back(vi);
    rho.push_back(rhoi);
    p.push_back(0);
    m.push_back(mi);
    phase.push_back(ph);
    kind.push_back(k);
    group.push_back(grp);
    id.push_back(next_id_++);
    if (vw_on_) {
      wall_normal.push_back(Vec<D>::Zero());
      wall_depth.push_back(0);
    }
    if (xref_on_) x_ref.push_back(xi);
    if (avisc_on_) a_visc.push_back(Vec<D>::Zero());
    if (list_on_) {
      x_list.push_back(xi);
      list_slot.push_back(-1);  // not in the list: the next refresh rebuilds it
    }
    resize_scratch();
  }

  /// new[k] = old[order[k]] for every persistent field.
  void permute(const std::vector<Index>& order) { reg_.permute(order); }

  /// Removes the particles for which remove(i) is true, keeping the order of the others.
  /// remove(i) is called once per particle, in order (it may count what it removes). Nothing is
  /// allocated: when nothing goes (most calls) there is no copy at all, and the list of kept
  /// indices is a buffer reused from call to call.
  template <class Pred>
  Index erase_if(Pred remove) {
    const Index n = size();
    Index first = 0;
    while (first < n && !remove(first)) ++first;
    if (first == n) return 0;
    keep_.resize(static_cast<std::size_t>(first));
    std::iota(keep_.begin(), keep_.end(), Index(0));
    for (Index i = first + 1; i < n; ++i)
      if (!remove(i)) keep_.push_back(i);
    const Index removed = n - static_cast<Index>(keep_.size());
    reg_.permute(keep_);  // persistent fields shrink to keep_.size()
    // The Verlet list's indices are of the old storage: invalid even if only the last went.
    if (list_on_ && !list_slot.empty()) list_slot.front() = -1;
    resize_scratch();
    return removed;
  }

  /// The id the next appended particle gets (one more than any given so far).
  std::int32_t next_id() const noexcept { return next_id_; }
  /// Restart only: the counter as it was saved.
  void restore_next_id(std::int32_t next) noexcept { next_id_ = next; }

  const FieldRegistry& registry() const noexcept { return reg_; }
  /// Restart only: the registry that resizes and fills every field (FieldRegistry::restore_bytes).
  FieldRegistry& registry_for_restart() noexcept { return reg_; }

 private:
  template <class T>
  void enable(std::vector<T>& f, const char* name, bool& flag, const char* units) {
    if (flag) return;
    reg_.add(name, f, FieldRole::scratch, false, units);
    flag = true;
    resize_scratch();
  }
  void resize_scratch() {
    const Index n = size();
    a.resize(n, Vec<D>::Zero());
    drho.resize(n, 0);
    // Value-defined, not Eigen's uninitialised default: a field no pass writes for some particles
    // (the leapfrog's x0, a wall's v0) is still the same in a checkpoint and on any thread count.
    x0.resize(n, Vec<D>::Zero());
    v0.resize(n, Vec<D>::Zero());
    rho0.resize(n, 0);
    if (tau_on_) tau.resize(n, Mat<D>::Zero());
    if (eta_on_) eta.resize(n, 0);
    if (peff_on_) p_eff.resize(n, 0);
    if (h_on_) h.resize(n, 0);
    if (taub_on_) tau_b.resize(n, 0);
    if (vw_on_) {
      vw.resize(n, Vec<D>::Zero());
      wall_ratio.resize(n, 0);
    }
  }
  FieldRegistry reg_;
  std::int32_t next_id_ = 0;  // the id of the next particle appended
  std::vector<Index> keep_;   // erase_if's kept indices
  bool tau_on_ = false, vw_on_ = false, eta_on_ = false, peff_on_ = false, h_on_ = false,
       xref_on_ = false, avisc_on_ = false, carried_on_ = false, list_on_ = false, taub_on_ = false;
};

}  // namespace sph
