// probes.csv (see sph/scene/probe_output.hpp).
#include <fmt/core.h>

#include <limits>
#include <sph/diag/probes.hpp>
#include <sph/io/text_output.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/probe_output.hpp>

namespace sph {

ProbeOutput::ProbeOutput(const SceneConfig& cfg, const std::string& path, long keep_bytes,
                         std::vector<Real> next)
    : probes_(cfg.probes),
      kernel_(cfg.discretisation.kernel),
      h_(cfg.h()),
      start_(cfg.time.start),
      next_(std::move(next)) {
  const std::vector<std::string> cols = {"time_s",     "probe",     "point",      "x_m",
                                         "y_m",        "p_Pa",      "vx_m_per_s", "vy_m_per_s",
                                         "kernel_sum", "neighbours"};
  if (keep_bytes >= 0)
    csv_ = std::make_unique<io::CsvWriter>(path, cols, keep_bytes);
  else
    csv_ = std::make_unique<io::CsvWriter>(path, cols);
  next_.resize(probes_.size(), -std::numeric_limits<Real>::infinity());
  for (const ProbeConfig& pr : probes_)
    for (int i = 0; i < pr.count; ++i) points_.push_back(pr.point(i));
}

ProbeOutput::~ProbeOutput() = default;

long ProbeOutput::bytes() const { return csv_->bytes(); }

void ProbeOutput::record(Real t, const Particles<2>& p) {
  const Real eps = 1e-12;
  const auto due = [&](std::size_t k) { return t >= next_[k] - eps; };
  bool any = false;
  for (std::size_t k = 0; k < probes_.size(); ++k) any = any || due(k);
  if (!any) return;
  with_kernel<2>(kernel_, h_, [&](const auto& W) {
    const ProbeBins bins(p, points_, W.support());
    std::size_t at = 0;  // the first point of probe k in points_
    for (std::size_t k = 0; k < probes_.size(); at += probes_[k].count, ++k) {
      if (!due(k)) continue;
      const ProbeConfig& pr = probes_[k];
      const ProbeInterpolation method =
          pr.interpolation == "linear" ? ProbeInterpolation::linear : ProbeInterpolation::shepard;
      for (int i = 0; i < pr.count; ++i) {
        const Vec2& x = points_[at + i];
        const ProbeValue q = probe_value(p, W, bins, x, method);
        const bool wet = q.neighbours > 0;
        csv_->row_text(
            {fmt::format("{:.9g}", t), pr.name, fmt::format("{}", i), fmt::format("{:.6g}", x[0]),
             fmt::format("{:.6g}", x[1]), wet ? fmt::format("{:.9g}", q.p) : "",
             wet ? fmt::format("{:.6g}", q.v[0]) : "", wet ? fmt::format("{:.6g}", q.v[1]) : "",
             fmt::format("{:.4f}", q.kernel_sum), fmt::format("{}", q.neighbours)});
      }
      next_[k] = next_multiple(t, start_, pr.interval, eps);
    }
  });
}

}  // namespace sph
