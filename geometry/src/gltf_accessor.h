// Internal: decoding glTF accessors (dense, strided, sparse) into doubles with bounds checks.
// Not part of the public geometry interface.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <vector>

namespace tessera::geometry_detail {

// An accessor's elements, `components` doubles per element (normalised integers already
// mapped to [0, 1] or [-1, 1]).
struct AccessorData {
  size_t count = 0;
  int components = 0;
  int componentType = 0;
  std::vector<double> values;  // count * components
  double at(size_t element, int component) const {
    return values[element * static_cast<size_t>(components) + static_cast<size_t>(component)];
  }
};

// Reads accessor `index` (SCALAR or VEC2..VEC4). Throws InputError prefixed with `context` for
// a missing accessor, matrix types, unknown component types or data outside its buffers.
AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& context);

}  // namespace tessera::geometry_detail
