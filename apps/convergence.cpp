// convergence: a case at a ladder of particle spacings: the cost of each level, the error of the
// case's quantity of interest, the observed order of convergence and the Grid Convergence Index
// (docs/performance.md, "Cost and accuracy").
//   convergence CASE --dx LIST [--output DIR] [--threads N] [--end-time T] [--set key=value ...]
//               [--config FILE] [--front-time T] [--knobs] [--knob-dx M] [--overwrite]
//               [--reuse] [-q]            (--dp and --knob-dp: the old spellings)
// CASE dam_break: sph_run on configs/dam_break.toml; the surge front against Martin & Moyce
// (1952), and the front at the end time (or --front-time) for the order. CASE bridge_scour:
// bridge_scour on configs/bridge_scour.toml; the wave front at t = 0.6 s and the maximum scour
// depth at the end time, against the finest level. Fronts are leading particle edges read from
// the snapshots (apps/convergence/measure.hpp).
// Each run is a subprocess of the app next to this executable, in its own folder OUT/dp_DP/ (or
// OUT/knob_.../ with --knobs). Writes OUT/convergence.csv, OUT/knobs.csv, OUT/summary.json and
// OUT/cost_accuracy.png (scripts/plot_convergence.py).
// Exit codes: 0 done, 1 usage error (a bad --dx list), 2 scene- or reference-file error or a run
// too large for the machine (nothing written), 3 output-folder error, 4 a run failed (the others
// still run and are reported).
#include <fmt/core.h>
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sph/diag/convergence.hpp>
#include <sph/io/text_output.hpp>
#include <sph/scene/config.hpp>
#include <sph/scene/run.hpp>
#include <sph/scene/run_folder.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/command_line.hpp"
#include "common/json.hpp"
#include "common/resources.hpp"
#include "common/table.hpp"
#include "convergence/dp_list.hpp"
#include "convergence/measure.hpp"
#include "convergence/plan.hpp"
#include "convergence/report.hpp"
#include "convergence/study.hpp"
#include "sweep/app_helpers.hpp"
#include "sweep/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using convergence::kNaN;
using sph::apps::Json;
using clock_type = std::chrono::steady_clock;
using sweep::hms;
using sweep::override_path;

namespace ec = sph::exit_code;
constexpr const char* kPrecision =
    "float vs double: not offered: libsph computes in double precision only (sph::Real = "
    "double), so this knob is not measured (docs/performance.md: why float would not pay)";

using convergence::CaseDef;
using convergence::cell;
using convergence::Column;
using convergence::describe;
using convergence::make_case;
using convergence::make_runs;
using convergence::Options;
using convergence::print_table;
using convergence::Run;
using convergence::run_json;
using convergence::shortest;
using convergence::studies;
using convergence::Study;
using convergence::study_json;
using convergence::table_head;
using convergence::table_row;
using convergence::write_csv;

// ---------------------------------------------------------------------------------------------
// Running

/// The last non-empty line of a text file (the child's latest progress line), trimmed.
std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' '))
    tail.pop_back();
  const std::size_t nl = tail.find_last_of('\n');
  std::string line = nl == std::string::npos ? tail : tail.substr(nl + 1);
  line.erase(0, line.find_first_not_of(" \t"));
  return line;
}

class Runner {
 public:
  Runner(const CaseDef& c, const Options& opt, std::string app, int threads)
      : c_(c), opt_(opt), app_(std::move(app)), threads_(threads), t0_(clock_type::now()) {}

  template <class... A>
  void say(fmt::format_string<A...> f, A&&... a) {
    if (opt_.quiet) return;
    const double el = std::chrono::duration<double>(clock_type::now() - t0_).count();
    fmt::print("convergence [{}] {}\n", hms(el), fmt::format(f, std::forward<A>(a)...));
    std::fflush(stdout);
  }

