#pragma once
/// What convergence reads back from a finished run folder: the cost (particles, steps, wall time,
/// from run.json or bridge_scour's summary.json), fronts from its snapshots, and the dam break's
/// surge front against Martin & Moyce (1952).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sph/diag/front.hpp>
#include <sph/io/hdf5_snapshot.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/json.hpp"

namespace convergence {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// y(t) by linear interpolation in a series sorted by t; the end values outside it.
inline double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  if (t.empty()) return kNaN;
  if (at <= t.front()) return y.front();
  if (at >= t.back()) return y.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin());
  const double w = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

/// The cost of a run, as its app recorded it.
struct Cost {
  long particles = 0, steps = 0;
  double end_time = kNaN;        ///< [s] simulated
  double wall_time = kNaN;       ///< [s] the app's own wall time of the run (set-up, steps, output)
  int evaluations_per_step = 2;  ///< force evaluations per step (sph::evaluations_per_step)
  /// Particles x force evaluations / wall time [1/s].
  double particle_steps_per_second() const {
    return wall_time > 0 ? evaluations_per_step * static_cast<double>(particles) *
                               static_cast<double>(steps) / wall_time
                         : kNaN;
  }
};

/// The cost from a JSON record with "particles", "steps", "end_time_s", "wall_time_s" and
/// "completed" (run.json of sph_run, summary.json of bridge_scour), for a scene whose integrator
/// evaluates the rates `evaluations_per_step` times a step. Throws if one is missing.
inline Cost read_cost(const std::string& path, int evaluations_per_step) {
  const auto j = sph::apps::read_json_file(path);
  if (!j) throw std::runtime_error(path + " is missing or not valid JSON");
  if (!sph::apps::is_true(sph::apps::member(j.get(), "completed")))
    throw std::runtime_error(path + " does not say completed");
  const auto number = [&](const char* key) {
    const sph::apps::Json* v = sph::apps::member(j.get(), key);
    if (!v || !v->is_number()) throw std::runtime_error(fmt::format("{} has no '{}'", path, key));
    return v->get<double>();
  };
  Cost c;
  c.particles = static_cast<long>(number("particles"));
  c.steps = static_cast<long>(number("steps"));
  c.end_time = number("end_time_s");
  c.wall_time = number("wall_time_s");
  c.evaluations_per_step = evaluations_per_step;
  return c;
}

/// Whether run folder `dir` holds a completed run (run.json) of the resolved scene `config_json`.
inline bool completed_run_of(const std::string& dir, const std::string& config_json) {
  const auto run = sph::apps::read_json_file(dir + "/run.json");
  const sph::apps::Json* cfg = sph::apps::member(run.get(), "config");
  if (!sph::apps::is_true(sph::apps::member(run.get(), "completed")) || !cfg) return false;
  // The same values and members in the same order (ordered_json compares in order).
  const auto want = sph::apps::Json::parse(config_json, nullptr, /*allow_exceptions=*/false);
  return !want.is_discarded() && *cfg == want;
}

/// A number of a JSON file, NaN if it is null; throws if the file or key is missing.
inline double read_json_number(const std::string& path, const char* key) {
  const auto j = sph::apps::read_json_file(path);
  if (!j) throw std::runtime_error(path + " is missing or not valid JSON");
  const sph::apps::Json* v = sph::apps::member(j.get(), key);
  if (!v) throw std::runtime_error(fmt::format("{} has no '{}'", path, key));
  return sph::apps::number_or_nan(v);
}

/// The leading edge [m] of particles at `xs` advancing along +x from `start`: the particles are
/// followed in x order from `start` while each lies less than `max_gap` beyond the last one
/// reached (those behind `start` are skipped); the edge is the last one's centre + dx/2, the edge
/// of its volume, or `start` if none lies within max_gap of it. Exact: no bins, so the value
/// moves continuously with the particles (the run folder's front_x_m and bridge_scour's front
/// are right edges of 2 dx bins, steps of 2 dx, which hide the convergence of an O(dx) quantity).
inline double leading_edge(std::vector<double> xs, double start, double max_gap, double dx) {
  std::sort(xs.begin(), xs.end());
  const auto end = sph::chain_end(xs, start, max_gap);
  return end ? *end + dx / 2 : start;
}

/// A front [m] against time [s], one value per snapshot.
struct FrontSeries {
  std::vector<double> t, x;
};

/// The front of every snapshot_*.h5 of run folder `dir`, in time order; `front_of` maps a
/// snapshot to its front. Throws std::runtime_error if there is none.
template <class F>
FrontSeries snapshot_fronts(const std::string& dir, F&& front_of) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5")
      files.push_back(e.path().string());
  }
  if (files.empty())
    throw std::runtime_error(dir +
                             " has no snapshots (the fronts are read from them: keep "
                             "output.snapshots = true)");
  std::sort(files.begin(), files.end());
  FrontSeries s;
  for (const auto& f : files) {
    const sph::io::Snapshot snap = sph::io::read_snapshot(f);
    s.t.push_back(snap.time);
    s.x.push_back(front_of(snap));
  }
  return s;
}

/// The x positions of a snapshot's fluid particles (of `phase`, or all if < 0) whose centre
/// lies above `y_min` (- infinity: all) [m].
inline std::vector<double> fluid_x(const sph::io::Snapshot& s, int phase = -1,
                                   double y_min = -std::numeric_limits<double>::infinity()) {
  const auto& x = s.f64.at("x");
  const auto& kind = s.i32.at("kind");
  const auto& ph = s.i32.at("phase");
  std::vector<double> out;
  for (std::size_t i = 0; i < static_cast<std::size_t>(s.n); ++i)
    if (kind[i] == 0 && (phase < 0 || ph[i] == phase) && x[2 * i + 1] > y_min)
      out.push_back(x[2 * i]);
  return out;
}

/// A surge-front reference: dimensionless times T = t sqrt(2 g / a) and fronts Z = x_front / a.
struct FrontReference {
  std::string path;
  std::vector<double> T, Z;
};

/// Two numbers a line, '#' comments (tests/data/lethe_martin_moyce_n2eq2.txt). Throws if the
/// file cannot be read or holds no data.
inline FrontReference read_front_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the reference data " + path);
  FrontReference r{path, {}, {}};
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double T, Z;
    if (ss >> T >> Z) {
      r.T.push_back(T);
      r.Z.push_back(Z);
    }
  }
  if (r.T.empty()) throw std::runtime_error("no data in the reference file " + path);
  return r;
}

/// The front error against the experiment over its times within a run: the rms over the points
/// with 0 < T and t = T / sqrt(2 g / a) <= the run's last sample of (x_front(t) - x0 - Z a) / a,
/// x_front(t) interpolated in the run's series [-]. NaN if no point lies within the run.
struct FrontError {
  double rms_over_a = kNaN;  ///< [-]
  int points = 0;            ///< experimental points used
};
inline FrontError front_error(const FrontReference& ref, const std::vector<double>& t,
                              const std::vector<double>& x, double x0, double a, double g) {
  FrontError e;
  const double scale = std::sqrt(2 * g / a);
  double sum = 0;
  for (std::size_t k = 0; k < ref.T.size(); ++k) {
    const double tk = ref.T[k] / scale;
    if (!(ref.T[k] > 0) || tk > t.back() + 1e-9) continue;
    const double d = (interpolate(t, x, tk) - x0) / a - ref.Z[k];
    sum += d * d;
    ++e.points;
  }
  if (e.points) e.rms_over_a = std::sqrt(sum / e.points);
  return e;
}

}  // namespace convergence
