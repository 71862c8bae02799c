// Layer-mask sources: parsing and validation of each alternative, its value at a hit, and the
// mask object around it (operators, multiply chain) — scene/layer_mask.h.
#include "tessera/renderer/scene/layer_mask.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tessera/renderer/render/mapped_lookup.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/render/surface_hit.h"
#include "tessera/renderer/scene/kind_table.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_limits.h"

namespace tessera {

glm::vec4 MaskHit::texture(const TextureRef& r) const {
  if (r.mapping.projected() && mapping) return lookupProjected(scene, r, *mapping);
  return lookupTexture(scene, r, footprint, footprint1);
}

int parseUvSet(JsonObject& o) {
  const int set = o.getInt("uv_set", 0);
  if (set != 0 && set != 1) o.fail("uv_set", "must be 0 or 1");
  return set;
}

namespace {

glm::vec2 transformPair(JsonObject& t, const std::string& key, const glm::vec2& fallback) {
  if (!t.has(key)) return fallback;
  const std::vector<double> v = t.getNumbers(key, 2);
  if (std::abs(v[0]) > kMaxUvTransformValue || std::abs(v[1]) > kMaxUvTransformValue)
    t.fail(key, "components must be within ±1e6");
  return {static_cast<float>(v[0]), static_cast<float>(v[1])};
}

}  // namespace

void parseTextureUv(JsonObject& o, TextureRef& r) {
  r.uvSet = parseUvSet(o);
  parseTextureMapping(o, r.mapping);
  if (!o.has("transform")) return;
  JsonObject t = o.getObject("transform");
  const glm::vec2 offset = transformPair(t, "offset", glm::vec2(0.0f));
  const float rotation = t.getFloat("rotation", 0.0f);
  if (std::abs(rotation) > kMaxUvTransformValue) t.fail("rotation", "must be within ±1e6");
  const glm::vec2 scale = transformPair(t, "scale", glm::vec2(1.0f));
  t.finish();
  r.transform = UvTransform::fromGltf(offset, rotation, scale);
}

float MaskHit::interpolatedCurvature() const {
  if (curvature->empty()) return 0.0f;
  const std::vector<float>& c = *curvature;
  const float b1 = barycentrics.x, b2 = barycentrics.y;
  return (1.0f - b1 - b2) * c[triangle.x] + b1 * c[triangle.y] + b2 * c[triangle.z];
}

ConstantMask ConstantMask::parse(JsonObject& o, const MaskParseContext&) {
  return {o.getFloat("value", 1.0)};
}
float ConstantMask::evaluate(const MaskHit&, MaskReadings&) const {
  return value;
}

TextureMask TextureMask::parse(JsonObject& o, const MaskParseContext& ctx) {
  TextureMask m;
  m.texture = ctx.texture(o, "texture");
  m.channel = ctx.channel(o, "channel");
  parseTextureUv(o, m.texture);
  return m;
}
float TextureMask::evaluate(const MaskHit& hit, MaskReadings&) const {
  return hit.texture(texture)[channel];
}

VertexColorMask VertexColorMask::parse(JsonObject& o, const MaskParseContext& ctx) {
  return {ctx.channel(o, "channel")};
}
float VertexColorMask::evaluate(const MaskHit& hit, MaskReadings&) const {
  return channel < 3 ? hit.vertexColor[channel] : 1.0f;
}

AmbientOcclusionMask AmbientOcclusionMask::parse(JsonObject& o, const MaskParseContext& ctx) {
  AmbientOcclusionMask m;
  const std::string source =
      o.getChoice("source", o.has("texture") ? "texture" : "rays", {"rays", "texture", "mesh"});
  if (source == "texture") {
    m.source = Source::Texture;
    m.texture = ctx.texture(o, "texture");
    m.channel = ctx.channel(o, "channel");
    parseTextureUv(o, m.texture);
  } else if (source == "mesh") {
    m.source = Source::Mesh;
  }
  if (m.source != Source::Rays) {  // the baked sources
    m.strength = o.getFloat("strength", 1.0);
    if (m.strength < 0.0f || m.strength > 1.0f) o.fail("strength", "must be in [0, 1]");
    return m;
  }
  m.radius = o.getFloat("radius", 1.0);
  m.rays = o.getInt("rays", 8);
  if (m.radius <= 0.0f) o.fail("radius", "must be > 0");
  if (m.rays < 1 || m.rays > 256) o.fail("rays", "must be in 1..256");
  return m;
}
float AmbientOcclusionMask::evaluate(const MaskHit& hit, MaskReadings& readings) const {
  if (source != Source::Rays) {
    float ao = 1.0f;
    if (source == Source::Texture) {
      ao = 1.0f + strength * (hit.texture(texture)[channel] - 1.0f);
    } else if (hit.fileOcclusion) {
      ao = 1.0f +
           strength *
               (occlusionAt(hit.scene, *hit.fileOcclusion, hit.footprint, hit.footprint1) - 1.0f);
    }
    readings.ambientOcclusion = ao;
    return ao;
  }
  if (!hit.query || !hit.sampler) return 1.0f;
  std::array<glm::vec2, 256> u;
  for (int i = 0; i < rays; ++i) u[i] = hit.sampler->uniform2();
  const glm::vec3 origin = offsetRayOrigin(hit.position, hit.geometricNormal, hit.geometricNormal);
  const float ao = mat::ambientOcclusion(*hit.query, origin, hit.normal, radius, rays,
                                         {u.data(), static_cast<std::size_t>(rays)});
  readings.ambientOcclusion = ao;
  return ao;
}

CavityMask CavityMask::parse(JsonObject& o, const MaskParseContext&) {
  return {o.getFloat("scale", 1.0)};
}
float CavityMask::evaluate(const MaskHit& hit, MaskReadings& readings) const {
  const float h = hit.interpolatedCurvature() * scale;
  readings.cavity = std::clamp(-h, 0.0f, 1.0f);
  return readings.cavity;
}

CurvatureMask CurvatureMask::parse(JsonObject& o, const MaskParseContext&) {
  return {o.getFloat("scale", 1.0)};
}
float CurvatureMask::evaluate(const MaskHit& hit, MaskReadings& readings) const {
  const float h = hit.interpolatedCurvature() * scale;
  readings.cavity = std::clamp(h, 0.0f, 1.0f);
  return readings.cavity;
}

NormalDirectionMask NormalDirectionMask::parse(JsonObject& o, const MaskParseContext&) {
  NormalDirectionMask m;
  m.direction = o.getVec3("direction", glm::vec3(0, 1, 0));
  requireWithin(o, "direction", m.direction, kMaxSceneCoordinate);
  if (glm::length(m.direction) < 1e-8f) o.fail("direction", "must be non-zero");
  m.direction = glm::normalize(m.direction);
  return m;
}
float NormalDirectionMask::evaluate(const MaskHit& hit, MaskReadings&) const {
  return std::max(0.0f, glm::dot(hit.normal, direction));
}

namespace {

// One mask of a "multiply" chain, `depth` the number of masks around it plus one. The depth is
// bounded, so this recursion, the chain's copies and its evaluation at a hit (shading.cpp
// maskValue) never go deeper than kMaxMaskDepth.
MaskInput parseMaskAt(JsonObject o, const MaskParseContext& ctx, int depth) {
  if (depth > kMaxMaskDepth) {
    o.fail("", "masks nest more than " + std::to_string(kMaxMaskDepth) +
                   " deep (\"multiply\" inside \"multiply\")");
  }
  MaskInput m;
  m.source = KindTable<MaskSource>::parse(o, std::string(ConstantMask::kType), ctx);
  m.ops.invert = o.getBool("invert", false);
  m.ops.bias = o.getFloat("bias", 0.5);
  m.ops.contrast = o.getFloat("contrast", 1.0);
  m.ops.threshold = o.getFloat("threshold", -1.0);
  m.ops.thresholdSoftness = o.getFloat("softness", 0.0);
  if (m.ops.bias <= 0.0f || m.ops.bias >= 1.0f) o.fail("bias", "must be in (0, 1)");
  if (o.has("multiply"))
    m.multiply = DeepCopied<MaskInput>(parseMaskAt(o.getObject("multiply"), ctx, depth + 1));
  o.finish();
  return m;
}

}  // namespace

MaskInput parseMask(JsonObject o, const MaskParseContext& ctx) {
  return parseMaskAt(std::move(o), ctx, 1);
}

bool readsFileOcclusion(const MaskInput& mask) {
  for (const MaskInput* k = &mask; k; k = k->multiply.get()) {
    const auto* ao = std::get_if<AmbientOcclusionMask>(&k->source);
    if (ao && ao->source == AmbientOcclusionMask::Source::Mesh) return true;
  }
  return false;
}

bool readsCurvature(const MaskInput& mask) {
  for (const MaskInput* k = &mask; k; k = k->multiply.get()) {
    if (std::visit([](const auto& s) { return s.kReadsCurvature; }, k->source)) return true;
  }
  return false;
}

}  // namespace tessera
