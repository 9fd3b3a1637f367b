// HDF5 particle snapshots through the HDF5 C API: one dataset per field, root attributes
// `time` and `step`, written to PATH.tmp and renamed into place once it is on disk.
#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <set>
#include <sph/io/hdf5_snapshot.hpp>
#include <stdexcept>
#include <utility>

namespace sph::io {
namespace {

// ---------------------------------------------------------------------------------------------
// Small RAII helpers around the C API.

/// Turns off HDF5's automatic error-stack printing for the lifetime of the object and restores
/// the previous handler afterwards (the caller's settings are left as they were).
class ErrorSilencer {
 public:
  ErrorSilencer() {
    saved_ = H5Eget_auto2(H5E_DEFAULT, &func_, &data_) >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~ErrorSilencer() {
    if (saved_) H5Eset_auto2(H5E_DEFAULT, func_, data_);
  }
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
  bool saved_ = false;
};

/// Owns one HDF5 identifier and closes it with the matching H5?close function.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  /// Closes now and reports whether closing succeeded (for the file, where it matters).
  bool close() noexcept {
    if (id_ < 0) return true;
    const bool ok = Close(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }
  void reset() noexcept { close(); }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Space = Handle<H5Sclose>;
using Dataset = Handle<H5Dclose>;
using Attribute = Handle<H5Aclose>;
using Type = Handle<H5Tclose>;
using Plist = Handle<H5Pclose>;
using Object = Handle<H5Oclose>;

/// The innermost (most specific) message of the current HDF5 error stack ("" if there is none).
std::string hdf5_reason() {
  std::string msg;
  auto walk = [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
    auto* s = static_cast<std::string*>(out);
    if (n == 0 && e && e->desc) *s = e->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &msg);
  H5Eclear2(H5E_DEFAULT);
  // The file driver's message spans lines ("file write failed: time = ..., errno = 28, error
  // message = 'No space left on device', buf = ..."): its first words and the system's message.
  const std::string key = "error message = '";
  const auto from = msg.find(key);
  const auto to = from == std::string::npos ? from : msg.find('\'', from + key.size());
  if (to != std::string::npos)
    msg = msg.substr(0, std::min(msg.find(": time ="), msg.find(','))) + ": " +
          msg.substr(from + key.size(), to - from - key.size());
  std::replace(msg.begin(), msg.end(), '\n', ' ');
  return msg;
}

[[noreturn]] void fail(const char* what, const std::string& file, const std::string& detail) {
  std::string m = std::string(what) + ": " + detail + " (file '" + file + "')";
  const std::string reason = hdf5_reason();
  if (!reason.empty()) m += ": " + reason;
  throw std::runtime_error(m);
}

// ---------------------------------------------------------------------------------------------
// POSIX durability helpers.

void fsync_path(const std::string& path, bool directory, const std::string& file_for_msg) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    throw std::runtime_error("write_snapshot: cannot open '" + path + "' to fsync it (file '" +
                             file_for_msg + "'): " + std::strerror(errno));
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot fsync a directory (EINVAL); the data itself is synced by then.
  if (rc != 0 && !(directory && err == EINVAL)) {
    throw std::runtime_error("write_snapshot: fsync of '" + path + "' failed (file '" +
                             file_for_msg + "'): " + std::strerror(err));
  }
}

std::string parent_dir(const std::string& path) {
  const std::string p = std::filesystem::path(path).parent_path().string();
  return p.empty() ? std::string(".") : p;
}

/// Removes PATH.tmp unless disarmed (on any failure after it was created).
class TmpGuard {
 public:
  explicit TmpGuard(std::string p) : path_(std::move(p)) {}
  ~TmpGuard() {
    if (armed_) std::remove(path_.c_str());
  }
  TmpGuard(const TmpGuard&) = delete;
  TmpGuard& operator=(const TmpGuard&) = delete;
  void disarm() noexcept { armed_ = false; }

