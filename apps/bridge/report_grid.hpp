#pragma once
// bridge_scour's reporting times and the slots its
// time-averaged diagnostics (bed shear, mean bed) accumulate in: one per paper time, reached or
// not, and one for the end of the run, so a checkpoint serves any later end time, and what a run
// extended with --resume to a later time.end must change in the slots it restores (docs/bridge.md,
// "Extending a run").
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sph/core/types.hpp>
#include <sph/diag/bed_profile.hpp>
#include <sph/io/checkpoint.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace bridge {

using sph::Real;

/// The paper's reporting times [s] (figures 13-19).
inline constexpr Real kReportTimes[] = {1.8, 5.0, 10.0, 15.0, 20.0};
/// Slots: the paper's times, then the end of the run.
inline constexpr std::size_t kSlots = std::size(kReportTimes) + 1;
inline constexpr std::size_t kEndSlot = kSlots - 1;

inline bool is_paper_time(Real t) {
  return std::any_of(std::begin(kReportTimes), std::end(kReportTimes),
                     [t](Real p) { return std::abs(p - t) < 1e-9; });
}

/// The reporting times of a run from `start` to `end` and the slot of each.
struct ReportGrid {
  std::vector<Real> times;        ///< the paper's within the run, then `end` if not one
  std::vector<std::size_t> slot;  ///< slot of times[r]
  Real from[kSlots], to[kSlots];  ///< [s] each slot's window (from, to] of the bed shear
  bool end_is_paper;

  ReportGrid(Real start, Real end) : end_is_paper(is_paper_time(end)) {
    for (std::size_t j = 0; j < std::size(kReportTimes); ++j) {
      from[j] = j == 0 ? start : kReportTimes[j - 1];
      to[j] = kReportTimes[j];
      if (kReportTimes[j] <= end + 1e-9) {
        times.push_back(kReportTimes[j]);
        slot.push_back(j);
      }
    }
    from[kEndSlot] = start;  // from the last paper time before the end
    for (Real p : kReportTimes)
      if (p < end - 1e-9) from[kEndSlot] = std::max(from[kEndSlot], p);
    to[kEndSlot] = end;
    if (!end_is_paper) {
      times.push_back(end);
      slot.push_back(kEndSlot);
    }
  }
  /// Whether slot j collects samples (the end slot only if the end is not a paper time).
  bool used(std::size_t j) const { return j != kEndSlot || !end_is_paper; }
};

/// On --resume from a checkpoint of a run with another time.end (bridge.end_time): the end
/// slot as the longer run would hold it at the checkpoint's time `t`, the profile and deck field
/// of a reporting time the longer run does not have dropped. The paper slots need nothing: they
/// collect whatever the end. Throws std::runtime_error if the new end's 1 s mean window began
/// before `t` (the samples it would need are not in the checkpoint).
inline void extend_report(const sph::io::CheckpointData& d, const ReportGrid& grid, Real t,
                          Real mean_window, std::vector<std::vector<Real>>& profiles,
                          std::vector<Real>& end_shear, int& end_shear_samples,
                          sph::BedProfileMean& end_mean, const std::string& output) {
  if (!d.has("bridge.end_time")) return;  // a checkpoint of an earlier version: its own end
  const Real old_end = d.get<Real>("bridge.end_time");
  const Real end = grid.to[kEndSlot];
  if (std::abs(old_end - end) < 1e-9) return;
  if (!grid.end_is_paper && end - mean_window < t - 1e-9)
    throw std::runtime_error(fmt::format(
        "cannot extend the run from t = {:.6g} s to {:.6g} s: the 1 s mean scour before the new "
        "end starts at {:.6g} s, before the checkpoint; extend to at least {:.6g} s (or a paper "
        "reporting time), or run from the start",
        t, end, end - mean_window, t + mean_window));
  // The end slot's bed shear window of the longer run starts at the last paper time before
  // its end: empty at t unless that is the old run's window too (no paper time between).
  if (grid.end_is_paper || grid.from[kEndSlot] >= t - 1e-9) {
    std::fill(end_shear.begin(), end_shear.end(), Real(0));
    end_shear_samples = 0;
  }
  end_mean.clear();  // its 1 s window starts after t (checked above)
  // Profiles: the initial bed and one per reporting time of the longer run reached by t.
  std::size_t reached = 1;
  for (Real r : grid.times) reached += r <= t + 1e-9;
  if (profiles.size() > reached) profiles.resize(reached);
  if (!is_paper_time(old_end)) {  // the shorter run's own end is no reporting time now
    std::error_code ec;
    for (const char* ext : {"csv", "png"})
      std::filesystem::remove(output + fmt::format("/deck_field_t{}.{}", old_end, ext), ec);
  }
}

}  // namespace bridge
