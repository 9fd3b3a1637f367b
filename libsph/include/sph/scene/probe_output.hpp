#pragma once
/// probes.csv of a run folder: the scene's [[probes]] sampled at the first step at or after each
/// multiple of their interval (diag/probes.hpp), one row per probe point and sample:
///   time_s, probe, point, x_m, y_m, p_Pa, vx_m_per_s, vy_m_per_s, kernel_sum, neighbours
/// (p and v empty where no fluid particle is within the support).
#include <memory>
#include <sph/particles/particles.hpp>
#include <sph/scene/config.hpp>
#include <string>
#include <vector>

namespace sph {

namespace io {
class CsvWriter;
}

class ProbeOutput {
 public:
  /// Starts `path` with its header; `keep_bytes` >= 0 continues it from a checkpoint (cut to
  /// that length), with each probe's next sample time `next` as the checkpoint recorded it.
  ProbeOutput(const SceneConfig& cfg, const std::string& path, long keep_bytes = -1,
              std::vector<Real> next = {});
  ~ProbeOutput();
  /// Writes the rows of the probes due at time t (all of them at the first call).
  void record(Real t, const Particles<2>& p);
  long bytes() const;
  const std::vector<Real>& next() const noexcept { return next_; }

 private:
  std::vector<ProbeConfig> probes_;
  std::string kernel_;
  Real h_, start_;            ///< [m] smoothing length, [s] time.start
  std::vector<Vec2> points_;  ///< [m] every probe's points, probe by probe
  std::unique_ptr<io::CsvWriter> csv_;
  std::vector<Real> next_;  ///< [s] each probe's next sample time (-inf: not sampled yet)
};

}  // namespace sph
