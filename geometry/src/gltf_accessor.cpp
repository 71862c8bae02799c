// glTF accessors decoded into doubles, every range checked before anything is allocated, and
// the checks a primitive's vertex attributes and indices must pass (see gltf_accessor.h).
#include "gltf_accessor.h"

#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace tessera::geometry_detail {
namespace {

constexpr int kComponentDouble = 5130;  // not in the spec's list, but tinygltf knows it
// Sanity limits that keep size arithmetic far from overflow (the spec caps strides at 252).
constexpr size_t kMaxElements = size_t{1} << 28;
constexpr size_t kMaxStride = 252;

// Loads a value of type T from possibly unaligned memory.
template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// Decodes one component, applying the glTF normalisation rules for integer types.
double decodeComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load<int8_t>(p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load<uint8_t>(p);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load<int16_t>(p);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load<uint16_t>(p);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return load<int32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return load<uint32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(p);
    case kComponentDouble:
      return load<double>(p);
    default:
      return 0.0;
  }
}

// Byte size of a component type, or 0 if unknown.
size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case kComponentDouble:
      return 8;
    default:
      return 0;
  }
}

// Number of components of a non-matrix accessor type, or 0.
int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;
  }
}

// A run of `count` elements inside a buffer view.
struct StridedRun {
  int bufferView = -1;
  size_t byteOffset = 0;  // within the buffer view
  size_t count = 0;
  int components = 1;
  int componentType = 0;
  bool normalized = false;
  bool honourViewStride = true;  // false for sparse data, which is always tightly packed
};

// Where a validated run's elements lie.
struct RunLayout {
  const unsigned char* base = nullptr;  // first element
  size_t stride = 0;
  size_t componentSize = 0;
};

// Checks that every byte of the run lies inside its buffer view and the view inside its buffer
// (the buffer's actual data, whatever its byteLength says), before anything is allocated.
RunLayout checkRun(const tinygltf::Model& model, const StridedRun& run,
                   const std::string& context) {
  const std::string viewName = "bufferViews[" + std::to_string(run.bufferView) + "]";
  if (run.bufferView < 0 || static_cast<size_t>(run.bufferView) >= model.bufferViews.size()) {
    throw InputError(context + ": " + viewName + " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(run.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    throw InputError(context + ": " + viewName + " refers to missing buffers[" +
                     std::to_string(view.buffer) + "]");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<size_t>(view.buffer)];
  if (view.byteOffset > buffer.data.size() ||
      view.byteLength > buffer.data.size() - view.byteOffset) {
    throw InputError(context + ": " + viewName + " (bytes " + std::to_string(view.byteOffset) +
                     " + " + std::to_string(view.byteLength) +
                     ") extends past the end of buffers[" + std::to_string(view.buffer) +
                     "], which has " + std::to_string(buffer.data.size()) + " bytes");
  }
  // Element layout: tightly packed unless the view declares a stride.
  RunLayout layout;
  layout.componentSize = componentSize(run.componentType);
  const size_t elementSize = layout.componentSize * static_cast<size_t>(run.components);
  layout.stride = run.honourViewStride && view.byteStride != 0 ? view.byteStride : elementSize;
  layout.base = buffer.data.data() + view.byteOffset;
  if (run.count == 0) return layout;
  if (layout.stride > kMaxStride) {
    throw InputError(context + ": " + viewName + " has byte stride " +
                     std::to_string(layout.stride) + " (at most 252 allowed)");
  }
  if (layout.stride < elementSize && run.count > 1) {
    throw InputError(context + ": " + viewName + " has a byte stride smaller than its elements");
  }
  // Every element must lie inside the view (offset checked first so the sum cannot overflow;
  // count <= kMaxElements and stride <= 252 keep the product far from overflow).
  if (run.byteOffset > view.byteLength ||
      layout.stride * (run.count - 1) + elementSize > view.byteLength - run.byteOffset) {
    throw InputError(context + ": " + std::to_string(run.count) + " elements of " +
                     std::to_string(elementSize) + " bytes from byte " +
                     std::to_string(run.byteOffset) + " extend past the end of " + viewName + " (" +
                     std::to_string(view.byteLength) + " bytes)");
  }
  layout.base += run.byteOffset;
  return layout;
}

// Decodes a checked run into `out` (count * components doubles).
void decodeRun(const StridedRun& run, const RunLayout& layout, double* out) {
  for (size_t e = 0; e < run.count; ++e) {
    for (int c = 0; c < run.components; ++c) {
      *out++ = decodeComponent(
          layout.base + e * layout.stride + static_cast<size_t>(c) * layout.componentSize,
          run.componentType, run.normalized);
    }
  }
}

// The index and value runs of a sparse accessor, checked.
struct SparseRuns {
  StridedRun indices, values;
  RunLayout indexLayout, valueLayout;
};

SparseRuns checkSparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                       int components, const std::string& context) {
  SparseRuns runs;
  StridedRun& indexRun = runs.indices;
  indexRun.bufferView = accessor.sparse.indices.bufferView;
  indexRun.byteOffset = static_cast<size_t>(std::max(accessor.sparse.indices.byteOffset, 0));
  indexRun.count = static_cast<size_t>(std::max(accessor.sparse.count, 0));
  indexRun.componentType = accessor.sparse.indices.componentType;
  indexRun.honourViewStride = false;
  const int type = indexRun.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    throw InputError(context + ": sparse.indices.componentType " + std::to_string(type) +
                     " is not an unsigned 8/16/32-bit integer");
  }
  runs.indexLayout = checkRun(model, indexRun, context + ": sparse.indices");
  // Replacement values, same layout as the accessor's elements.
  StridedRun& valueRun = runs.values;
  valueRun = indexRun;
  valueRun.bufferView = accessor.sparse.values.bufferView;
  valueRun.byteOffset = static_cast<size_t>(std::max(accessor.sparse.values.byteOffset, 0));
  valueRun.components = components;
  valueRun.componentType = accessor.componentType;
  valueRun.normalized = accessor.normalized;
  runs.valueLayout = checkRun(model, valueRun, context + ": sparse.values");
  return runs;
}

