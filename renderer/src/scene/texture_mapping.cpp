// Parsing of a texture input's "mapping" (scene/texture_mapping.h).
#include "tessera/renderer/scene/texture_mapping.h"

#include <cmath>
#include <string>
#include <vector>

#include "tessera/renderer/scene/layer_mask.h"
#include "tessera/renderer/scene/scene_limits.h"
#include "tessera/renderer/scene/transform_parser.h"

namespace tessera {

namespace {

std::vector<std::string> kindNames() {
  std::vector<std::string> names;
  for (const MappingKindInfo& k : kMappingKinds) names.emplace_back(k.name);
  return names;
}

MappingKind kindNamed(const std::string& name) {
  for (const MappingKindInfo& k : kMappingKinds)
    if (k.name == name) return k.kind;
  return MappingKind::Uv;  // getChoice has refused anything else
}

// A number n (meaning [n, n]) or a pair, each component finite, non-zero when `nonZero`, and
// within the UV transform's bound.
glm::vec2 pair(JsonObject& o, const std::string& key, const glm::vec2& fallback, bool nonZero) {
  if (!o.has(key)) return fallback;
  glm::vec2 v;
  if (o.raw(key).is_number()) {
    v = glm::vec2(o.getFloat(key, 1.0f));
  } else {
    const std::vector<double> n = o.getNumbers(key, 2);
    v = glm::vec2(static_cast<float>(n[0]), static_cast<float>(n[1]));
  }
  if (std::abs(v.x) > kMaxUvTransformValue || std::abs(v.y) > kMaxUvTransformValue)
    o.fail(key, "components must be within ±1e6");
  if (nonZero && (v.x == 0.0f || v.y == 0.0f)) o.fail(key, "must be non-zero");
  return v;
}

void parseObject(JsonObject& m, TextureMapping& mapping) {
  mapping.kind = kindNamed(m.getChoice("type", "uv", kindNames()));
  if (mapping.kind == MappingKind::Uv) {
    m.finish();  // "uv" takes no parameters: uv_set and transform are the texture's keys
    return;
  }
  mapping.space = m.getChoice("space", "object", {"object", "world"}) == "world"
                      ? MappingSpace::World
                      : MappingSpace::Object;
  if (m.has("transform")) {
    JsonObject t = m.getObject("transform");
    mapping.fromSpace = glm::inverse(parseTransform(t));
  }
  mapping.scale = pair(m, "scale", glm::vec2(1.0f), true);
  mapping.offset = pair(m, "offset", glm::vec2(0.0f), false);
  if (mapping.kind == MappingKind::Triplanar) {
    mapping.sharpness = m.getFloat("sharpness", 4.0f);
    if (!(mapping.sharpness >= 1.0f && mapping.sharpness <= 64.0f))
      m.fail("sharpness", "must be in [1, 64]");
  }
  if (mapping.kind == MappingKind::Planar) {
    const std::string axis = m.getChoice("axis", "z", {"x", "y", "z"});
    mapping.axis = axis[0] - 'x';
  }
  m.finish();
}

}  // namespace

void parseTextureMapping(JsonObject& o, TextureMapping& mapping) {
  if (!o.has("mapping")) return;
  const auto& v = o.raw("mapping");
  if (v.is_string()) {
    mapping.kind = kindNamed(o.getChoice("mapping", "uv", kindNames()));
    return;
  }
  if (!v.is_object())
    o.fail("mapping", "expected a mapping name or an object {\"type\": \"triplanar\", ...}");
  JsonObject m = o.getObject("mapping");
  parseObject(m, mapping);
}

}  // namespace tessera
