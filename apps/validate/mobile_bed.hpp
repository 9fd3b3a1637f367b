#pragma once
/// Dam breaks over a mobile sand bed (zech_dambreak, flume_case2): water h0 deep above a bed hb
/// thick upstream of a gate, nothing above the bed downstream. Measured at exact times: the water
/// front, the water surface and the bed (sediment top) profiles, and case-specific extras.
#include <algorithm>

#include "validate_case.hpp"

namespace validate {

struct MobileBedSpec {
  Real x_gate = 0;     ///< [m] gate position
  Real h0 = 0;         ///< [m] water depth above the bed upstream
  Real hb = 0;         ///< [m] bed thickness (the bed top is at floor_y + hb)
  Real floor_y = 0;    ///< [m] flume floor
  Real x_end = 0;      ///< [m] downstream end of the profiles (and the front)
  Real bed_x_end = 0;  ///< [m] downstream end of the bed (the lowest bed level is sought before it)
  Real interval = 0.01;             ///< [s] between front samples (front.csv rows)
  std::vector<Real> profile_times;  ///< [s] profile times (those <= end, then the end time)
  Real bin_dx = 2;                  ///< profile bin width in dx
};

/// The geometry of a scene's first sand block (the bed) and first water block (the reservoir):
/// gate at the reservoir's downstream face, h0 = reservoir top - bed top, profiles to the end of
/// the first wall's inner box. Throws ConfigError if the scene has no such blocks.
MobileBedSpec mobile_bed_spec(const sph::SceneConfig& cfg, std::vector<Real> profile_times);

/// What one run measured.
struct MobileBedRun {
  std::vector<Real> t, front;                   ///< [s], [m] water front per sample
  std::vector<Real> profile_t;                  ///< [s]
  std::vector<std::vector<Real>> surface, bed;  ///< [m] per profile time, per bin
  Real bin = 0;                                 ///< [m]
  int nbins = 0;
  PhaseMass m0, m1;
  RunResult run;
};

/// Ritter's dry-bed front x_gate + 2 t sqrt(g h0) [m] (the gate opens at t = 0).
inline Real ritter_front(const MobileBedSpec& s, Real t, Real g = 9.81) {
  return s.x_gate + 2 * std::max(t, Real(0)) * std::sqrt(g * s.h0);
}

/// The water front downstream of the gate: bins of `bin` m from x_gate, each occupied if it holds
/// a water particle or a sand particle lifted above the initial bed (centre above `lifted_y`);
/// the front is the right edge of the contiguous run of occupied bins from the gate. Sand that
/// the flow has lifted counts, so a sand ridge breaking the water surface at the bore does not cut
/// the front short; the still bed ahead of the flow does not count. x_gate if the first bin is
/// empty.
Real water_front(const sph::Particles<2>& p, Real x_gate, Real bin, int water, int sand,
                 Real lifted_y);

/// The profile times of a run: the spec's times up to the end, then the end time if it is not
/// one of them.
std::vector<Real> profile_times(const MobileBedSpec& spec, Real t_end);

/// Runs `scene` into `run_dir`, sampling the front every spec.interval and the profiles at the
/// profile times; `extra(t, p)` is called at every sample too.
MobileBedRun run_mobile_bed(const Scene& scene, const Options& opt, const MobileBedSpec& spec,
                            const std::string& run_dir, const Sampler& extra = {});

/// profiles.csv (x_m, then surface_tT_m and bed_tT_m per time) and front.csv (time_s,
/// front_x_m, ritter_x_m) in `dir`.
void write_mobile_bed_csvs(const std::string& dir, const MobileBedSpec& spec,
                           const MobileBedRun& r);

/// The summary keys common to both cases, as a JSON object: geometry, bin, per-time profile
/// summaries, mass per phase, run statistics.
sph::io::JsonObject mobile_bed_summary(const Scene& scene, const MobileBedSpec& spec,
                                       const MobileBedRun& r);

/// The table printed for the profile times: front against Ritter, surface and bed at the gate,
/// lowest bed level.
void print_mobile_bed_table(const MobileBedSpec& spec, const MobileBedRun& r);

}  // namespace validate
