#pragma once
/// A copy of the console in a file: a run folder's run.log.
#include <string>
#include <thread>

namespace sph::io {

/// While it lives, everything the process writes to stdout and stderr (progress lines, results,
/// errors, and the output of the child processes it starts) also goes to the file `path`: both
/// streams are pointed at pipes that a thread drains into the original stream and the file, in
/// the order the chunks arrive. `append` continues the file (a resumed run), else it is
/// truncated. stdout becomes line-buffered, so the file keeps the console's order. Logs nest: one
/// started while another lives writes through it. The destructor flushes both streams, restores
/// them and waits for the thread; a write error on the file ends the copy, never the run.
/// Throws std::runtime_error naming `path` if it cannot be opened or the pipes not made.
class ConsoleLog {
 public:
  ConsoleLog(const std::string& path, bool append);
  ~ConsoleLog();
  ConsoleLog(const ConsoleLog&) = delete;
  ConsoleLog& operator=(const ConsoleLog&) = delete;

 private:
  void drain();

  int file_ = -1;
  int saved_[2] = {-1, -1};  ///< the original stdout and stderr
  int read_[2] = {-1, -1};   ///< the read ends of their pipes
  std::thread thread_;
};

}  // namespace sph::io
