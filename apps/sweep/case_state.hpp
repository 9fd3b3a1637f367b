#pragma once
/// scour_sweep's cases on disk: a case (its overrides and scene hash), the folders it lives in,
/// what its folder holds (ok, failed, stale, incomplete, missing) and the lock that keeps two
/// sweeps sharing an output folder from running it at once.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "sweep_config.hpp"

namespace sweep {

namespace fs = std::filesystem;

/// One case, ready to run: its scene overrides and the hash of its resolved scene.
struct Case {
  sph::SweepCase c;
  std::vector<std::string>
      sets;                 ///< the sweep's overrides, then the command line's, then hb, rho_s
  std::string config_hash;  ///< FNV-1a of the resolved scene (docs/config.md's run.json)
  /// FNV-1a of the scene's physics_json (the resolved scene without the keys a --resume may
  /// change: time.end, [checkpoint]): equal for a case that differs by those only, which a
  /// finished case with a later time.end then extends with --resume
  std::string extend_hash;
  double end_time = 0;  ///< [s] the case's time.end
};

struct Folders {
  fs::path out;
  fs::path final_dir(const Case& k) const { return out / k.c.folder; }
  fs::path partial_dir(const Case& k) const { return out / (k.c.folder + ".partial"); }
  fs::path lock_file(const Case& k) const { return out / ".locks" / (k.c.folder + ".lock"); }
};

/// What a case folder holds. "ok": finished with this sweep's settings; "failed": bridge_scour
/// exited non-zero; "stale": finished with other settings; "interrupted": stopped by a signal (a
/// time limit) after writing a checkpoint; "incomplete": a run was killed (or runs now);
/// "missing": never started. An interrupted or incomplete case with this sweep's settings and a
/// checkpoint in its .partial folder is `resumable`: the next run continues it (--resume).
struct CaseState {
  std::string status = "missing";
  int exit_code = -1;
  double runtime_s = NAN;  ///< [s] wall time of every attempt so far
  bool resumable = false;
  /// A finished case of these settings but an earlier time.end, with its final checkpoint:
  /// "stale", but continued (--resume) instead of run again.
  bool extendable = false;
  std::unique_ptr<sph::apps::Json> summary;
};

/// Whether `dir` holds a checkpoint file (checkpoints/checkpoint_*.bin) to resume from.
inline bool has_checkpoint(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir / "checkpoints", ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".bin") return true;
  return false;
}

/// The state of a case that has only its .partial folder: its status.json (written when it
/// starts and when it is interrupted) says whose settings it runs and how long it ran.
inline void partial_state(const fs::path& part, const std::string& config_hash, CaseState& s) {
  using sph::apps::member;
  s.status = "incomplete";
  const auto st = sph::apps::read_json_file((part / "status.json").string());
  if (!st || sph::apps::string_or_empty(member(st.get(), "config_hash")) != config_hash) return;
  if (sph::apps::string_or_empty(member(st.get(), "status")) == "interrupted")
    s.status = "interrupted";
  const double code = sph::apps::number_or_nan(member(st.get(), "exit_code"));
  if (std::isfinite(code)) s.exit_code = static_cast<int>(code);
  s.runtime_s = sph::apps::number_or_nan(member(st.get(), "runtime_s"));
  s.resumable = has_checkpoint(part);
}

inline CaseState case_state(const Folders& f, const Case& k) {
  CaseState s;
  const fs::path dir = f.final_dir(k);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    if (fs::exists(f.partial_dir(k), ec)) partial_state(f.partial_dir(k), k.config_hash, s);
    return s;
  }
  using sph::apps::member;
  const auto st = sph::apps::read_json_file((dir / "status.json").string());
  if (!st) {
    s.status = "incomplete";
    return s;
  }
  const double code = sph::apps::number_or_nan(member(st.get(), "exit_code"));
  if (std::isfinite(code)) s.exit_code = static_cast<int>(code);
  s.runtime_s = sph::apps::number_or_nan(member(st.get(), "runtime_s"));
  if (sph::apps::string_or_empty(member(st.get(), "status")) != "ok") {
    s.status = "failed";
    return s;
  }
  if (sph::apps::string_or_empty(member(st.get(), "config_hash")) != k.config_hash) {
    s.status = "stale";
    const double end = sph::apps::number_or_nan(member(st.get(), "end_time_s"));
    s.extendable = !k.extend_hash.empty() &&
                   sph::apps::string_or_empty(member(st.get(), "extend_hash")) == k.extend_hash &&
                   end < k.end_time && has_checkpoint(dir);
    return s;
  }
  s.summary = sph::apps::read_json_file((dir / "summary.json").string());
  const auto run = sph::apps::read_json_file((dir / "run.json").string());
  s.status = s.summary && sph::apps::is_true(member(run.get(), "completed")) ? "ok" : "incomplete";
  return s;
}

/// An exclusive lock on the case (flock on OUT/FOLDER.lock), so that two sweeps sharing OUT never
/// run the same case at once. Released when the object goes.
class CaseLock {
 public:
  explicit CaseLock(const fs::path& file) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) return;  // no lock possible (read-only folder): the run itself will say
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      held_elsewhere_ = errno == EWOULDBLOCK;
      close(fd_);
      fd_ = -1;
    }
  }
  ~CaseLock() {
    if (fd_ >= 0) close(fd_);
  }
  CaseLock(const CaseLock&) = delete;
  CaseLock& operator=(const CaseLock&) = delete;
  bool held_elsewhere() const noexcept { return held_elsewhere_; }

 private:
  int fd_ = -1;
  bool held_elsewhere_ = false;
};

}  // namespace sweep
