#pragma once
/// A typed, read-only view of one particle field, as the field registry hands it to writers.
#include <cstdint>
#include <sph/core/types.hpp>
#include <string>
#include <vector>

namespace sph::io {

enum class DType { f64, i32 };

/// `n` rows of `components` values, row-major, starting at `data`.
struct FieldView {
  std::string name;
  DType type = DType::f64;
  int components = 1;
  const void* data = nullptr;
};

}  // namespace sph::io
