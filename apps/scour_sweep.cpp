// scour_sweep: bridge_scour over a grid of opening heights x sediment densities (the seed
// paper's section 5) x any further scene keys ([[axes]]), each case a bridge_scour subprocess in
// its own folder.
//   scour_sweep --config FILE --output OUT [--jobs J] [--threads T] [--set key=value ...] [--dx DX]
//   scour_sweep ... --list | --list-unfinished | --case K | --merge   (distributed: Slurm,
//   parallel)
// (--threads-per-case: the old spelling of --threads.) Local mode prints "k of N cases done, ETA"
// as cases finish. Writes OUT/case_K_hbHB_rhoRHO/ (bridge_scour's run folder with its run.log,
// bridge_scour.log, status.json),
// OUT/sweep.csv, OUT/sweep.json, OUT/scour_vs_hb.png and OUT/scour_vs_rho.png
// (scripts/plot_sweep.py). docs/bridge.md ("Sweeps") describes the modes and every output.
// Exit codes: 0 every case done, 1 usage error, 2 sweep- or scene-file error (nothing written),
// 3 output-folder error, 4 a case failed or (--merge) is not finished, 5 stopped by a signal
// (SIGINT, SIGTERM, SIGHUP, SIGUSR1: the running cases checkpoint; the next run resumes them).
#include <fcntl.h>
#include <fmt/core.h>
#include <omp.h>
#include <sys/file.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sph/io/provenance.hpp>
#include <sph/io/text_output.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/bridge_template.hpp"
#include "common/command_line.hpp"
#include "common/json.hpp"
#include "common/resources.hpp"
#include "common/table.hpp"
#include "sweep/app_helpers.hpp"
#include "sweep/case_state.hpp"
#include "sweep/merge.hpp"
#include "sweep/plan.hpp"
#include "sweep/stop_signals.hpp"
#include "sweep/subprocess.hpp"
#include "sweep/sweep_config.hpp"

namespace {

namespace fs = std::filesystem;
using sph::Real;
using clock_type = std::chrono::steady_clock;
using sweep::Case;
using sweep::case_state;
using sweep::CaseLock;
using sweep::CaseState;
using sweep::Folders;
using sweep::hms;
using sweep::message_of;
using sweep::override_path;
using sweep::Plan;

namespace ec = sph::exit_code;

struct Options {
  std::string config = sph::apps::resource_path("configs/scour_sweep.toml");
  std::string output = "out/scour_sweep";
  std::vector<std::string> sets;
  int jobs = 0, threads = 0;  ///< 0: chosen from the core count
  double dx = -1;             ///< [m] --dx; < 0: the scene's
  int ensemble = 0;           ///< --ensemble N: overrides the sweep file's; 0: the file's
  int slurm_cpus = 0;         ///< SLURM_CPUS_PER_TASK, 0 if unset
  bool list = false, list_unfinished = false, merge = false;
  int case_index = -1;
  std::string app;  ///< bridge_scour; "" = next to this executable
  bool quiet = false;
};

// ---------------------------------------------------------------------------------------------
// Running cases

class Runner {
 public:
  Runner(const Plan& plan, const Options& opt, std::string app, int threads)
      : plan_(plan), opt_(opt), app_(std::move(app)), threads_(threads), t0_(clock_type::now()) {
    folders_.out = fs::path(opt.output);
  }