  /// Runs `r` into OUT/r.folder and measures it; a failure is recorded in r, never thrown.
  void execute(Run& r, const std::string& what) {
    const fs::path dir = fs::path(opt_.output) / r.folder;
    if (opt_.reuse && convergence::completed_run_of(dir.string(), r.config_json)) {
      try {
        measure(r, dir.string());
        r.status = "ok";
        say("{}: finished earlier with the same scene: reused ({} particles, {} steps, {:.1f} s "
            "wall time then)",
            what, r.cost.particles, r.cost.steps, r.cost.wall_time);
        return;
      } catch (const std::exception& x) {
        say("{}: cannot reuse the earlier run ({}): running it again", what, x.what());
      }
    }
    std::error_code ec;
    fs::remove_all(dir, ec);  // ours: a folder this app names, inside the checked OUT
    fs::create_directories(dir, ec);
    if (ec) {
      r.status = "failed";
      r.reason = fmt::format("cannot create {}: {}", dir.string(), ec.message());
      say("{}: FAILED: {}", what, r.reason);
      return;
    }
    std::vector<std::string> argv = {app_};
    if (c_.app == "bridge_scour") argv.push_back("--config");
    argv.insert(argv.end(), {c_.scene, "--output", fs::absolute(dir).string(), "--overwrite",
                             "--threads", std::to_string(threads_)});
    for (const std::string& s : r.sets) argv.insert(argv.end(), {"--set", s});
    const std::string log = (dir / (c_.app + ".log")).string();
    if (std::FILE* f = std::fopen(log.c_str(), "w")) {  // the command first, then its output
      std::string cmd;
      for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
      fmt::print(f, "# convergence: OMP_NUM_THREADS={} {}\n", threads_, cmd);
      std::fclose(f);
    }
    say("{}: started ({}, log {})", what, c_.app, log);
    const auto start = clock_type::now();
    auto last_report = start;
    const pid_t pid = sweep::spawn_logged(argv, log, threads_);
    sweep::ChildExit e;
    while (!sweep::try_wait(pid, e)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (std::chrono::duration<double>(clock_type::now() - last_report).count() >= 30) {
        last_report = clock_type::now();
        const std::string line = last_line(log);
        say("{}: running, {}", what, line.empty() ? "no output yet" : line);
      }
    }
    if (e.code != 0) {
      r.status = "failed";
      r.reason = e.signal
                     ? fmt::format("{} killed by signal {}", c_.app, e.signal)
                     : fmt::format("{} exited with code {}: {}", c_.app, e.code, last_line(log));
      say("{}: FAILED ({}); log: {}", what, r.reason, log);
      return;
    }
    try {
      measure(r, dir.string());
      r.status = "ok";
    } catch (const std::exception& x) {
      r.status = "failed";
      r.reason = x.what();
      say("{}: FAILED: {}", what, r.reason);
      return;
    }
    const double el = std::chrono::duration<double>(clock_type::now() - start).count();
    say("{}: done: {} particles, {} steps, {:.1f} s wall time ({:.3g} particle-steps/s){}", what,
        r.cost.particles, r.cost.steps, r.cost.wall_time, r.cost.particle_steps_per_second(),
        el > r.cost.wall_time + 5 ? fmt::format(", {} with start-up and plots", hms(el)) : "");
  }