// Overwrites the elements named by a sparse accessor's index list with its values.
void applySparse(const SparseRuns& runs, const std::string& context, AccessorData& data) {
  const size_t sparseCount = runs.indices.count;
  std::vector<double> indices(sparseCount);
  decodeRun(runs.indices, runs.indexLayout, indices.data());
  std::vector<double> values(sparseCount * static_cast<size_t>(data.components));
  decodeRun(runs.values, runs.valueLayout, values.data());
  // Scatter.
  const auto width = static_cast<size_t>(data.components);
  for (size_t i = 0; i < sparseCount; ++i) {
    const double target = indices[i];
    if (!(target >= 0.0) || target >= static_cast<double>(data.count)) {
      throw InputError(context + ": sparse index " + std::to_string(i) + " is " +
                       std::to_string(static_cast<uint64_t>(target)) + " but the accessor has " +
                       std::to_string(data.count) + " elements");
    }
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(i * width), width,
                data.values.begin() +
                    static_cast<std::ptrdiff_t>(target) * static_cast<std::ptrdiff_t>(width));
  }
}

}  // namespace

uint64_t accessorBytes(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return 0;
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  return multiplyBytes(accessor.count,
                       static_cast<uint64_t>(componentCount(accessor.type)) * sizeof(double));
}

AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& context) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    throw InputError(context + ": accessors[" + std::to_string(index) + "] does not exist");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  const std::string where = context + " (accessors[" + std::to_string(index) + "])";
  // Element shape.
  AccessorData data;
  data.count = accessor.count;
  data.components = componentCount(accessor.type);
  data.componentType = accessor.componentType;
  if (data.components == 0) {
    throw InputError(where + ": matrix or unknown accessor types are not supported here");
  }
  if (componentSize(accessor.componentType) == 0) {
    throw InputError(where + ": unknown component type " + std::to_string(accessor.componentType));
  }
  // tinygltf leaves sparse.count uninitialised unless isSparse is set.
  const size_t sparseCount =
      accessor.sparse.isSparse ? static_cast<size_t>(std::max(accessor.sparse.count, 0)) : 0;
  if (data.count > kMaxElements) {
    throw InputError(where + ": implausible element count " + std::to_string(data.count) +
                     " (at most 2^28)");
  }
  if (sparseCount > data.count) {
    throw InputError(where + ": sparse.count " + std::to_string(sparseCount) +
                     " exceeds the element count " + std::to_string(data.count));
  }
  // Every range is checked and the memory counted before anything is allocated.
  StridedRun run;
  run.bufferView = accessor.bufferView;
  run.byteOffset = accessor.byteOffset;
  run.count = data.count;
  run.components = data.components;
  run.componentType = accessor.componentType;
  run.normalized = accessor.normalized;
  RunLayout dense;
  if (accessor.bufferView >= 0) dense = checkRun(model, run, where);
  SparseRuns sparse;
  if (accessor.sparse.isSparse) sparse = checkSparse(model, accessor, data.components, where);
  const uint64_t width = static_cast<uint64_t>(data.components) * sizeof(double);
  requireMemory(addBytes(multiplyBytes(data.count, width),
                         multiplyBytes(sparseCount, width + sizeof(double))),
                where + ": " + std::to_string(data.count) + " elements" +
                    (accessor.bufferView < 0 ? " without a buffer view" : ""));
  // Dense part (absent = zeros, as the spec says), then sparse substitutions.
  data.values.assign(data.count * static_cast<size_t>(data.components), 0.0);
  if (accessor.bufferView >= 0) decodeRun(run, dense, data.values.data());
  if (accessor.sparse.isSparse) applySparse(sparse, where, data);
  return data;
}