 private:
  std::string path_;
  bool armed_ = true;
};

// ---------------------------------------------------------------------------------------------
// Writing.

void check_fields(const std::string& path, Index n, const std::vector<FieldView>& fields) {
  if (n < 0) {
    throw std::invalid_argument("write_snapshot: negative particle count for '" + path + "'");
  }
  std::set<std::string> seen;
  for (const auto& f : fields) {
    if (f.name.empty() || f.name == "." || f.name.find('/') != std::string::npos) {
      throw std::invalid_argument("write_snapshot: invalid dataset name '" + f.name + "' for '" +
                                  path + "'");
    }
    if (f.name == kConnectivity) {
      throw std::invalid_argument("write_snapshot: dataset name '" + f.name +
                                  "' is the writer's own (file '" + path + "')");
    }
    if (!seen.insert(f.name).second) {
      throw std::invalid_argument("write_snapshot: duplicate dataset '" + f.name + "' for '" +
                                  path + "'");
    }
    if (f.components < 1) {
      throw std::invalid_argument("write_snapshot: dataset '" + f.name +
                                  "' has no components (file '" + path + "')");
    }
    if (n > 0 && f.data == nullptr) {
      throw std::invalid_argument("write_snapshot: dataset '" + f.name + "' has no data (file '" +
                                  path + "')");
    }
  }
}

void write_scalar_attribute(hid_t loc, const char* name, hid_t file_type, hid_t mem_type,
                            const void* value, const std::string& path) {
  Space space(H5Screate(H5S_SCALAR));
  if (!space.valid()) fail("write_snapshot", path, std::string("attribute '") + name + "'");
  Attribute attr(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), mem_type, value) < 0) {
    fail("write_snapshot", path, std::string("cannot write attribute '") + name + "'");
  }
}

/// Attribute `name` of `loc`: the strings as one fixed-length string type (a scalar for one
/// string, a 1D array otherwise), null-terminated, so every reader (h5py, ParaView) shows text.
void write_string_attribute(hid_t loc, const char* name, const std::vector<std::string>& values,
                            bool scalar, const std::string& path) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  Type type(H5Tcopy(H5T_C_S1));
  if (!type.valid() || H5Tset_size(type.get(), width) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0)
    fail("write_snapshot", path, std::string("string type of attribute '") + name + "'");
  const hsize_t dims[1] = {static_cast<hsize_t>(values.size())};
  Space space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr));
  if (!space.valid()) fail("write_snapshot", path, std::string("attribute '") + name + "'");
  std::vector<char> buf(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::copy(values[k].begin(), values[k].end(), buf.begin() + static_cast<long>(k * width));
  Attribute attr(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), buf.data()) < 0) {
    fail("write_snapshot", path, std::string("cannot write attribute '") + name + "'");
  }
}

void write_dataset(hid_t file, const FieldView& f, Index n, const std::string& path) {
  const hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(f.components)};
  const int rank = f.components == 1 ? 1 : 2;
  Space space(H5Screate_simple(rank, dims, nullptr));
  if (!space.valid())
    fail("write_snapshot", path, "cannot create dataspace of dataset '" + f.name + "'");

  const bool is_f64 = f.type == DType::f64;
  const hid_t file_type = is_f64 ? H5T_IEEE_F64LE : H5T_STD_I32LE;
  const hid_t mem_type = is_f64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
  // No modification times in the file: the same state gives the same bytes (restart tests).
  Plist dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (!dcpl.valid() || H5Pset_obj_track_times(dcpl.get(), false) < 0)
    fail("write_snapshot", path, "cannot set up dataset '" + f.name + "'");
  Dataset ds(H5Dcreate2(file, f.name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                        H5P_DEFAULT));
  if (!ds.valid()) fail("write_snapshot", path, "cannot create dataset '" + f.name + "'");
  // One H5Dwrite for the whole field; nothing to write for an empty dataset.
  if (n > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.data) < 0) {
    fail("write_snapshot", path, "cannot write dataset '" + f.name + "'");
  }
  if (!f.units.empty()) write_string_attribute(ds.get(), "units", {f.units}, true, path);
  if (!ds.close()) fail("write_snapshot", path, "cannot close dataset '" + f.name + "'");
}