 private:
  void measure(Run& r, const std::string& dir) {
    const double dx = r.dp;
    if (c_.name == "dam_break") {
      r.cost = convergence::read_cost(dir + "/run.json", r.cost.evaluations_per_step);
      // The leading edge of all fluid from the back wall, gaps below front_bin dx followed.
      const auto fronts = convergence::snapshot_fronts(dir, [&](const sph::io::Snapshot& s) {
        return convergence::leading_edge(convergence::fluid_x(s), c_.x0, c_.front_gap * dx, dx);
      });
      const convergence::FrontError fe =
          convergence::front_error(c_.experiment, fronts.t, fronts.x, c_.x0, c_.a, c_.g);
      r.q = {convergence::interpolate(fronts.t, fronts.x, c_.front_time)};
      r.err = {fe.rms_over_a * c_.a, fe.rms_over_a};
    } else {
      r.cost = convergence::read_cost(dir + "/summary.json", r.cost.evaluations_per_step);
      // bridge_scour's wave front on particles: water whose top stands above the tailwater by
      // max(2 dx, 5% of the head), followed from the gate with gaps below 2 dx.
      const double rise = c_.tailwater + std::max(2 * dx, 0.05 * (c_.head - c_.tailwater));
      const auto fronts = convergence::snapshot_fronts(dir, [&](const sph::io::Snapshot& s) {
        return convergence::leading_edge(convergence::fluid_x(s, c_.water, rise - dx / 2),
                                         c_.x_gate, 2 * dx, dx);
      });
      double gap = 1e300;
      for (double t : fronts.t) gap = std::min(gap, std::abs(t - c_.front_time));
      if (gap > 1e-6)
        throw std::runtime_error(
            fmt::format("{} has no snapshot at t = {} s (the nearest is {:.3g} s away): keep "
                        "time.output_interval a divisor of it",
                        dir, c_.front_time, gap));
      r.q = {convergence::interpolate(fronts.t, fronts.x, c_.front_time),
             convergence::read_json_number(dir + "/summary.json", "max_scour_depth_final_m")};
      r.err = {kNaN, kNaN};  // against the finest level, once it has run
    }
  }

  const CaseDef& c_;
  const Options& opt_;
  std::string app_;
  int threads_;
  clock_type::time_point t0_;
};

