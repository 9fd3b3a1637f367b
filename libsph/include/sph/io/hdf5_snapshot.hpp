#pragma once
/// HDF5 particle snapshots (C API behind this plain interface) and their reader.
#include <map>
#include <sph/io/fields.hpp>
#include <string>
#include <vector>

namespace sph::io {

/// Writes one snapshot: a dataset per field (N or N x components), root attributes
/// `time` [s] and `step`. Written to PATH.tmp, flushed and renamed, so a crash never leaves a
/// half-written PATH. Throws std::runtime_error naming the file on failure.
void write_snapshot(const std::string& path, double time, long step, Index n,
                    const std::vector<FieldView>& fields);

/// Everything read back from a snapshot: fields by name, with their column count.
struct Snapshot {
  double time = 0;
  long step = 0;
  Index n = 0;
  std::map<std::string, std::vector<double>> f64;
  std::map<std::string, std::vector<std::int32_t>> i32;
  std::map<std::string, int> components;
};

/// Reads a snapshot written by write_snapshot. Throws std::runtime_error naming the file.
Snapshot read_snapshot(const std::string& path);

}  // namespace sph::io
