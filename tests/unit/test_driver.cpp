// The run driver (sph/scene/driver.hpp): observers sampled at exact times, told of each snapshot,
// ending a run early; a run stopped by --max-steps and resumed gives its observers the same
// samples, bit for bit, as the uninterrupted run, and so does a finished run extended to a later
// end time; a stop raised on a step that lands on a sample time keeps that sample.
#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/simulation.hpp>
#include <vector>

using namespace sph;

namespace {

const char* column = R"(
[domain]
min = [-0.1, -0.1]
max = [1.1, 0.6]
[time]
end = 0.1
output_interval = 0.02
progress_interval = 1e9
[checkpoint]
wall_interval = 0
[discretisation]
dx = 0.02
[phases.water]
c0 = 15.0
[[blocks]]
phase = "water"
min = [0.0, 0.0]
max = [0.2, 0.4]
[[walls]]
shape = "tank"
min = [0.0, 0.0]
max = [1.0, 0.5]
)";

using Sim = Simulation<2, CubicSpline<2>>;

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sph_test_driver_" + name);
  std::filesystem::remove_all(dir);
  prepare_output_dir(dir.string(), false);
  return dir.string();
}

/// What a measuring client keeps: the sample times and the sum of |v| over fluid particles at
/// each, saved into and restored from the checkpoint.
struct Recorder {
  std::vector<Real> times, speed_sums;
  Observer<Sim> observer() {
    Observer<Sim> o;
    o.sample = [this](Sim& sim) {
      const auto& p = sim.particles();
      Real sum = 0;
      for (Index i = 0; i < p.size(); ++i)
        if (p.is_fluid(i)) sum += std::hypot(p.v[i][0], p.v[i][1]);
      times.push_back(sim.time());
      speed_sums.push_back(sum);
    };
    o.save = [this](io::CheckpointData& d) {
      d.put_vector("test.times", times);
      d.put_vector("test.speed_sums", speed_sums);
    };
    o.restore = [this](const io::CheckpointData& d) {
      times = d.get_vector<Real>("test.times");
      speed_sums = d.get_vector<Real>("test.speed_sums");
    };
    return o;
  }
};

}  // namespace

TEST_CASE("driver: observers sample at exact times and see every snapshot", "[driver]") {
  const auto cfg = parse_scene_config(column, "column");
  const CubicSpline<2> W(cfg.h());
  Sim sim(cfg, W);
  DriveOptions opt;
  opt.output_dir = fresh_dir("samples");
  opt.progress = false;
  opt.sample_interval = 0.03;
  opt.exact_times = {0.05};
  Recorder rec;
  std::vector<int> snapshots;
  auto o = rec.observer();
  o.output = [&](const Sim&, int k) { snapshots.push_back(k); };
  const RunSummary s = drive(sim, cfg, opt, {o});
  // time.start, the multiples of 0.03, the exact time 0.05 and time.end, each to round-off.
  const std::vector<Real> want = {0.0, 0.03, 0.05, 0.06, 0.09, 0.1};
  REQUIRE(rec.times.size() == want.size());
  for (std::size_t k = 0; k < want.size(); ++k) CHECK(std::abs(rec.times[k] - want[k]) < 1e-12);
  CHECK(!s.stopped);
  CHECK(std::abs(s.end_time - 0.1) < 1e-12);
  // Snapshots at 0, 0.02, ..., 0.1 (the last written by finish()), each reported in order.
  REQUIRE(s.snapshots == 6);
  CHECK(snapshots == std::vector<int>{0, 1, 2, 3, 4, 5});
}

TEST_CASE("driver: an observer that is done ends the run there, completed", "[driver]") {
  const auto cfg = parse_scene_config(column, "column");
  const CubicSpline<2> W(cfg.h());
  Sim sim(cfg, W);
  DriveOptions opt;
  opt.output_dir = fresh_dir("done");
  opt.progress = false;
  opt.sample_interval = 0.01;
  Observer<Sim> o;
  o.done = [](const Sim& s) { return s.time() > 0.035; };
  const RunSummary s = drive(sim, cfg, opt, {o});
  CHECK(!s.stopped);
  CHECK(std::abs(s.end_time - 0.04) < 1e-12);
}