// ---------------------------------------------------------------------------------------------
// Reading.

template <class T>
T read_scalar_attribute(hid_t loc, const char* name, hid_t mem_type, const std::string& path) {
  Attribute attr(H5Aopen(loc, name, H5P_DEFAULT));
  if (!attr.valid()) fail("read_snapshot", path, std::string("missing attribute '") + name + "'");
  Space space(H5Aget_space(attr.get()));
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) {
    fail("read_snapshot", path, std::string("attribute '") + name + "' is not a scalar");
  }
  T value{};
  if (H5Aread(attr.get(), mem_type, &value) < 0) {
    fail("read_snapshot", path, std::string("cannot read attribute '") + name + "'");
  }
  return value;
}

/// The strings of attribute `name` of `loc` (fixed-length, as written above); empty if absent.
std::vector<std::string> read_string_attribute(hid_t loc, const char* name,
                                               const std::string& path) {
  if (H5Aexists(loc, name) <= 0) return {};
  Attribute attr(H5Aopen(loc, name, H5P_DEFAULT));
  Type type(attr.valid() ? H5Aget_type(attr.get()) : H5I_INVALID_HID);
  Space space(attr.valid() ? H5Aget_space(attr.get()) : H5I_INVALID_HID);
  if (!type.valid() || !space.valid() || H5Tget_class(type.get()) != H5T_STRING ||
      H5Tis_variable_str(type.get()) != 0)
    fail("read_snapshot", path, std::string("attribute '") + name + "' is not fixed-length text");
  const std::size_t width = H5Tget_size(type.get());
  const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  std::vector<char> buf(width * count + 1, '\0');
  if (H5Aread(attr.get(), type.get(), buf.data()) < 0)
    fail("read_snapshot", path, std::string("cannot read attribute '") + name + "'");
  std::vector<std::string> out;
  for (std::size_t k = 0; k < count; ++k) {
    const char* b = buf.data() + k * width;
    out.emplace_back(b, std::find(b, b + width, '\0'));
  }
  return out;
}

/// Reads dataset `name` (already opened as `ds`) into `snap`; the first one sets snap.n.
void read_dataset(hid_t ds, const std::string& name, const std::string& path, Snapshot& snap,
                  bool first) {
  Space space(H5Dget_space(ds));
  if (!space.valid()) fail("read_snapshot", path, "cannot get dataspace of dataset '" + name + "'");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 && rank != 2) {
    fail("read_snapshot", path,
         "dataset '" + name + "' has rank " + std::to_string(rank) + " (expected 1 or 2)");
  }
  hsize_t dims[2] = {0, 1};
  if (H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
    fail("read_snapshot", path, "cannot get dimensions of dataset '" + name + "'");
  }
  const hsize_t rows = dims[0];
  const hsize_t cols = rank == 2 ? dims[1] : 1;
  if (rows > static_cast<hsize_t>(INT32_MAX) || cols > static_cast<hsize_t>(INT32_MAX)) {
    fail("read_snapshot", path, "dataset '" + name + "' is too large");
  }
  if (first) {
    snap.n = static_cast<Index>(rows);
  } else if (static_cast<hsize_t>(snap.n) != rows) {
    fail("read_snapshot", path,
         "dataset '" + name + "' has " + std::to_string(rows) + " rows, expected " +
             std::to_string(snap.n));
  }

  Type type(H5Dget_type(ds));
  if (!type.valid()) fail("read_snapshot", path, "cannot get type of dataset '" + name + "'");
  const H5T_class_t cls = H5Tget_class(type.get());
  const std::size_t count = static_cast<std::size_t>(rows * cols);
  if (cls == H5T_FLOAT) {
    std::vector<double> v(count);
    if (count > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      fail("read_snapshot", path, "cannot read dataset '" + name + "'");
    }
    snap.f64[name] = std::move(v);
  } else if (cls == H5T_INTEGER) {
    std::vector<std::int32_t> v(count);
    if (count > 0 && H5Dread(ds, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      fail("read_snapshot", path, "cannot read dataset '" + name + "'");
    }
    snap.i32[name] = std::move(v);
  } else {
    fail("read_snapshot", path, "dataset '" + name + "' is neither float nor integer");
  }
  snap.components[name] = static_cast<int>(cols);
  const auto units = read_string_attribute(ds, "units", path);
  if (!units.empty()) snap.units[name] = units.front();
}

}  // namespace

