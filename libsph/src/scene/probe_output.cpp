// probes.csv (see sph/scene/probe_output.hpp).
#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <sph/diag/probes.hpp>
#include <sph/io/text_output.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/probe_output.hpp>

namespace sph {

ProbeOutput::ProbeOutput(const SceneConfig& cfg, const std::string& path, long keep_bytes,
                         std::vector<Real> next)
    : cfg_(cfg), next_(std::move(next)) {
  const std::vector<std::string> cols = {"time_s",     "probe",     "point",      "x_m",
                                         "y_m",        "p_Pa",      "vx_m_per_s", "vy_m_per_s",
                                         "kernel_sum", "neighbours"};
  if (keep_bytes >= 0)
    csv_ = std::make_unique<io::CsvWriter>(path, cols, keep_bytes);
  else
    csv_ = std::make_unique<io::CsvWriter>(path, cols);
  next_.resize(cfg.probes.size(), -std::numeric_limits<Real>::infinity());
}

ProbeOutput::~ProbeOutput() = default;

long ProbeOutput::bytes() const { return csv_->bytes(); }

void ProbeOutput::record(Real t, const Particles<2>& p) {
  const Real eps = 1e-12;
  std::vector<Vec2> points;  // of the probes due now
  std::vector<std::size_t> due;
  for (std::size_t k = 0; k < cfg_.probes.size(); ++k) {
    if (t < next_[k] - eps) continue;
    due.push_back(k);
    for (int i = 0; i < cfg_.probes[k].count; ++i) points.push_back(cfg_.probes[k].point(i));
  }
  if (due.empty()) return;
  with_kernel<2>(cfg_.discretisation.kernel, cfg_.h(), [&](const auto& W) {
    const ProbeBins bins(p, points, W.support());
    std::size_t at = 0;
    for (std::size_t k : due) {
      const ProbeConfig& pr = cfg_.probes[k];
      for (int i = 0; i < pr.count; ++i, ++at) {
        const ProbeValue q = probe_value(p, W, bins, points[at]);
        const bool wet = q.neighbours > 0;
        csv_->row_text({fmt::format("{:.9g}", t), pr.name, fmt::format("{}", i),
                        fmt::format("{:.6g}", points[at][0]), fmt::format("{:.6g}", points[at][1]),
                        wet ? fmt::format("{:.9g}", q.p) : "",
                        wet ? fmt::format("{:.6g}", q.v[0]) : "",
                        wet ? fmt::format("{:.6g}", q.v[1]) : "",
                        fmt::format("{:.4f}", q.kernel_sum), fmt::format("{}", q.neighbours)});
      }
      next_[k] = next_multiple(t, cfg_.time.start, pr.interval, eps);
    }
  });
}

}  // namespace sph
