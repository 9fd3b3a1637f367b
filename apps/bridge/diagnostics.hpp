#pragma once
// bridge_scour's diagnostics of one sample: the scour measures the paper compares, the surge
// front and the water's state at a section (docs/bridge.md, "Outputs").
#include <algorithm>
#include <cmath>
#include <limits>
#include <sph/diag/bed_profile.hpp>
#include <sph/diag/front.hpp>
#include <sph/io/text_output.hpp>
#include <sph/particles/particles.hpp>
#include <string>
#include <vector>

#include "common/bridge_template.hpp"

namespace bridge {

using sph::Index;
using sph::Real;

/// The window [m] where the maximum scour is sought: the deck and one deck length either side
/// (the paper's figures show -1 m ... L + 2 m).
struct Window {
  Real from, to;
};
inline Window scour_window(const sph::apps::BridgeConfig& b) {
  return {-b.deck_length, 2 * b.deck_length};
}
/// Where the paper measures its scour depth: under the deck, x from 0 to L (its figure 11). The
/// deepest point of the window may instead lie beside a dune downstream of the deck.
inline Window deck_range(const sph::apps::BridgeConfig& b) { return {0, b.deck_length}; }

/// The water's surge front downstream of the reservoir [m]: the binned front (sph::scan_front)
/// from the gate, columns of width 2 dx, where the water surface stands higher than the tailwater
/// by more than max(2 dx, 5% of the dam-break head).
inline Real wave_front(const sph::Particles<2>& p, const sph::apps::BridgeConfig& b, Real dx,
                       int water, std::vector<Real>& top) {
  sph::FrontScan f;
  f.x_start = b.x_gate();
  f.bin = 2 * dx;
  f.x_end = b.x_end();
  f.min_top =
      b.tailwater_depth + std::max(2 * dx, Real(0.05) * (b.reservoir_height - b.tailwater_depth));
  f.top_offset = dx / 2;
  return sph::scan_front(
      p, f, [&](Index i) { return p.phase[i] == water; }, top);
}

/// Mean initial bed surface [m] over the scour window's columns.
inline Real initial_bed_level(const sph::BedProfile& bed, const Window& win) {
  Real sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < bed.size(); ++k)
    if (bed.x[k] >= win.from && bed.x[k] <= win.to && bed.has_bed(k)) {
      sum += bed.y_bed[k];
      ++n;
    }
  return n ? sum / n : 0;
}

/// Water depth [m] and depth-averaged velocity [m/s] at a section: the water's volume and
/// volume flux per unit width under a hat weight of half-width 3 dx centred at x0, over its
/// integral (on a lattice the hat's samples sum to its integral whatever the lattice's offset,
/// so a column of particles moving through does not make the measure jump).
struct SectionState {
  Real depth, velocity;
};
inline SectionState section(const sph::Particles<2>& p, int water, Real x0, Real dx) {
  const Real a = 3 * dx;
  Real depth = 0, q = 0;
  for (Index i = 0; i < p.size(); ++i) {
    const Real w = 1 - std::abs(p.x[i][0] - x0) / a;
    if (w <= 0 || !p.is_fluid(i) || p.phase[i] != water) continue;
    const Real V = p.m[i] / p.rho[i];
    depth += w * V / a;
    q += w * V * p.v[i][0] / a;
  }
  return {depth, depth > 1e-9 ? q / depth : 0};
}

/// One diagnostic sample. max_scour and its x are the window's (-L ... 2L), deck_scour and its x
/// the deepest point under the deck (0 ... L), the paper's quantity; no_bed counts the window's
/// columns without a bed.
struct Sample {
  Real t, max_scour, x_max_scour, drag, lift, front, mass_water, mass_sand;
  Index no_bed;
  SectionState upstream, under_deck, recorded;  ///< at x = -L/2, L/2 and --record-section
  Real deck_scour, x_deck_scour;
};

/// The mean of one measure of the samples over [t - window, t] (from the first sample if that is
/// later) [m]; samples whose measure is NaN are skipped; NaN if none is left.
template <class Measure>
Real mean_before(const std::vector<Sample>& history, Real t, Real window, Measure measure) {
  Real sum = 0;
  int n = 0;
  for (const Sample& s : history) {
    const Real v = measure(s);
    if (s.t >= t - window - 1e-9 && s.t <= t + 1e-9 && std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<Real>::quiet_NaN();
}

/// The scour at one reporting time: the sample's maximum, its mean over the window before, and
/// the deepest point of the bed profile averaged over that window, under the deck and in the
/// whole window [m].
struct ReportScour {
  Real deck_max, deck_mean, deck_profile;
  Real window_max, window_mean, window_profile;
};

/// deck_field_tT.csv at `path`: position, velocity, pressure, phase and kind (0 fluid, 1 wall)
/// of every particle around the deck (x from -L to 2L, y from the bed's floor to 1 m above the
/// deck).
inline void write_deck_field(const std::string& path, const sph::Particles<2>& p,
                             const sph::apps::BridgeConfig& b) {
  sph::io::CsvWriter f(path, {"x_m", "y_m", "u_m_per_s", "v_m_per_s", "p_Pa", "phase", "kind"});
  const Real x_lo = -b.deck_length, x_hi = 2 * b.deck_length;
  const Real y_lo = -b.bed_thickness, y_hi = b.opening_height + b.deck_thickness + 1.0;
  for (sph::Index i = 0; i < p.size(); ++i) {
    const sph::Vec2& x = p.x[i];
    if (x[0] < x_lo || x[0] > x_hi || x[1] < y_lo || x[1] > y_hi) continue;
    f.row({x[0], x[1], p.v[i][0], p.v[i][1], p.p[i], static_cast<double>(p.phase[i]),
           p.is_fluid(i) ? 0.0 : 1.0});
  }
}

}  // namespace bridge