  /// Runs the unfinished cases among `which`, `jobs` at a time. Returns the number that did not
  /// end "ok" (failed, or left to another sweep holding their lock).
  int run(const std::vector<int>& which, int jobs) {
    std::vector<const Case*> todo;
    int not_ok = 0;
    total_ = static_cast<int>(which.size());
    for (int i : which) {
      const Case& k = plan_.cases[static_cast<std::size_t>(i)];
      const CaseState s = case_state(folders_, k);
      if (s.status == "ok") {
        say("{} finished earlier: skipped", describe(plan_, k));
        ++earlier_;
        continue;
      }
      todo.push_back(&k);
    }
    run_t0_ = clock_type::now();
    jobs = std::max(1, std::min(jobs, static_cast<int>(todo.size())));
    if (!todo.empty())
      say("{} case{} to run, {} at a time with {} thread{} each", todo.size(),
          todo.size() == 1 ? "" : "s", jobs, threads_, threads_ == 1 ? "" : "s");
    std::size_t next = 0;
    while ((next < todo.size() && !sweep::stop_requested()) || !running_.empty()) {
      while (next < todo.size() && static_cast<int>(running_.size()) < jobs &&
             !sweep::stop_requested())
        if (!start(*todo[next++])) ++not_ok;
      if (running_.empty()) continue;
      const sweep::ChildExit e = sweep::wait_any();
      if (e.pid < 0) break;
      auto it = running_.find(e.pid);
      if (it == running_.end()) continue;
      sweep::remove_child(e.pid);
      if (!finish(it->second, e)) ++not_ok;
      running_.erase(it);
      report_progress();
    }
    if (sweep::stop_requested()) {
      not_ok += static_cast<int>(todo.size() - next);
      say("stopped by signal {}: {} case{} interrupted (checkpoint written), {} not started; run "
          "the sweep again to resume",
          static_cast<int>(sweep::g_stop_signal), interrupted_, interrupted_ == 1 ? "" : "s",
          todo.size() - next);
    }
    return not_ok;
  }

 private:
  struct Job {
    const Case* k;
    clock_type::time_point t0;
    std::unique_ptr<CaseLock> lock;
    double runtime_before = 0;  ///< [s] earlier attempts' wall time (a resumed case)
  };

  /// "k of N cases done, ETA ...": the cases still to run at the mean wall time per case of
  /// this sweep (finished or failed; those done earlier do not count towards the rate).
  void report_progress() {
    ++ended_;
    if (sweep::stop_requested()) return;  // run() says what was interrupted
    const int done = earlier_ + ended_, left = total_ - done;
    const double el = std::chrono::duration<double>(clock_type::now() - run_t0_).count();
    say("{} of {} cases done{}", done, total_,
        left > 0 ? ", ETA " + sph::format_duration(el / ended_ * left) : "");
  }

  template <class... A>
  void say(fmt::format_string<A...> f, A&&... a) {
    if (opt_.quiet) return;
    const double el = std::chrono::duration<double>(clock_type::now() - t0_).count();
    fmt::print("scour_sweep [{}] {}\n", hms(el), fmt::format(f, std::forward<A>(a)...));
    std::fflush(stdout);
  }

  /// Clears what an earlier attempt left and starts bridge_scour; false if the case could not
  /// be started (another sweep holds it, or its folder cannot be written).
  bool start(const Case& k) {
    auto lock = std::make_unique<CaseLock>(folders_.lock_file(k));
    if (lock->held_elsewhere()) {
      say("{} is running in another sweep (its lock {} is held): left to it", describe(plan_, k),
          folders_.lock_file(k).string());
      return false;
    }
    const CaseState before = case_state(folders_, k);
    const fs::path part = folders_.partial_dir(k), dir = folders_.final_dir(k);
    // A case stopped by a signal (or killed) with this sweep's settings continues from its
    // newest checkpoint, a finished one run to an earlier time.end from its final checkpoint;
    // anything else starts again from an empty folder.
    const bool extend = before.extendable;
    const bool resume = before.resumable || extend;
    const double runtime_before =
        resume && std::isfinite(before.runtime_s) ? before.runtime_s : 0.0;
    std::error_code ec;
    if (!before.resumable) fs::remove_all(part, ec);
    if (!ec && extend) fs::rename(dir, part, ec);
    if (!ec) fs::remove_all(dir, ec);
    if (!ec) fs::create_directories(part, ec);
    if (!ec) ec = write_status(k, part, "running", -1, "", runtime_before);
    if (ec) {
      say("{} FAILED: cannot prepare {}: {}", describe(plan_, k), part.string(), ec.message());
      return false;
    }
    std::vector<std::string> argv = {app_,
                                     "--config",
                                     plan_.scene,
                                     "--output",
                                     fs::absolute(part).string(),
                                     resume ? "--resume" : "--overwrite",
                                     "--threads",
                                     std::to_string(threads_)};
    for (const std::string& s : k.sets) argv.insert(argv.end(), {"--set", s});
    const std::string log = (part / "bridge_scour.log").string();
    {
      // The command first, then its output; a resumed case appends to the earlier attempts'.
      std::FILE* f = std::fopen(log.c_str(), resume ? "a" : "w");
      if (f) {
        std::string cmd;
        for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
        fmt::print(f, "# scour_sweep: OMP_NUM_THREADS={} {}\n", threads_, cmd);
        std::fclose(f);
      }
    }
    const pid_t pid = sweep::spawn_logged(argv, log, threads_);
    sweep::add_child(pid);
    const char* why =
        extend   ? " (extending it to the new time.end from its final checkpoint)"
        : resume ? (before.status == "interrupted"
                        ? " (resuming from its checkpoint: it was interrupted)"
                        : " (resuming from its checkpoint: an earlier run was cut short)")
        : before.status == "failed"     ? " (it failed before: re-running)"
        : before.status == "incomplete" ? " (an earlier run was cut short: re-running)"
        : before.status == "interrupted"
            ? " (it was interrupted before its first checkpoint: re-running)"
        : before.status == "stale" ? " (its settings changed: re-running)"
                                   : "";
    say("{} started{}", describe(plan_, k), why);
    running_.emplace(pid, Job{&k, clock_type::now(), std::move(lock), runtime_before});
    return true;
  }

