// run_scene (a scene file's run through the driver, sph/scene/driver.hpp), its estimate for
// --dry-run, and the run folder's checkpoint records.
#include <fmt/core.h>
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sph/io/checkpoint.hpp>
#include <sph/io/text_output.hpp>
#include <sph/kernels/kernels.hpp>
#include <sph/scene/driver.hpp>
#include <sph/scene/restart.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sph/scene/simulation.hpp>
#include <stdexcept>
#include <type_traits>

namespace sph {

namespace fs = std::filesystem;

void prepare_output_dir(const std::string& dir, bool overwrite) {
  if (dir.empty()) throw std::runtime_error("no output folder given (--output DIR)");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw std::runtime_error("output path '" + dir + "' is not a folder");
    if (!fs::is_empty(dir, ec) && !overwrite)
      throw std::runtime_error(
          "output folder '" + dir +
          "' is not empty: pass --overwrite to replace its run, or choose another");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + dir + "': " + ec.message());
}

void save_run_folder(io::CheckpointData& d, const RunFolderState& s) {
  d.put("folder.snapshots", s.snapshots);
  d.put("folder.started", static_cast<std::uint8_t>(s.started));
  d.put("folder.next_row", s.next_row);
  d.put("folder.next_out", s.next_out);
  d.put("folder.last_snapshot_time", s.last_snapshot_time);
  d.put("folder.timeseries_bytes", s.timeseries_bytes);
  d.put_vector("folder.snapshot_times", s.snapshot_times);
  d.put_vector("folder.snapshot_sizes", s.snapshot_sizes);
  d.put("removals.by_side", s.removals.by_side);
  d.put_vector("removals.mass", s.removals.mass);
  d.put("folder.probes_bytes", s.probes_bytes);
  d.put_vector("folder.probe_next", s.probe_next);
}

RunFolderState load_run_folder(const io::CheckpointData& d) {
  RunFolderState s;
  s.snapshots = d.get<int>("folder.snapshots");
  s.started = d.get<std::uint8_t>("folder.started") != 0;
  s.next_row = d.get<Real>("folder.next_row");
  s.next_out = d.get<Real>("folder.next_out");
  s.last_snapshot_time = d.get<Real>("folder.last_snapshot_time");
  s.timeseries_bytes = d.get<long>("folder.timeseries_bytes");
  s.snapshot_times = d.get_vector<double>("folder.snapshot_times");
  s.snapshot_sizes = d.get_vector<Index>("folder.snapshot_sizes");
  s.removals.by_side = d.get<std::array<long, 4>>("removals.by_side");
  s.removals.mass = d.get_vector<Real>("removals.mass");
  if (d.has("folder.probes_bytes")) {  // checkpoints before probes have none
    s.probes_bytes = d.get<long>("folder.probes_bytes");
    s.probe_next = d.get_vector<Real>("folder.probe_next");
  }
  return s;
}

io::CheckpointData newest_valid_checkpoint(const std::string& dir, const std::string& program) {
  const auto all = io::list_checkpoints(dir);
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      return io::read_checkpoint(*it);
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}: warning: skipping {}\n", program, e.what());
    }
  }
  throw std::runtime_error("cannot resume: no valid checkpoint in '" + dir + "'");
}

std::string write_run_checkpoint(const std::string& dir, long step, const io::CheckpointData& d,
                                 int keep, const std::function<void()>& halfway,
                                 double run_wall_time) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir + "': " + ec.message());
  const std::string path = (fs::path(dir) / io::checkpoint_name(step)).string();
  // The record first: a kill between the two leaves a record without its checkpoint (pruned at
  // the next write), never a checkpoint without its record.
  const std::string record = io::checkpoint_record_path(path);
  if (std::isfinite(run_wall_time)) {
    nlohmann::ordered_json rec;
    rec["wall_time_s"] = run_wall_time;
    io::write_text_atomic(record, rec.dump() + "\n");
  } else {
    fs::remove(record, ec);  // an earlier leg's record of the same step would be wrong
  }
  io::write_checkpoint(path, d, halfway);
  io::prune_checkpoints(dir, keep);
  return path;
}

double checkpoint_wall_time(const std::string& path) {
  std::ifstream in(io::checkpoint_record_path(path));
  const auto rec = nlohmann::json::parse(in, nullptr, false);
  if (rec.is_object() && rec.contains("wall_time_s") && rec["wall_time_s"].is_number())
    return rec["wall_time_s"].get<double>();
  return std::numeric_limits<double>::quiet_NaN();
}

