#pragma once
// One write loop for the library's files (text, checkpoints, the console log): all of n bytes,
// retrying after EINTR and short writes.
#include <unistd.h>

#include <cerrno>
#include <cstddef>

namespace sph::io::detail {

/// Writes all of `n` bytes of `data` to `fd`: 0, or the errno of the failed write (ENOSPC for a
/// write that made no progress).
inline int write_all(int fd, const void* data, std::size_t n) noexcept {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) return errno;
    if (w == 0) return ENOSPC;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

}  // namespace sph::io::detail