// The driver keeps nothing of its sampling in checkpoints (the next sample time follows from the
// time), so this also covers checkpoints of builds before it.
TEST_CASE("driver: stopped by max_steps and resumed, observers continue bit for bit", "[driver]") {
  const auto cfg = parse_scene_config(column, "column");
  const CubicSpline<2> W(cfg.h());
  DriveOptions opt;
  opt.progress = false;
  opt.sample_interval = 0.007;  // the stop falls inside a sampling interval
  Recorder straight, resumed;
  long steps = 0;
  {
    Sim sim(cfg, W);
    opt.output_dir = fresh_dir("straight");
    steps = drive(sim, cfg, opt, {straight.observer()}).steps;
  }
  opt.output_dir = fresh_dir("resumed");
  {
    Sim sim(cfg, W);
    opt.max_steps = steps / 2;
    const RunSummary s = drive(sim, cfg, opt, {resumed.observer()});
    REQUIRE(s.stopped);
    REQUIRE(s.steps == steps / 2);
  }
  resumed = Recorder{};  // forget the first part: the checkpoint must bring it back
  {
    Sim sim(cfg, W);
    opt.max_steps = -1;
    opt.resume = true;
    const RunSummary s = drive(sim, cfg, opt, {resumed.observer()});
    CHECK(s.resumed_from == steps / 2);
    CHECK(s.steps == steps);
  }
  REQUIRE(resumed.times.size() == straight.times.size());
  CHECK(resumed.times == straight.times);
  CHECK(resumed.speed_sums == straight.speed_sums);  // the same states, bit for bit
}

// A stop requested during the step that lands on a sample time (a signal arriving then) must
// come after that sample: the resumed run's next sample lies after the checkpoint's time, so a
// sample skipped at the stop would be lost for good (found once in 212 suite runs; here forced).
TEST_CASE("driver: a stop on a step that lands on a sample time keeps that sample", "[driver]") {
  const auto cfg = parse_scene_config(column, "column");
  const CubicSpline<2> W(cfg.h());
  DriveOptions opt;
  opt.progress = false;
  opt.sample_interval = 0.01;
  Recorder straight, resumed;
  {
    Sim sim(cfg, W);
    opt.output_dir = fresh_dir("stop_straight");
    drive(sim, cfg, opt, {straight.observer()});
  }
  REQUIRE(straight.times.size() == 11);  // 0, 0.01, ..., 0.1
  volatile std::sig_atomic_t stop = 0;
  opt.output_dir = fresh_dir("stop_on_sample");
  Real stopped_at = -1;
  {
    Sim sim(cfg, W);
    opt.stop = &stop;
    // Raised after the step that reaches t = 0.03 s and before the driver samples it.
    opt.after_step = [&](Particles<2>&, long) {
      if (!stop && std::abs(sim.time() - 0.03) < 1e-12) {
        stop = 1;
        stopped_at = sim.time();
      }
    };
    const RunSummary s = drive(sim, cfg, opt, {resumed.observer()});
    REQUIRE(s.stopped);
    REQUIRE(std::abs(stopped_at - 0.03) < 1e-12);
    CHECK(std::abs(s.end_time - 0.03) < 1e-12);
    // The stopped run has the sample of the step it stopped on.
    REQUIRE(resumed.times.size() == 4);
    CHECK(std::abs(resumed.times.back() - 0.03) < 1e-12);
  }
  resumed = Recorder{};  // the checkpoint brings the samples back
  {
    Sim sim(cfg, W);
    opt.stop = nullptr;
    opt.after_step = nullptr;
    opt.resume = true;
    drive(sim, cfg, opt, {resumed.observer()});
  }
  CHECK(resumed.times == straight.times);
  CHECK(resumed.speed_sums == straight.speed_sums);
}

TEST_CASE("driver: a finished run extended to a later end time is the longer run, bit for bit",
          "[driver]") {
  auto cfg = parse_scene_config(column, "column");
  cfg.checkpoint.interval = 0.03;  // the final checkpoint is the one to extend
  const CubicSpline<2> W(cfg.h());
  DriveOptions opt;
  opt.progress = false;
  opt.sample_interval = 0.007;  // 0.05 is no sample time: the short run's last step is shortened
  Recorder straight, extended;
  long steps = 0;
  {
    Sim sim(cfg, W);
    opt.output_dir = fresh_dir("longer");
    steps = drive(sim, cfg, opt, {straight.observer()}).steps;
  }
  auto shorter = cfg;
  shorter.time.end = 0.05;
  opt.output_dir = fresh_dir("extended");
  {
    Sim sim(shorter, W);
    const RunSummary s = drive(sim, shorter, opt, {extended.observer()});
    REQUIRE(s.end_time == 0.05);  // the short run still ends exactly at its end time
    REQUIRE(extended.times.back() == 0.05);
  }
  extended = Recorder{};  // the checkpoint brings back what it had before its shortened step
  {
    Sim sim(cfg, W);
    opt.resume = true;
    const RunSummary s = drive(sim, cfg, opt, {extended.observer()});
    CHECK(s.steps == steps);
  }
  REQUIRE(extended.times.size() == straight.times.size());
  CHECK(extended.times == straight.times);
  CHECK(extended.speed_sums == straight.speed_sums);  // the same states, bit for bit
}