void write_snapshot(const std::string& path, double time, long step, Index n,
                    const std::vector<FieldView>& fields,
                    const std::vector<std::string>& phase_names) {
  check_fields(path, n, fields);
  // One vertex cell per particle: the XDMF's Polyvertex topology reads its connectivity here.
  std::vector<std::int32_t> vertices(static_cast<std::size_t>(n));
  std::iota(vertices.begin(), vertices.end(), 0);
  const FieldView connectivity{kConnectivity, DType::i32, 1, vertices.data(), ""};
  ErrorSilencer silence;
  const std::string tmp = path + ".tmp";
  {
    TmpGuard guard(tmp);  // declared first: on failure the file is closed before it is removed
    File file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!file.valid()) fail("write_snapshot", path, "cannot create '" + tmp + "'");

    write_scalar_attribute(file.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, path);
    const std::int64_t step64 = step;
    write_scalar_attribute(file.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step64, path);
    write_string_attribute(file.get(), "time_units", {"s"}, true, path);
    if (!phase_names.empty())
      write_string_attribute(file.get(), "phase_names", phase_names, false, path);
    std::vector<double> padded;  // a 2D vector as 3D (written_components)
    for (const auto& f : fields) {
      if (written_components(f) == f.components) {
        write_dataset(file.get(), f, n, path);
        continue;
      }
      const auto* src = static_cast<const double*>(f.data);
      padded.assign(3 * static_cast<std::size_t>(n), 0.0);
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
        std::copy(src + 2 * i, src + 2 * i + 2, padded.begin() + static_cast<long>(3 * i));
      FieldView as3 = f;
      as3.components = 3;
      as3.data = padded.data();
      write_dataset(file.get(), as3, n, path);
    }
    write_dataset(file.get(), connectivity, n, path);

    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) fail("write_snapshot", path, "flush failed");
    if (!file.close()) fail("write_snapshot", path, "closing '" + tmp + "' failed");

    fsync_path(tmp, false, path);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      throw std::runtime_error("write_snapshot: cannot rename '" + tmp + "' to '" + path +
                               "': " + std::strerror(errno));
    }
    guard.disarm();
  }
  fsync_path(parent_dir(path), true, path);
}

Snapshot read_snapshot(const std::string& path) {
  ErrorSilencer silence;
  File file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) fail("read_snapshot", path, "cannot open file");

  Snapshot snap;
  snap.time = read_scalar_attribute<double>(file.get(), "time", H5T_NATIVE_DOUBLE, path);
  snap.step = static_cast<long>(
      read_scalar_attribute<std::int64_t>(file.get(), "step", H5T_NATIVE_INT64, path));
  snap.phase_names = read_string_attribute(file.get(), "phase_names", path);

  H5G_info_t info;
  if (H5Gget_info(file.get(), &info) < 0) fail("read_snapshot", path, "cannot list root group");
  bool first = true;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(file.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail("read_snapshot", path, "cannot get name of link " + std::to_string(i));
    std::string name(static_cast<std::size_t>(len), '\0');
    if (H5Lget_name_by_idx(file.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                           name.size() + 1, H5P_DEFAULT) < 0) {
      fail("read_snapshot", path, "cannot get name of link " + std::to_string(i));
    }
    Object obj(H5Oopen(file.get(), name.c_str(), H5P_DEFAULT));
    if (!obj.valid()) fail("read_snapshot", path, "cannot open object '" + name + "'");
    if (H5Iget_type(obj.get()) != H5I_DATASET) continue;  // groups etc. are not fields
    if (name == kConnectivity) continue;                  // the writer's own, not a field
    read_dataset(obj.get(), name, path, snap, first);
    first = false;
  }
  return snap;
}

}  // namespace sph::io