  /// The case's status.json in `dir`: what ran, how it ended, the wall time of all its attempts.
  std::error_code write_status(const Case& k, const fs::path& dir, const std::string& status,
                               int code, const std::string& reason, double runtime) {
    sph::io::JsonObject st;
    st.set("program", "scour_sweep")
        .set("version", sph::io::version())
        .set("git_hash", sph::io::git_hash())
        .set("case", k.c.index)
        .set("opening_height_m", k.c.opening_height)
        .set("sediment_density_kg_per_m3", k.c.sediment_density)
        .set("status", status)
        .set("exit_code", code)
        .set("reason", reason)
        .set("runtime_s", runtime)
        .set("threads", threads_)
        .set("host", sph::io::host_name())
        .set("config_hash", k.config_hash)
        .set("extend_hash", k.extend_hash)
        .set("end_time_s", k.end_time)
        .set("log", "bridge_scour.log");
    try {
      st.write((dir / "status.json").string());
    } catch (const std::exception&) {
      return std::make_error_code(std::errc::io_error);
    }
    return {};
  }

  /// Records how bridge_scour ended in status.json and moves the folder to its final name.
  bool finish(const Job& job, const sweep::ChildExit& e) {
    const Case& k = *job.k;
    const double runtime =
        job.runtime_before + std::chrono::duration<double>(clock_type::now() - job.t0).count();
    const fs::path part = folders_.partial_dir(k), dir = folders_.final_dir(k);
    // Stopped by a signal (ours, passed on, or the cluster's): it stays in its .partial folder.
    if (e.code == ec::stopped || (sweep::stop_requested() && e.signal)) {
      const bool ckpt = sweep::has_checkpoint(part);
      write_status(k, part, "interrupted", e.code,
                   e.signal ? fmt::format("killed by signal {}", e.signal) : "stopped by a signal",
                   runtime);
      ++interrupted_;
      say("{} interrupted after {}{}", describe(plan_, k), sph::format_duration(runtime),
          ckpt ? ": checkpoint written, the next run resumes it"
               : " before its first checkpoint: the next run starts it again");
      return false;
    }
    std::string reason;
    if (e.signal)
      reason = fmt::format("killed by signal {}", e.signal);
    else if (e.code != 0)
      reason = fmt::format("bridge_scour exited with code {}", e.code);
    else if (!fs::exists(part / "summary.json"))
      reason = "bridge_scour wrote no summary.json";
    const bool ok = reason.empty();
    std::error_code ec = write_status(k, part, ok ? "ok" : "failed", e.code, reason, runtime);
    if (!ec) fs::rename(part, dir, ec);
    const std::string log = ((ec ? part : dir) / "bridge_scour.log").string();
    if (ec) {
      say("{} FAILED: cannot record it in {}: {}", describe(plan_, k), dir.string(), ec.message());
      return false;
    }
    if (ok)
      say("{} finished in {}", describe(plan_, k), sph::format_duration(runtime));
    else
      say("{} FAILED ({}) after {}; log: {}", describe(plan_, k), reason,
          sph::format_duration(runtime), log);
    return ok;
  }