/// The folder of the executables: the one holding this program (build/bin/), or --bin-dir.
fs::path bin_dir(const std::string& given) {
  return given.empty() ? sweep::executable_dir() : fs::absolute(given);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "libsph: a case at a ladder of particle spacings: cost, error, observed order of "
      "convergence and Grid Convergence Index"};
  Options opt;
  cli.add_option("case", opt.case_name, "dam_break or bridge_scour")
      ->required()
      ->check(CLI::IsMember({"dam_break", "bridge_scour"}));
  std::vector<double> dps;
  convergence::add_dp_option(
      cli, dps, "particle spacings [m], comma-separated, at least 3, e.g. 0.04,0.02,0.01")
      ->required();
  cli.add_option("--output,-o", opt.output,
                 "output folder (default out/convergence_CASE): one sub-folder per run");
  cli.add_option("--config,-c", opt.config, "scene file (default configs/CASE.toml)");
  cli.add_option("--threads", opt.threads,
                 "OpenMP threads of each run (default: OMP_NUM_THREADS, else all cores)")
      ->check(CLI::Range(1, 1024));
  cli.add_option("--end-time", opt.end_time, "override time.end [s] of every run")
      ->check(CLI::PositiveNumber);
  cli.add_option("--set", opt.sets, "override a scene key of every run, e.g. --set time.end=0.3");
  cli.add_flag("--knobs", opt.knobs,
               "also run the kernel, CFL, [neighbors] and integrator knobs at the finest dp (or "
               "--knob-dp)");
  cli.add_option("--knob-dx,--knob-dp", opt.knob_dp,
                 "spacing of the knob runs [m] (implies --knobs)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--bin-dir", opt.bin_dir,
                 "folder of sph_run and bridge_scour (default: this program's folder)");
  cli.add_option("--front-time", opt.front_time,
                 "time of the front quantity [s] (default: dam_break the end time, bridge_scour "
                 "0.6 s)")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--overwrite", opt.overwrite, "write into a non-empty output folder");
  cli.add_flag("--reuse", opt.reuse,
               "keep the runs whose folder holds a completed run of the same resolved scene "
               "(implies --overwrite for the rest)");
  cli.add_flag("--quiet,-q", opt.quiet, "no progress lines");
  sph::add_version_flag(cli);
  cli.footer(sph::exit_code_footer({ec::done, ec::usage, ec::scene, ec::output, ec::run}));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sph::parse_failure(cli, e, "convergence");
  }
  opt.command_line = sph::joined_command_line(argc, argv);
  if (opt.knob_dp > 0) opt.knobs = true;
  if (opt.output.empty()) opt.output = "out/convergence_" + opt.case_name;

  try {
    convergence::check_ladder(dps);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr,
               "convergence: error: --dx: {}; give spacings in m, comma-separated, e.g. "
               "--dx 0.04,0.02,0.01\n",
               e.what());
    return ec::usage;
  }
  for (std::size_t k = 0; k < dps.size(); ++k) opt.dp_list += (k ? "," : "") + shortest(dps[k]);
  for (const std::string& s : opt.sets) {
    const std::string key = override_path(s);
    if (s.find('=') == std::string::npos || key.empty()) {
      fmt::print(stderr,
                 "convergence: error: --set '{}': malformed override; expected key=value, e.g. "
                 "time.end=0.5\n",
                 s);
      return ec::usage;
    }
    if (key == "discretisation.dx") {
      fmt::print(stderr,
                 "convergence: error: --set '{}': the ladder sets discretisation.dx: list the "
                 "spacings in --dx\n",
                 s);
      return ec::usage;
    }
  }

  CaseDef c;
  std::vector<Run> runs;
  std::size_t ladder_size = 0;
  try {
    c = make_case(opt);
    runs = make_runs(c, opt, dps, ladder_size);
  } catch (const sph::ConfigError& e) {
    fmt::print(stderr, "convergence: error: {}\n", e.what());
    return ec::scene;
  }
  const fs::path bins = bin_dir(opt.bin_dir);
  const std::string app = (bins / c.app).string();
  if (access(app.c_str(), X_OK) != 0) {
    fmt::print(stderr, "convergence: error: no {} executable at {} (build it, or pass --bin-dir)\n",
               c.app, app);
    return ec::usage;
  }
  try {
    sph::prepare_output_dir(opt.output, opt.overwrite || opt.reuse);
  } catch (const std::exception& e) {
    fmt::print(stderr, "convergence: error: {}\n", e.what());
    return ec::output;
  }
  int threads = opt.threads;
  if (threads <= 0) threads = omp_get_max_threads();  // OMP_NUM_THREADS, else all cores

  try {
    Runner runner(c, opt, app, threads);
    if (!opt.quiet)
      fmt::print(
          "convergence: {} at dp = {} m ({} levels, coarse to fine{}), {} thread{} per run "
          "-> {}\n",
          c.name, opt.dp_list, ladder_size,
          opt.knobs ? fmt::format(", then {} knob runs", runs.size() - ladder_size - 1) : "",
          threads, threads == 1 ? "" : "s", opt.output);
    for (std::size_t i = 0; i < ladder_size; ++i)
      runner.execute(
          runs[i], fmt::format("level {}/{} dp = {} m", i + 1, ladder_size, shortest(runs[i].dp)));
    for (std::size_t i = ladder_size; i < runs.size(); ++i) {
      Run& r = runs[i];
      if (r.ladder_level >= 0) {  // the baseline knob is a ladder level: copy it
        const Run& l = runs[static_cast<std::size_t>(r.ladder_level)];
        r.status = l.status, r.reason = l.reason, r.cost = l.cost, r.q = l.q, r.err = l.err;
        continue;
      }
      runner.execute(r, fmt::format("knob {} = {} at dp = {} m", r.knob, r.value, shortest(r.dp)));
    }
    // The bridge's errors: against the finest ladder level.
    const Run& finest = runs[ladder_size - 1];
    if (c.reference_kind == "finest_run")
      for (Run& r : runs)
        for (std::size_t k = 0; k < r.q.size(); ++k)
          r.err[k] = finest.ok() ? std::abs(r.q[k] - finest.q[k]) : kNaN;
    if (c.reference_kind == "finest_run")
      c.reference += fmt::format(" (dp = {} m{})", shortest(finest.dp),
                                 finest.ok() ? "" : ", which failed: no errors");
    const std::vector<Study> st =
        studies(c, std::vector<Run>(runs.begin(), runs.begin() + static_cast<long>(ladder_size)));

    std::vector<const Run*> lp, kp;
    for (std::size_t i = 0; i < runs.size(); ++i) (i < ladder_size ? lp : kp).push_back(&runs[i]);
    const fs::path out(opt.output);
    write_csv((out / "convergence.csv").string(), c, lp, false);
    if (opt.knobs) write_csv((out / "knobs.csv").string(), c, kp, true);

    Json j = {{"program", "convergence"},
              {"version", sph::io::version()},
              {"git_hash", sph::io::git_hash()},
              {"command_line", opt.command_line},
              {"case", c.name},
              {"app", c.app},
              {"scene", c.scene},
              {"threads_per_run", threads}};
    j["set"] = Json::array();
    for (const std::string& set : runs[0].sets)
      if (override_path(set) != "discretisation.dx") j["set"].push_back(set);
    j["reference"] = {{"kind", c.reference_kind}, {"description", c.reference}};
    if (c.reference_kind == "finest_run") j["reference"]["dp_m"] = finest.dp;
    j["precision"] = kPrecision;
    j["order_from"] = "the three finest levels; Celik et al. (2008) with Fs = 1.25";
    for (const char* k : {"levels", "convergence", "knobs", "errors"}) j[k] = Json::array();
    for (const Run* r : lp) j["levels"].push_back(run_json(c, *r));
    for (const Study& s : st) j["convergence"].push_back(study_json(s));
    for (const Run* r : kp) j["knobs"].push_back(run_json(c, *r));
    for (const Column& e : c.errors)
      j["errors"].push_back(Json{{"column", e.name}, {"label", e.label}});
    sph::io::write_text_atomic((out / "summary.json").string(), j.dump(2) + "\n");

    int failed = 0;
    for (const Run& r : runs) failed += r.ok() ? 0 : 1;
    if (!opt.quiet) {
      fmt::print("\nconvergence: {} ({} thread{} per run)\n", c.name, threads,
                 threads == 1 ? "" : "s");
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < ladder_size; ++i)
        rows.push_back(table_row(c, runs[i], std::to_string(i + 1)));
      print_table(table_head(c, "level"), rows);
      fmt::print("  reference: {}\n", c.reference);
      fmt::print("  order and GCI from the three finest levels (Celik et al. 2008, Fs = 1.25):\n");
      for (const Study& s : st) fmt::print("    {}\n", describe(s));
      if (opt.knobs) {
        fmt::print("\n  knobs at dp = {} m:\n", shortest(kp.front()->dp));
        rows.clear();
        for (const Run* r : kp) {
          auto row = table_row(
              c, *r,
              r->knob == "baseline" ? "baseline (" + r->value + ")" : r->knob + " " + r->value);
          rows.push_back(row);
        }
        print_table(table_head(c, "knob"), rows);
      }
      fmt::print("  {}\n", kPrecision);
      fmt::print("  outputs: {}, {}{}\n", (out / "convergence.csv").string(),
                 (out / "summary.json").string(),
                 opt.knobs ? ", " + (out / "knobs.csv").string() : "");
      for (const Run& r : runs)
        if (!r.ok() && r.ladder_level < 0)
          fmt::print("  FAILED: {} (dp = {} m): {}\n", r.folder, shortest(r.dp), r.reason);
    }
    const std::vector<std::string> plot = {
        "/usr/bin/python3", sph::apps::resource_path("scripts/plot_convergence.py"), out.string()};
    if (sweep::run_quietly(plot) != 0)
      fmt::print(stderr, "convergence: warning: plotting failed ({} {} {}); the data are written\n",
                 plot[0], plot[1], plot[2]);
    else if (!opt.quiet)
      fmt::print("  plot: {}\n", (out / "cost_accuracy.png").string());
    std::fflush(stdout);
    return failed == 0 ? 0 : ec::run;
  } catch (const std::exception& e) {
    fmt::print(stderr, "convergence: error: {}\n", e.what());
    return ec::run;
  }
}
