// Internal: decoding glTF accessors (dense, strided, sparse) into doubles with bounds checks,
// the checks on a primitive's attributes and indices, and the memory estimate of a primitive
// made of them.
// Not part of the public geometry interface.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <optional>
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

// Reads accessor `index` (SCALAR or VEC2..VEC4). Throws InputError prefixed with `context` and
// naming "accessors[i]" for a missing accessor, matrix types, unknown component types, more than
// 2^28 elements, data outside its buffer view or the view outside its buffer (dense and sparse
// parts), all checked before anything is allocated, and when the decoded doubles would exceed
// the memory limit (requireMemory; an accessor without a buffer view is zeros, but costs as much).
AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& context);

// The bytes readAccessor will allocate for accessor `index`'s decoded elements (0 if it does
// not exist); for estimates before a primitive is read.
uint64_t accessorBytes(const tinygltf::Model& model, int index);

// What converting a primitive costs, estimated from its accessors' counts before any is read:
// the decoded accessors (doubles) while it is converted, and the triangle mesh kept afterwards.
// The primitive must have a POSITION attribute.
struct PrimitiveCost {
  uint64_t transient = 0;
  uint64_t kept = 0;
};
PrimitiveCost primitiveCost(const tinygltf::Model& model, const tinygltf::Primitive& prim);

// True if the primitive's POSITION accessor has neither a buffer view nor sparse values: every
// vertex would be at the origin (the spec's zeros), so nothing could be rendered.
bool positionsAllZero(const tinygltf::Model& model, const tinygltf::Primitive& prim);

// Reads the primitive's vertex attribute `name` (nullopt when it has none), requiring
// `minWidth`..`maxWidth` components per element and, if `vertexCount` is not 0, that many
// elements. Throws InputError prefixed with `context` otherwise (and as readAccessor does).
std::optional<AccessorData> readAttribute(const tinygltf::Model& model,
                                          const tinygltf::Primitive& prim, const char* name,
                                          int minWidth, int maxWidth, size_t vertexCount,
                                          const std::string& context);

// The primitive's vertex indices: its index accessor (scalar unsigned 8/16/32-bit integers,
// each below `vertexCount`), or 0..vertexCount-1 without one. Throws InputError prefixed with
// `context` for another type or an index out of range.
std::vector<uint32_t> readIndices(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                  size_t vertexCount, const std::string& context);

}  // namespace tessera::geometry_detail