PrimitiveCost primitiveCost(const tinygltf::Model& model, const tinygltf::Primitive& prim) {
  constexpr const char* kAttributes[] = {"POSITION",   "NORMAL",  "TEXCOORD_0",
                                         "TEXCOORD_1", "COLOR_0", "TANGENT"};
  constexpr uint64_t kBytesPerVertex = 68;    // position, normal, 2 uvs, colour, tangent
  constexpr uint64_t kBytesPerTriangle = 16;  // three indices and a material
  const auto countOf = [&](int accessor) -> uint64_t {
    return accessor >= 0 && static_cast<size_t>(accessor) < model.accessors.size()
               ? model.accessors[static_cast<size_t>(accessor)].count
               : 0;
  };
  PrimitiveCost cost;
  for (const char* name : kAttributes) {
    const auto it = prim.attributes.find(name);
    if (it != prim.attributes.end())
      cost.transient = addBytes(cost.transient, accessorBytes(model, it->second));
  }
  const uint64_t vertices = countOf(prim.attributes.at("POSITION"));
  const uint64_t indices = prim.indices >= 0 ? countOf(prim.indices) : vertices;
  cost.transient = addBytes(cost.transient, addBytes(accessorBytes(model, prim.indices),
                                                     multiplyBytes(indices, sizeof(uint32_t))));
  cost.kept =
      addBytes(multiplyBytes(vertices, kBytesPerVertex), multiplyBytes(indices, kBytesPerTriangle));
  return cost;
}

bool positionsAllZero(const tinygltf::Model& model, const tinygltf::Primitive& prim) {
  const int index = prim.attributes.at("POSITION");
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return false;
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  return accessor.bufferView < 0 && !accessor.sparse.isSparse && accessor.count > 0;
}

std::optional<AccessorData> readAttribute(const tinygltf::Model& model,
                                          const tinygltf::Primitive& prim, const char* name,
                                          int minWidth, int maxWidth, size_t vertexCount,
                                          const std::string& context) {
  const auto it = prim.attributes.find(name);
  if (it == prim.attributes.end()) return std::nullopt;
  AccessorData data = readAccessor(model, it->second, context + " " + name);
  if (data.components < minWidth || data.components > maxWidth) {
    throw InputError(context + ": " + name + " has " + std::to_string(data.components) +
                     " components per element");
  }
  if (vertexCount != 0 && data.count != vertexCount) {
    throw InputError(context + ": " + name + " has " + std::to_string(data.count) +
                     " elements but POSITION has " + std::to_string(vertexCount));
  }
  return data;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                  size_t vertexCount, const std::string& context) {
  std::vector<uint32_t> indices;
  if (prim.indices < 0) {
    indices.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) indices[i] = static_cast<uint32_t>(i);
    return indices;
  }
  const AccessorData data = readAccessor(model, prim.indices, context + " indices");
  const int type = data.componentType;
  if (data.components != 1 || (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                               type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                               type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    throw InputError(context + ": indices must be scalar unsigned 8/16/32-bit integers");
  }
  indices.reserve(data.count);
  for (size_t i = 0; i < data.count; ++i) {
    const double v = data.values[i];
    if (v >= static_cast<double>(vertexCount)) {
      throw InputError(context + ": index " + std::to_string(i) + " is " +
                       std::to_string(static_cast<uint64_t>(v)) + " but the primitive has " +
                       std::to_string(vertexCount) + " vertices");
    }
    indices.push_back(static_cast<uint32_t>(v));
  }
  return indices;
}

}  // namespace tessera::geometry_detail