  const Plan& plan_;
  const Options& opt_;
  std::string app_;
  int threads_;
  Folders folders_;
  clock_type::time_point t0_, run_t0_;
  std::map<pid_t, Job> running_;
  int total_ = 0, earlier_ = 0, ended_ = 0;  ///< cases of run(), done before it, ended in it
  int interrupted_ = 0;                      ///< cases stopped by a signal in run()
};

/// Writes OUT/sweep.csv, sweep.json and the plots and prints the table (sweep/merge.cpp).
int merge(const Plan& plan, const Options& opt) {
  return sweep::merge(
      {plan.cases, plan.sweep.axes, opt.output, opt.config, plan.scene, plan.sets, opt.quiet});
}

/// bridge_scour next to this executable (build/bin/), or the one given.
std::string find_app(const std::string& given) {
  if (!given.empty()) return fs::absolute(given).string();
  return (sweep::executable_dir() / "bridge_scour").string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "libsph: bridge_scour over a grid of opening heights x sediment densities (seed section 5) "
      "x any further scene keys ([[axes]] in the sweep file)"};
  Options opt;
  cli.add_option("--config,-c", opt.config, "sweep file (configs/scour_sweep.toml)")
      ->capture_default_str();
  cli.add_option("--output,-o", opt.output, "sweep folder: one sub-folder per case")
      ->capture_default_str();
  cli.add_option("--set", opt.sets,
                 "scene override for every case, after the sweep file's, e.g. --set time.end=0.5");
  cli.add_option("--ensemble", opt.ensemble,
                 "N runs per (hb, rho_s) whose initial positions differ by a seeded offset far "
                 "below dx (the sweep file's 'perturbation'): mean and standard deviation in "
                 "ensemble.csv (overrides the file's 'ensemble')")
      ->check(CLI::Range(1, 1000));
  cli.add_option("--jobs,-j", opt.jobs, "cases at a time (default: cores / threads per case)")
      ->check(CLI::Range(1, 1024));
  cli.add_option("--threads,--threads-per-case", opt.threads,
                 "OpenMP threads of each case (default: 1; with --case, SLURM_CPUS_PER_TASK, "
                 "else OMP_NUM_THREADS, else all cores)")
      ->check(CLI::Range(1, 1024));
  // Slurm's cores per task: read by CLI11 from the environment of a job-array task.
  cli.add_option("--slurm-cpus-per-task", opt.slurm_cpus,
                 "threads of the case with --case when --threads-per-case is not given (set by "
                 "Slurm)")
      ->envname("SLURM_CPUS_PER_TASK")
      ->check(CLI::Range(1, 1024))
      ->group("Slurm");
  auto* list = cli.add_flag(
      "--list", opt.list, "print the cases: K hb rho_s [further axes' values] folder, one a line");
  auto* unfinished = cli.add_flag("--list-unfinished", opt.list_unfinished,
                                  "print K of each case not finished in --output, comma-separated "
                                  "(what a job array still has to run)");
  auto* one = cli.add_option("--case", opt.case_index, "run case K alone (job arrays)")
                  ->check(CLI::Range(0, 1 << 30));
  auto* merge_flag =
      cli.add_flag("--merge", opt.merge, "collect the finished cases: sweep.csv, table, plots");
  list->excludes(one)->excludes(merge_flag)->excludes(unfinished);
  unfinished->excludes(one)->excludes(merge_flag);
  one->excludes(merge_flag);
  cli.add_option("--bridge-scour", opt.app,
                 "the bridge_scour executable (default: the one next to scour_sweep)");
  cli.add_flag("--quiet,-q", opt.quiet, "no progress lines or table");
  sph::add_dx_shorthand(cli, opt.dx);
  sph::add_version_flag(cli);
  cli.footer(
      sph::exit_code_footer({ec::done, ec::usage, ec::scene, ec::output, ec::run, ec::stopped}));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(cli, e, "scour_sweep");
  }
  sph::add_dx_override(opt.sets, opt.dx);

  Plan plan;
  try {
    const bool runs_here = !(opt.list || opt.list_unfinished || opt.merge);
    plan = sweep::make_plan(opt.config, opt.ensemble, opt.sets, runs_here);
    if (opt.case_index >= static_cast<int>(plan.cases.size()))
      throw sph::ConfigError("--case", "",
                             fmt::format("case {} does not exist: {} has cases 0 ... {}",
                                         opt.case_index, opt.config, plan.cases.size() - 1));
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "scour_sweep: error: {}\n", e.what());
    return ec::scene;
  }

  if (opt.list) {
    for (const Case& k : plan.cases) {
      fmt::print("{} {} {}", k.c.index, k.c.opening_height, k.c.sediment_density);
      for (std::size_t q = 0; q < plan.sweep.axes.size(); ++q)
        fmt::print(" {}", plan.sweep.axes[q].labels[static_cast<std::size_t>(k.c.axis_value[q])]);
      fmt::print(" {}\n", k.c.folder);
    }
    return 0;
  }

  if (opt.list_unfinished) {
    const Folders folders{fs::path(opt.output)};
    std::string ks;
    for (const Case& k : plan.cases)
      if (case_state(folders, k).status != "ok")
        ks += (ks.empty() ? "" : ",") + std::to_string(k.c.index);
    fmt::print("{}\n", ks);
    return 0;
  }

  const std::string app = find_app(opt.app);
  if (!opt.merge && access(app.c_str(), X_OK) != 0) {
    fmt::print(stderr,
               "scour_sweep: error: no bridge_scour executable at {} (build it, or pass "
               "--bridge-scour PATH)\n",
               app);
    return ec::usage;
  }
  std::error_code ec;
  if (opt.merge) {
    if (!fs::is_directory(opt.output, ec)) {
      fmt::print(stderr, "scour_sweep: error: nothing to merge: {} is not a sweep folder\n",
                 opt.output);
      return ec::output;
    }
  } else {
    fs::create_directories(opt.output, ec);
    if (ec || !fs::is_directory(opt.output)) {
      fmt::print(stderr, "scour_sweep: error: cannot create output folder {}: {}\n", opt.output,
                 ec ? ec.message() : "a file is in the way");
      return ec::output;
    }
  }

  if (!opt.merge) sweep::install_stop_handler();
  try {
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    if (opt.merge) return merge(plan, opt) == 0 ? 0 : ec::run;
    if (opt.case_index >= 0) {
      int threads = opt.threads;
      if (threads <= 0) threads = opt.slurm_cpus;
      if (threads <= 0) threads = omp_get_max_threads();  // OMP_NUM_THREADS, else all cores
      Runner runner(plan, opt, app, threads);
      const int not_ok = runner.run({opt.case_index}, 1);
      return sweep::stop_requested() ? ec::stopped : not_ok == 0 ? 0 : ec::run;
    }
    // Local mode. The default is one thread per case and as many cases as cores: on this
    // 2-core machine 2 cases x 1 thread beat 1 case x 2 threads (docs/bridge.md, "Sweeps").
    int jobs = opt.jobs, threads = opt.threads;
    if (jobs <= 0 && threads <= 0) threads = 1;
    if (threads <= 0) threads = std::max(1, cores / jobs);
    if (jobs <= 0) jobs = std::max(1, cores / threads);
    if (jobs * threads > cores)
      fmt::print(stderr,
                 "scour_sweep: warning: {} cases x {} threads is more than the {} cores: the "
                 "cases will slow each other down\n",
                 jobs, threads, cores);
    if (!opt.quiet) {
      std::string grid =
          fmt::format("{} opening heights x {} sediment densities",
                      plan.sweep.opening_heights.size(), plan.sweep.sediment_densities.size());
      for (const auto& a : plan.sweep.axes) grid += fmt::format(" x {} {}", a.values.size(), a.key);
      if (plan.sweep.ensemble > 1) grid += fmt::format(" x {} members", plan.sweep.ensemble);
      fmt::print("scour_sweep: {} cases ({}) of {} -> {}\n", plan.cases.size(), grid, opt.config,
                 opt.output);
    }
    std::vector<int> all;
    for (const Case& k : plan.cases) all.push_back(k.c.index);
    Runner runner(plan, opt, app, threads);
    const int failed = runner.run(all, jobs);
    const int not_ok = merge(plan, opt);
    if (sweep::stop_requested()) return ec::stopped;
    return failed == 0 && not_ok == 0 ? 0 : ec::run;
  } catch (const std::exception& e) {
    fmt::print(stderr, "scour_sweep: error: {}\n", e.what());
    return ec::output;
  }
}
