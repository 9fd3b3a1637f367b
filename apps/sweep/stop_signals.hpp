#pragma once
/// How a sweep stops on a signal (a cluster's time limit, Ctrl-C): SIGINT, SIGTERM, SIGHUP and
/// SIGUSR1 (what `sbatch --signal=B:USR1@SECONDS` sends before the limit) are passed on as
/// SIGTERM to every running case, which then writes a checkpoint and exits 5; the sweep starts
/// no new case, waits for the running ones, records them as interrupted and exits 5. The next
/// run of the sweep resumes them from their checkpoints.
#include <signal.h>
#include <sys/types.h>

#include <csignal>

namespace sweep {

/// The running children, for the handler to signal (slots of 0 are free).
inline constexpr int kMaxChildren = 1024;
inline volatile std::sig_atomic_t g_children[kMaxChildren] = {};
/// The signal that asked the sweep to stop; 0: none.
inline volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" inline void stop_children(int sig) {
  g_stop_signal = sig;
  for (int k = 0; k < kMaxChildren; ++k)
    if (g_children[k] > 0) kill(static_cast<pid_t>(g_children[k]), SIGTERM);
}

/// Installs the handler for the stop signals (without SA_RESTART: a wait returns EINTR, then
/// goes on waiting for the children it has told to stop).
inline void install_stop_handler() {
  struct sigaction sa = {};
  sa.sa_handler = stop_children;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGUSR1}) sigaction(s, &sa, nullptr);
}

inline bool stop_requested() { return g_stop_signal != 0; }

/// Registers a started child; if a stop came while it was being started, tells it at once.
inline void add_child(pid_t pid) {
  for (int k = 0; k < kMaxChildren; ++k)
    if (g_children[k] == 0) {
      g_children[k] = pid;
      break;
    }
  if (stop_requested()) kill(pid, SIGTERM);
}

inline void remove_child(pid_t pid) {
  for (int k = 0; k < kMaxChildren; ++k)
    if (g_children[k] == pid) g_children[k] = 0;
}

}  // namespace sweep
