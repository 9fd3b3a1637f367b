#pragma once
/// The one place that knows every particle field: sorting permutes, removal compacts and output
/// writes each registered field, so no module ever re-orders its own arrays.
/// Names are for output and restart only; physics code uses the typed members of Particles.
#include <algorithm>
#include <functional>
#include <memory>
#include <sph/core/types.hpp>
#include <sph/io/fields.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeindex>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sph {

/// Persistent fields carry state from step to step and are permuted on sort; scratch fields are
/// recomputed before use (rates, saved stage state) and are only resized.
enum class FieldRole { persistent, scratch };

class FieldRegistry {
 public:
  /// `units`: the SI units of the values, written with them (an HDF5 attribute of the dataset).
  template <class T>
  void add(std::string name, std::vector<T>& field, FieldRole role, bool output,
           std::string units = "1") {
    Entry e;
    e.name = std::move(name);
    e.role = role;
    e.output = output;
    // One gather buffer per element type, shared by the fields of that type and reused from
    // sort to sort: no allocation per sort, and a few bytes per particle instead of a second
    // copy of every persistent field.
    auto buffer = shared_buffer<T>();
    e.permute = [&field, buffer](const std::vector<Index>& order) {
      buffer->resize(order.size());
      const Index n = static_cast<Index>(order.size());
      T* const b = buffer->data();
#pragma omp parallel for schedule(static)
      for (Index k = 0; k < n; ++k) b[k] = field[order[k]];
      field.resize(order.size());  // a subset (erase_if) shrinks the field, in place
#pragma omp parallel for schedule(static)
      for (Index k = 0; k < n; ++k) field[k] = b[k];
    };
    e.resize = [&field](Index n) { field.resize(n); };
    e.bytes = [&field]() {
      return std::pair<void*, std::size_t>(field.data(), field.size() * sizeof(T));
    };
    e.view = [&field, nm = e.name, u = std::move(units)]() {
      io::FieldView v = view_of(nm, field);
      v.units = u;
      return v;
    };
    entries_.push_back(std::move(e));
  }

  /// new[k] = old[order[k]] for every persistent field (order: a permutation, or the kept subset
  /// in order); scratch fields keep their size.
  void permute(const std::vector<Index>& order) {
    for (auto& e : entries_)
      if (e.role == FieldRole::persistent) e.permute(order);
  }
  void resize(Index n) {
    for (auto& e : entries_) e.resize(n);
  }
  /// Makes a registered scratch field persistent (permuted on sort, compacted on removal): for
  /// state an integrator carries from one step to the next (the leapfrog's rates).
  void make_persistent(const std::string& name) {
    for (auto& e : entries_)
      if (e.name == name) {
        e.role = FieldRole::persistent;
        return;
      }
    throw std::invalid_argument("FieldRegistry::make_persistent: no field '" + name + "'");
  }
  /// The fields written to snapshots, as typed views.
  std::vector<io::FieldView> output_views() const {
    std::vector<io::FieldView> v;
    for (const auto& e : entries_)
      if (e.output) v.push_back(e.view());
    return v;
  }
  /// Restart: f(name, data, bytes) for every field (persistent and scratch, so a restored state
  /// is the saved one bit for bit, whatever a pass reads before it writes).
  template <class F>
  void for_each_bytes(F&& f) const {
    for (const auto& e : entries_) {
      const auto [data, bytes] = e.bytes();
      f(e.name, static_cast<const void*>(data), bytes);
    }
  }
  /// Restart: resizes every field to n and hands f(name, data, bytes) its storage to fill.
  template <class F>
  void restore_bytes(Index n, F&& f) {
    resize(n);
    for (auto& e : entries_) {
      const auto [data, bytes] = e.bytes();
      f(e.name, data, bytes);
    }
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : entries_) n.push_back(e.name);
    return n;
  }
  bool has(const std::string& name) const {
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const Entry& e) { return e.name == name; });
  }

 private:
  struct Entry {
    std::string name;
    FieldRole role;
    bool output;
    std::function<void(const std::vector<Index>&)> permute;
    std::function<void(Index)> resize;
    std::function<std::pair<void*, std::size_t>()> bytes;
    std::function<io::FieldView()> view;
  };

  template <class T>
  static io::FieldView view_of(const std::string& name, const std::vector<T>& f) {
    io::FieldView v;
    v.name = name;
    v.data = f.data();
    if constexpr (std::is_same_v<T, Real>) {
      v.type = io::DType::f64;
      v.components = 1;
    } else if constexpr (std::is_same_v<T, std::int32_t> || std::is_same_v<T, Kind>) {
      v.type = io::DType::i32;
      v.components = 1;
    } else {  // fixed-size Eigen vectors/matrices of Real, stored contiguously
      static_assert(std::is_same_v<typename T::Scalar, Real>);
      v.type = io::DType::f64;
      v.components = static_cast<int>(T::SizeAtCompileTime);
      v.vector = T::ColsAtCompileTime == 1;
    }
    return v;
  }
  template <class T>
  std::shared_ptr<std::vector<T>> shared_buffer() {
    auto& slot = buffers_[std::type_index(typeid(T))];
    if (!slot) slot = std::make_shared<std::vector<T>>();
    return std::static_pointer_cast<std::vector<T>>(slot);
  }
  std::vector<Entry> entries_;
  std::unordered_map<std::type_index, std::shared_ptr<void>> buffers_;
};

}  // namespace sph
