// A tee of stdout and stderr into a file (see sph/io/console_log.hpp).
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sph/io/console_log.hpp>
#include <stdexcept>

#include "fd_write.hpp"

namespace sph::io {
ConsoleLog::ConsoleLog(const std::string& path, bool append) {
  file_ =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (file_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  for (int s = 0; s < 2; ++s) {
    const int fd = s + 1;  // STDOUT_FILENO, STDERR_FILENO
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0) {
      const int err = errno;
      for (int k = 0; k < s; ++k) {
        ::dup2(saved_[k], k + 1);
        for (int fd : {saved_[k], read_[k]})
          if (fd >= 0) ::close(fd);
      }
      ::close(file_);
      throw std::runtime_error("cannot log the console to " + path + ": " + std::strerror(err));
    }
    saved_[s] = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);  // -1 if the stream was closed: file only
    ::dup2(p[1], fd);  // the new fd 1 or 2 is inherited by child processes
    ::close(p[1]);
    read_[s] = p[0];
  }
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  thread_ = std::thread([this] { drain(); });
}

void ConsoleLog::drain() {
  char buf[4096];
  bool to_file = true;
  int open = 2;
  while (open > 0) {
    pollfd fds[2] = {{read_[0], POLLIN, 0}, {read_[1], POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int s = 0; s < 2; ++s) {
      if (fds[s].fd < 0 || !(fds[s].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(read_[s], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {  // every writer is gone
        ::close(read_[s]);
        read_[s] = -1;
        --open;
        continue;
      }
      if (saved_[s] >= 0) detail::write_all(saved_[s], buf, static_cast<std::size_t>(n));
      if (to_file) to_file = detail::write_all(file_, buf, static_cast<std::size_t>(n)) == 0;
    }
  }
}

ConsoleLog::~ConsoleLog() {
  std::fflush(stdout);
  std::fflush(stderr);
  for (int s = 0; s < 2; ++s) {
    if (saved_[s] >= 0)
      ::dup2(saved_[s], s + 1);
    else
      ::close(s + 1);
  }
  if (thread_.joinable()) thread_.join();
  for (int fd : {saved_[0], saved_[1], file_})
    if (fd >= 0) ::close(fd);
}

}  // namespace sph::io
