// Checkpoint files (see sph/io/checkpoint.hpp): a versioned header, named records, a checksum,
// written to PATH.tmp, fsync'ed and renamed.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sph/io/checkpoint.hpp>
#include <stdexcept>

#include "fd_write.hpp"

namespace sph::io {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '\0'};
constexpr char kEnd[8] = {'S', 'P', 'H', 'C', 'K', 'E', 'N', 'D'};

/// 64-bit FNV-1a, continued from `h`.
std::uint64_t fnv1a(const char* p, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void append(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

[[noreturn]] void fail_io(const std::string& path, const std::string& what) {
  throw std::runtime_error("cannot write checkpoint '" + path + "': " + what + ": " +
                           std::strerror(errno));
}

/// The step in checkpoint_NNNNNNNNNN.bin, or -1 for any other name.
long step_of(const std::string& name) {
  const std::string pre = "checkpoint_", post = ".bin";
  if (name.size() <= pre.size() + post.size() || name.rfind(pre, 0) != 0 ||
      name.compare(name.size() - post.size(), post.size(), post) != 0)
    return -1;
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - post.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

}  // namespace

void CheckpointData::put_bytes(const std::string& name, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  records_[name].assign(p, p + bytes);
}

const std::vector<char>& CheckpointData::bytes(const std::string& name) const {
  const auto it = records_.find(name);
  if (it == records_.end())
    throw std::runtime_error("checkpoint '" + source + "' has no record '" + name + "'");
  return it->second;
}

void CheckpointData::check_size(const std::string& name, std::size_t got, std::size_t want) const {
  if (got == want) return;
  throw std::runtime_error("checkpoint '" + source + "': record '" + name + "' has " +
                           std::to_string(got) + " bytes, expected " + std::to_string(want));
}

void write_checkpoint(const std::string& path, const CheckpointData& data,
                      const std::function<void()>& halfway) {
  std::string buf;
  buf.append(kMagic, sizeof kMagic);
  append(buf, checkpoint_format_version);
  append(buf, static_cast<std::uint32_t>(data.records().size()));
  for (const auto& [name, payload] : data.records()) {
    append(buf, static_cast<std::uint32_t>(name.size()));
    buf += name;
    append(buf, static_cast<std::uint64_t>(payload.size()));
    buf.append(payload.data(), payload.size());
  }
  append(buf, fnv1a(buf.data(), buf.size()));
  buf.append(kEnd, sizeof kEnd);

  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io(path, "cannot create '" + tmp + "'");
  // A failed write (a full disk) closes and removes the .tmp file: no litter in checkpoints/.
  bool open = true;
  const auto fail = [&](const std::string& what) {
    const int err = errno;
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    errno = err;
    fail_io(path, what);
  };
  const std::size_t half = buf.size() / 2;
  const auto write = [&](const char* data, std::size_t n) {
    if (const int err = detail::write_all(fd, data, n); err != 0) {
      errno = err;
      fail("write to '" + tmp + "'");
    }
  };
  write(buf.data(), half);
  if (halfway) {
    ::fsync(fd);  // the half-written file is on disk when the hook's test kills us
    halfway();
  }
  write(buf.data() + half, buf.size() - half);
  if (::fsync(fd) != 0) fail("fsync of '" + tmp + "'");
  open = false;
  if (::close(fd) != 0) fail("close of '" + tmp + "'");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename of '" + tmp + "'");
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // some file systems cannot fsync a folder (EINVAL): the data is synced
    ::close(dfd);
  }
}

CheckpointData read_checkpoint(const std::string& path) {
  auto bad = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("checkpoint '" + path + "' is not valid: " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open checkpoint '" + path + "'");
  const std::string buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t trailer = sizeof(std::uint64_t) + sizeof kEnd;
  if (buf.size() < sizeof kMagic + 8 + trailer || std::memcmp(buf.data(), kMagic, 8) != 0)
    throw bad("no checkpoint header");
  if (std::memcmp(buf.data() + buf.size() - sizeof kEnd, kEnd, sizeof kEnd) != 0)
    throw bad("truncated (no end marker)");
  std::uint64_t stored = 0;
  std::memcpy(&stored, buf.data() + buf.size() - trailer, sizeof stored);
  if (fnv1a(buf.data(), buf.size() - trailer) != stored) throw bad("checksum mismatch");
  std::size_t pos = sizeof kMagic;
  auto read = [&](auto& v) {
    if (pos + sizeof v > buf.size() - trailer) throw bad("record table runs past the end");
    std::memcpy(&v, buf.data() + pos, sizeof v);
    pos += sizeof v;
  };
  std::uint32_t version = 0, count = 0;
  read(version);
  if (version != checkpoint_format_version)
    throw bad("format version " + std::to_string(version) + ", this build reads version " +
              std::to_string(checkpoint_format_version));
  read(count);
  CheckpointData data;
  data.source = path;
  for (std::uint32_t r = 0; r < count; ++r) {
    std::uint32_t len = 0;
    read(len);
    if (pos + len > buf.size() - trailer) throw bad("record name runs past the end");
    const std::string name = buf.substr(pos, len);
    pos += len;
    std::uint64_t size = 0;
    read(size);
    if (size > buf.size() - trailer - pos) throw bad("record '" + name + "' runs past the end");
    data.put_bytes(name, buf.data() + pos, size);
    pos += size;
  }
  if (pos != buf.size() - trailer) throw bad("bytes after the last record");
  return data;
}

std::string checkpoint_name(long step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%010ld.bin", step);
  return name;
}

std::vector<std::string> list_checkpoints(const std::string& dir) {
  std::vector<std::pair<long, std::string>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const long s = step_of(e.path().filename().string());
    if (s >= 0 && e.is_regular_file(ec)) found.emplace_back(s, e.path().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> paths;
  for (auto& f : found) paths.push_back(std::move(f.second));
  return paths;
}

std::string checkpoint_record_path(const std::string& checkpoint) { return checkpoint + ".json"; }

void prune_checkpoints(const std::string& dir, int keep) {
  const auto all = list_checkpoints(dir);
  for (std::size_t k = 0; k + static_cast<std::size_t>(std::max(keep, 1)) < all.size(); ++k)
    std::remove(all[k].c_str());
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {  // records without their checkpoint
    const fs::path rec = e.path();
    if (rec.extension() == ".json" && step_of(rec.stem().string()) >= 0 &&
        !fs::exists(rec.parent_path() / rec.stem(), ec))
      fs::remove(rec, ec);
  }
}

}  // namespace sph::io
