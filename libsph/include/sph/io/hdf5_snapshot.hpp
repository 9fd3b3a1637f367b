#pragma once
/// HDF5 particle snapshots (C API behind this plain interface) and their reader.
#include <map>
#include <sph/io/fields.hpp>
#include <string>
#include <vector>

namespace sph::io {

/// The dataset 0, 1, ..., N-1 that every snapshot carries: the vertex of each particle's cell
/// (the XDMF's Polyvertex connectivity).
inline constexpr const char* kConnectivity = "connectivity";

/// Writes one snapshot: a dataset per field (N or N x written_components(f): a 2D vector other
/// than x as N x 3 with z = 0) with its `units` attribute,
/// the dataset "connectivity", root attributes `time` [s] (`time_units` "s"), `step` and, if
/// given, `phase_names` (phase k's name is element k: the values of the "phase" field index it).
/// Written to PATH.tmp, flushed and renamed, so a crash never leaves a half-written PATH. Throws
/// std::runtime_error naming the file on failure.
void write_snapshot(const std::string& path, double time, long step, Index n,
                    const std::vector<FieldView>& fields,
                    const std::vector<std::string>& phase_names = {});

/// Everything read back from a snapshot: fields by name, with their column count.
struct Snapshot {
  double time = 0;
  long step = 0;
  Index n = 0;
  std::map<std::string, std::vector<double>> f64;
  std::map<std::string, std::vector<std::int32_t>> i32;
  std::map<std::string, int> components;
  std::map<std::string, std::string> units;  ///< each dataset's `units` attribute, if it has one
  std::vector<std::string> phase_names;      ///< the root attribute `phase_names`, if present
};

/// Reads a snapshot written by write_snapshot (its fields: not "connectivity"). Throws
/// std::runtime_error naming the file.
Snapshot read_snapshot(const std::string& path);

}  // namespace sph::io
