// Parallax offsets carried to both UV sets and the barycentrics, and the layers' over weights
// of a layered material at points of its parallax texture space (per-layer parallax heights).
#include "tessera/renderer/render/layer_heights.h"

#include <variant>

#include "tessera/renderer/scene/scene.h"

namespace tessera {

namespace {

// A mask chain as shading evaluates it (the multiply chain first, then the source, then the
// operators), the geometric sources' values recorded into `record` (when given) or read from
// `replay`.
float chainValue(const MaskInput& k, const MaskHit& hit, MaskReadings& readings,
                 const float* replay, float* record, int& cursor) {
  const float second =
      k.multiply ? chainValue(*k.multiply, hit, readings, replay, record, cursor) : 1.0f;
  const auto evaluate = [&] {
    return std::visit([&](const auto& source) { return source.evaluate(hit, readings); }, k.source);
  };
  float raw = 0.0f;
  if (maskSourceReadsTexture(k.source)) {
    raw = evaluate();
  } else {
    const bool kept = cursor < kMaxCachedMaskSources;
    if (record) {
      raw = evaluate();
      if (kept) record[cursor] = raw;
    } else {
      raw = kept ? replay[cursor] : 1.0f;
    }
    ++cursor;
  }
  return mat::applyMaskOps(k.ops, raw, second);
}

}  // namespace

void ParallaxOffsetMap::apply(const glm::vec2& offset, tex::Footprint& fp0, tex::Footprint& fp1,
                              glm::vec2& barycentrics) const {
  glm::vec2 own = offset;  // back to the UV set's own coordinates
  if (transformed) own = untransform * own;
  tex::Footprint& fp = uvSet == 1 ? fp1 : fp0;
  fp.u += own.x;
  fp.v += own.y;
  barycentrics = barycentric ? toBarycentrics * own : glm::vec2(0.0f);
  if (other) {
    const glm::vec2 d = toOther * barycentrics;
    tex::Footprint& o = uvSet == 1 ? fp0 : fp1;
    o.u += d.x;
    o.v += d.y;
  }
}

bool maskSourceReadsTexture(const MaskSource& source) {
  if (std::holds_alternative<TextureMask>(source)) return true;
  if (const auto* ao = std::get_if<AmbientOcclusionMask>(&source))
    return ao->source != AmbientOcclusionMask::Source::Rays;
  return false;
}

int geometricMaskSources(const MaskInput& mask) {
  int n = 0;
  for (const MaskInput* k = &mask; k; k = k->multiply.get())
    n += !maskSourceReadsTexture(k->source);
  return n;
}

void LayerHeights::cacheGeometricMasks(const MaskHit& hit, MaskReadings& readings) {
  int cursor = 0;
  const int n = static_cast<int>(material->layers.size());
  for (int i = 1; i < n; ++i) {
    start_[static_cast<std::size_t>(i)] = cursor;
    chainValue(material->layers[static_cast<std::size_t>(i)].mask, hit, readings, nullptr,
               cached_.data(), cursor);
  }
}

float LayerHeights::mask(int layer, const tex::Footprint& at0, const tex::Footprint& at1,
                         MaskReadings& readings) const {
  if (layer == 0) return 1.0f;
  // Only texture sources read the hit: the geometric ones come from the cache.
  const MaskHit hit{
      *scene,          at0,     at1,           glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.0f),
      glm::vec3(0.0f), nullptr, glm::uvec3(0), glm::vec2(0.0f), nullptr,         nullptr,
      fileOcclusion,   nullptr};
  int cursor = start_[static_cast<std::size_t>(layer)];
  return chainValue(material->layers[static_cast<std::size_t>(layer)].mask, hit, readings,
                    cached_.data(), nullptr, cursor);
}

void LayerHeights::weights(double u, double v, float* w) const {
  tex::Footprint at0 = set0, at1 = set1;
  glm::vec2 barycentrics;
  map.apply(glm::vec2(static_cast<float>(u - origin.x), static_cast<float>(v - origin.y)), at0, at1,
            barycentrics);
  const int n = static_cast<int>(material->layers.size());
  std::array<mat::MaterialLayer, mat::kMaxLayers> layers;  // top first, as mat::layerWeights
  MaskReadings readings;
  for (int i = 0; i < n; ++i)
    layers[static_cast<std::size_t>(n - 1 - i)].mask = mask(i, at0, at1, readings);
  const std::array<float, mat::kMaxLayers> over =
      mat::layerWeights({layers.data(), static_cast<std::size_t>(n)});
  for (int i = 0; i < n; ++i) w[i] = over[static_cast<std::size_t>(n - 1 - i)];
}

tex::HeightBlend LayerHeights::blend() const {
  tex::HeightBlend b;
  if (material == nullptr) return b;
  b.count = static_cast<int>(material->layers.size());
  for (int i = 0; i < b.count; ++i)
    b.fields[static_cast<std::size_t>(i)] =
        material->layers[static_cast<std::size_t>(i)].parallaxHeight.field.get();
  b.weights = this;
  return b;
}

}  // namespace tessera
