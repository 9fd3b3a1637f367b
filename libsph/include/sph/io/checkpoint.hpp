#pragma once
/// Checkpoint files: named binary records behind a versioned header and a checksum, written
/// atomically (PATH.tmp, fsync, rename, fsync of the folder), so a crash or a SIGKILL during a
/// write leaves the previous checkpoint as it was.
///
/// Layout (little-endian, as written by this machine):
///   "SPHCKPT\0" | u32 format version | u32 record count |
///   per record: u32 name length, name bytes, u64 payload length, payload |
///   u64 FNV-1a hash of every byte before it | "SPHCKEND"
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace sph::io {

/// The current checkpoint format; files of another version are refused on load.
inline constexpr std::uint32_t checkpoint_format_version = 1;

/// Records to be written, or read back from a checkpoint, by name.
class CheckpointData {
 public:
  void put_bytes(const std::string& name, const void* data, std::size_t bytes);
  template <class T>
  void put(const std::string& name, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(name, &value, sizeof(T));
  }
  template <class T>
  void put_vector(const std::string& name, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(name, v.data(), v.size() * sizeof(T));
  }
  void put_string(const std::string& name, const std::string& s) {
    put_bytes(name, s.data(), s.size());
  }

  bool has(const std::string& name) const { return records_.count(name) != 0; }
  /// The payload of `name`; throws std::runtime_error naming the record if it is missing.
  const std::vector<char>& bytes(const std::string& name) const;
  template <class T>
  T get(const std::string& name) const {
    const auto& b = bytes(name);
    check_size(name, b.size(), sizeof(T));
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> get_vector(const std::string& name) const {
    const auto& b = bytes(name);
    if (b.size() % sizeof(T) != 0) check_size(name, b.size(), sizeof(T));
    std::vector<T> v(b.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), b.data(), b.size());
    return v;
  }
  std::string get_string(const std::string& name) const {
    const auto& b = bytes(name);
    return std::string(b.begin(), b.end());
  }
  const std::map<std::string, std::vector<char>>& records() const noexcept { return records_; }
  std::string source;  ///< the file it was read from (for messages)

 private:
  void check_size(const std::string& name, std::size_t got, std::size_t want) const;
  std::map<std::string, std::vector<char>> records_;
};

/// Writes `data` to PATH atomically (PATH.tmp, fsync, rename). `halfway`, if set, is called
/// with half of PATH.tmp written (a test kills the writer there). Throws std::runtime_error
/// naming the file.
void write_checkpoint(const std::string& path, const CheckpointData& data,
                      const std::function<void()>& halfway = {});

/// Reads and verifies PATH (magic, version, sizes, checksum); throws std::runtime_error naming
/// the file and what is wrong.
CheckpointData read_checkpoint(const std::string& path);

/// checkpoint_NNNNNNNNNN.bin for a step count.
std::string checkpoint_name(long step);

/// The checkpoints in `dir`, oldest first (by the step in their names).
std::vector<std::string> list_checkpoints(const std::string& dir);

/// The record kept beside a checkpoint (NAME.bin.json: the run's wall time to it, written by
/// sph::write_run_checkpoint), outside the checkpoint so that its bytes depend on the state alone.
std::string checkpoint_record_path(const std::string& checkpoint);

/// Deletes all but the newest `keep` checkpoints in `dir`, with their records, and any record
/// whose checkpoint is gone (its write was killed).
void prune_checkpoints(const std::string& dir, int keep);

}  // namespace sph::io
