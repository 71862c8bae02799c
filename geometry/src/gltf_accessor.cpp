#include "gltf_accessor.h"

#include "tessera/core/error.h"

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

// Decodes a run into `out` (count * components doubles), checking every byte is in bounds.
void readRun(const tinygltf::Model& model, const StridedRun& run, const std::string& context,
             double* out) {
  if (run.bufferView < 0 || static_cast<size_t>(run.bufferView) >= model.bufferViews.size()) {
    throw InputError(context + ": buffer view " + std::to_string(run.bufferView) +
                     " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(run.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    throw InputError(context + ": buffer view " + std::to_string(run.bufferView) +
                     " refers to missing buffer " + std::to_string(view.buffer));
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<size_t>(view.buffer)];
  if (view.byteOffset > buffer.data.size() ||
      view.byteLength > buffer.data.size() - view.byteOffset) {
    throw InputError(context + ": buffer view " + std::to_string(run.bufferView) +
                     " extends past the end of buffer " + std::to_string(view.buffer));
  }
  // Element layout: tightly packed unless the view declares a stride.
  const size_t compSize = componentSize(run.componentType);
  const size_t elementSize = compSize * static_cast<size_t>(run.components);
  const size_t stride =
      run.honourViewStride && view.byteStride != 0 ? view.byteStride : elementSize;
  if (run.count == 0) return;
  if (stride > kMaxStride) {
    throw InputError(context + ": buffer view " + std::to_string(run.bufferView) +
                     " has byte stride " + std::to_string(stride) + " (at most 252 allowed)");
  }
  if (stride < elementSize && run.count > 1) {
    throw InputError(context + ": buffer view " + std::to_string(run.bufferView) +
                     " has a byte stride smaller than its elements");
  }
  // Every element must lie inside the view (offset checked first so the sum cannot overflow).
  if (run.byteOffset > view.byteLength ||
      stride * (run.count - 1) + elementSize > view.byteLength - run.byteOffset) {
    throw InputError(context + ": accessor data extends past the end of buffer view " +
                     std::to_string(run.bufferView));
  }
  // Decode element by element.
  const unsigned char* base = buffer.data.data() + view.byteOffset + run.byteOffset;
  for (size_t e = 0; e < run.count; ++e) {
    for (int c = 0; c < run.components; ++c) {
      *out++ = decodeComponent(base + e * stride + static_cast<size_t>(c) * compSize,
                               run.componentType, run.normalized);
    }
  }
}

// Overwrites the elements named by a sparse accessor's index list with its values.
void applySparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                 const std::string& context, AccessorData& data) {
  const auto sparseCount = static_cast<size_t>(std::max(accessor.sparse.count, 0));
  // Indices of the replaced elements.
  StridedRun indexRun;
  indexRun.bufferView = accessor.sparse.indices.bufferView;
  indexRun.byteOffset = static_cast<size_t>(std::max(accessor.sparse.indices.byteOffset, 0));
  indexRun.count = sparseCount;
  indexRun.componentType = accessor.sparse.indices.componentType;
  indexRun.honourViewStride = false;
  if (componentSize(indexRun.componentType) == 0) {
    throw InputError(context + ": sparse accessor has an invalid index component type");
  }
  std::vector<double> indices(sparseCount);
  readRun(model, indexRun, context, indices.data());
  // Replacement values, same layout as the accessor's elements.
  StridedRun valueRun = indexRun;
  valueRun.bufferView = accessor.sparse.values.bufferView;
  valueRun.byteOffset = static_cast<size_t>(std::max(accessor.sparse.values.byteOffset, 0));
  valueRun.components = data.components;
  valueRun.componentType = accessor.componentType;
  valueRun.normalized = accessor.normalized;
  std::vector<double> values(sparseCount * static_cast<size_t>(data.components));
  readRun(model, valueRun, context, values.data());
  // Scatter.
  const auto width = static_cast<size_t>(data.components);
  for (size_t i = 0; i < sparseCount; ++i) {
    const double target = indices[i];
    if (!(target >= 0.0) || target >= static_cast<double>(data.count)) {
      throw InputError(context + ": sparse accessor index " + std::to_string(target) +
                       " is out of range");
    }
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(i * width), width,
                data.values.begin() +
                    static_cast<std::ptrdiff_t>(target) * static_cast<std::ptrdiff_t>(width));
  }
}

}  // namespace

AccessorData readAccessor(const tinygltf::Model& model, int index, const std::string& context) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    throw InputError(context + ": accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  const std::string where = context + " (accessor " + std::to_string(index) + ")";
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
  if (data.count > kMaxElements || sparseCount > data.count) {
    throw InputError(where + ": implausible element count " + std::to_string(data.count));
  }
  // Dense part (absent = zeros, as the spec says), then sparse substitutions.
  data.values.assign(data.count * static_cast<size_t>(data.components), 0.0);
  if (accessor.bufferView >= 0) {
    StridedRun run;
    run.bufferView = accessor.bufferView;
    run.byteOffset = accessor.byteOffset;
    run.count = data.count;
    run.components = data.components;
    run.componentType = accessor.componentType;
    run.normalized = accessor.normalized;
    readRun(model, run, where, data.values.data());
  }
  if (accessor.sparse.isSparse) applySparse(model, accessor, where, data);
  return data;
}

}  // namespace tessera::geometry_detail
