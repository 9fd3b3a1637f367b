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
  std::string units;  ///< SI units of the values ("m/s"; "1" for a dimensionless or integer field)
  bool vector = false;  ///< a spatial vector (velocity), not a tensor or a tuple of scalars
};

/// The columns a snapshot stores for field `f`: a 2D vector other than the positions is written
/// with a zero z component, as the 3D vector that VTK readers (ParaView) take as a vector field.
inline int written_components(const FieldView& f) {
  return f.vector && f.components == 2 && f.name != "x" ? 3 : f.components;
}

}  // namespace sph::io