void check_resume_dir(const std::string& dir) {
  std::error_code ec;
  if (dir.empty()) throw std::runtime_error("no folder to resume given (--resume DIR)");
  if (!fs::is_directory(fs::path(dir) / "checkpoints", ec))
    throw std::runtime_error("cannot resume '" + dir +
                             "': it has no checkpoints/ folder (not a run folder, or a run that "
                             "wrote no checkpoint)");
}

void record_run_failure(const RunFolder* folder, const std::string& dir,
                        const std::string& what) try {
  const std::string path = (fs::path(dir) / "run.json").string();
  std::string text;
  if (folder) {
    io::JsonObject run = folder->record_json();
    run.set("completed", false).set("failure", what);
    text = run.str() + "\n";
  } else {  // the run folder did not open (a --resume on a full disk): the record before it
    std::ifstream in(path);
    auto run = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!run.is_object()) return;  // no record, so none that says completed
    run["completed"] = false;
    run["failure"] = what;
    text = run.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  }
  try {
    io::write_text_atomic(path, text);
    return;
  } catch (const std::exception&) {  // the disk is full: no room for the rewrite's second copy
  }
  // In place: truncating first frees the old record's blocks. The whole record, or failing
  // that, only the failure.
  if (io::write_text_in_place(path, text)) return;
  io::JsonObject brief;
  brief.set("completed", false).set("failure", what);
  io::write_text_in_place(path, brief.str() + "\n");
} catch (...) {  // out of memory: the error itself is reported by the caller
}

namespace {

template <class K>
SceneEstimate estimate_with(const SceneConfig& cfg, const K& kernel) {
  Simulation<2, K> sim(cfg, kernel);
  const auto& p = sim.particles();
  SceneEstimate e;
  e.particles = p.size();
  for (Index i = 0; i < p.size(); ++i) e.fluid += p.is_fluid(i);
  e.walls = e.particles - e.fluid;
  e.h = cfg.h();
  for (const auto& ph : cfg.phases) e.c0_max = std::max<double>(e.c0_max, ph.c0);
  const auto& n = cfg.numerics;
  if (n.time_step == TimeStepMode::fixed) {
    e.dt = n.dt;
    e.dt_limit = "fixed";
  } else {
    // Sound speed c0 (1 + 10%) for the density variation of weak compressibility.
    e.dt = n.cfl * e.h / (1.1 * e.c0_max);
    e.dt_limit = "cfl";
    const Real nu = sim.model().explicit_kinematic_viscosity();  // implicit phases: no limit
    if (nu > 0 && n.viscous_factor * e.h * e.h / nu < e.dt) {
      e.dt = n.viscous_factor * e.h * e.h / nu;
      e.dt_limit = "viscous";
    }
  }
  e.steps = (cfg.time.end - cfg.time.start) / e.dt;
  p.registry().for_each_bytes(
      [&](const std::string&, const void*, std::size_t bytes) { e.checkpoint_bytes += bytes; });
  e.memory_bytes = e.checkpoint_bytes + 16.0 * e.particles;  // + x_ref, the grid's arrays
  for (const auto& v : p.registry().output_views())
    e.snapshot_bytes += (v.type == io::DType::f64 ? 8.0 : 4.0) * v.components * e.particles;
  e.snapshots = cfg.output.snapshots
                    ? static_cast<int>(std::floor(
                          (cfg.time.end - cfg.time.start) / cfg.time.output_interval + 1e-9)) +
                          2
                    : 0;
  e.disk_bytes = e.snapshots * e.snapshot_bytes + cfg.checkpoint.keep * e.checkpoint_bytes;
  return e;
}

}  // namespace

SceneEstimate estimate_scene(const SceneConfig& cfg) {
  return with_kernel<2>(cfg.discretisation.kernel, cfg.h(),
                        [&](const auto& W) { return estimate_with(cfg, W); });
}

RunSummary run_scene(const SceneConfig& cfg, const DriveOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (opt.resume)
    check_resume_dir(opt.output_dir);
  else
    prepare_output_dir(opt.output_dir, opt.overwrite);
  return with_kernel<2>(cfg.discretisation.kernel, cfg.h(), [&](const auto& W) {
    Simulation<2, std::decay_t<decltype(W)>> sim(cfg, W);
    return drive(sim, cfg, opt);
  });
}

RunSummary run_scene(const SceneConfig& cfg, const RunOptions& opt) {
  DriveOptions d;
  static_cast<RunOptions&>(d) = opt;
  d.program = "sph_run";
  return run_scene(cfg, d);
}

}  // namespace sph
