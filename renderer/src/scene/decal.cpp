// Decals: parsing, the procedural coverage, and attaching them to the shapes they project on
// (scene/decal.h).
#include "tessera/renderer/scene/decal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/material_parser.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/transform_parser.h"

namespace tessera {

namespace {

// The keys a decal shares with a principled material: parsed by the material parser.
constexpr const char* kSurfaceKeys[] = {"base_color", "roughness",  "metallic",
                                        "specular",   "normal_map", "alpha"};

float smoothstep01(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Every texture of the decal reads its projection: planar along the box's z, in the world.
void projectTextures(Decal& d, JsonObject& o) {
  TextureMapping mapping;
  mapping.kind = MappingKind::Planar;
  mapping.space = MappingSpace::World;
  mapping.fromSpace = d.fromWorld;
  mapping.axis = 2;
  mapping.offset = glm::vec2(0.5f);
  const std::pair<TextureRef*, const char*> inputs[] = {
      {&d.surface.baseColor.texture, "base_color"}, {&d.surface.roughness.texture, "roughness"},
      {&d.surface.metallic.texture, "metallic"},    {&d.surface.specular.texture, "specular"},
      {&d.surface.normalMap.texture, "normal_map"}, {&d.alpha.texture, "alpha"}};
  for (const auto& [r, key] : inputs) {
    if (r->mapping.projected())
      o.fail(key, "a decal's textures are projected by the decal: no \"mapping\"");
    r->mapping = mapping;
  }
}

void parseFades(JsonObject& o, Decal& d) {
  if (o.has("edge_softness")) {
    if (o.raw("edge_softness").is_number()) {
      d.sideSoftness = d.depthSoftness = o.getFloat("edge_softness", 0.05f);
    } else {
      const std::vector<double> v = o.getNumbers("edge_softness", 2);
      d.sideSoftness = static_cast<float>(v[0]);
      d.depthSoftness = static_cast<float>(v[1]);
    }
    const auto ok = [](float s) { return s >= 0.0f && s <= 0.5f; };
    if (!ok(d.sideSoftness) || !ok(d.depthSoftness))
      o.fail("edge_softness", "must be in [0, 0.5] (box units)");
  }
  if (o.has("angle_fade")) {
    const std::vector<double> v = o.getNumbers("angle_fade", 2);
    d.fadeStart = static_cast<float>(v[0]);
    d.fadeEnd = static_cast<float>(v[1]);
    if (!(d.fadeStart >= 0.0f && d.fadeStart < d.fadeEnd && d.fadeEnd <= 180.0f))
      o.fail("angle_fade", "expected [start, end] degrees with 0 <= start < end <= 180");
  }
}

void parseTargets(JsonObject& o, Decal& d, const std::vector<std::string>& shapeNames) {
  if (!o.has("targets")) return;
  const auto& v = o.raw("targets");
  if (!v.is_array()) o.fail("targets", "expected an array of shape names");
  for (const auto& name : v) {
    if (!name.is_string()) o.fail("targets", "expected an array of shape names");
    const std::string n = name.get<std::string>();
    if (std::find(shapeNames.begin(), shapeNames.end(), n) == shapeNames.end()) {
      std::string message = "no shape is named '" + excerptForMessage(n) + "'";
      const std::string s = closestMatch(n, shapeNames);
      if (!s.empty()) message += " (did you mean '" + excerptForMessage(s) + "'?)";
      o.fail("targets", message);
    }
    d.targets.push_back(n);
  }
}

// World bounds of a shape (all its placements) and of a decal's box.
struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool meets(const Bounds& b) const {
    return glm::all(glm::lessThanEqual(lo, b.hi)) && glm::all(glm::lessThanEqual(b.lo, hi));
  }
};

Bounds boxBounds(const glm::mat4& toWorld, const Bounds& local) {
  Bounds b;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? local.hi.x : local.lo.x, (c & 2) ? local.hi.y : local.lo.y,
                           (c & 4) ? local.hi.z : local.lo.z);
    b.add(glm::vec3(toWorld * glm::vec4(corner, 1.0f)));
  }
  return b;
}

Bounds shapeBounds(const Shape& s) {
  Bounds own;
  for (const glm::vec3& p : s.mesh.positions) own.add(p);
  if (s.instances.empty()) return own;
  Bounds all;
  for (const MeshPlacement& m : s.instances) {
    const Bounds b = boxBounds(m.objectToWorld, own);
    all.add(b.lo);
    all.add(b.hi);
  }
  return all;
}

}  // namespace

Decal parseDecal(const nlohmann::json& value, const std::string& path,
                 const std::vector<std::string>& textureNames,
                 const std::vector<std::string>& shapeNames, const std::string& fileName) {
  JsonObject o(value, path, fileName);
  if (!value.is_object()) o.fail("", "expected a decal object");
  Decal d;
  d.jsonPath = path;
  JsonObject t = o.getObject("transform");
  d.toWorld = parseTransform(t);
  d.fromWorld = glm::inverse(d.toWorld);
  d.facing = glm::normalize(glm::transpose(glm::mat3(d.fromWorld)) * glm::vec3(0, 0, 1));
  // The surface keys go to the material parser, as a principled material's.
  nlohmann::json surface = nlohmann::json::object();
  surface["type"] = "principled";
  for (const char* key : kSurfaceKeys)
    if (o.has(key)) surface[key] = value.at(key);
  Material m = parseMaterial("decal", JsonObject(surface, path, fileName), textureNames, fileName);
  d.surface = m.layers.at(0);
  d.alpha = m.alpha.alpha;
  parseFades(o, d);
  parseTargets(o, d, shapeNames);
  o.finish();
  projectTextures(d, o);
  return d;
}

float decalCoverage(const Decal& d, const glm::vec3& p, const glm::vec3& n) {
  const glm::vec3 q(d.fromWorld * glm::vec4(p, 1.0f));
  const glm::vec3 a = glm::abs(q);
  if (!(a.x <= 0.5f && a.y <= 0.5f && a.z <= 0.5f)) return 0.0f;
  const float side = 0.5f - std::max(a.x, a.y), depth = 0.5f - a.z;
  float c = 1.0f;
  if (d.sideSoftness > 0.0f) c *= smoothstep01(side / d.sideSoftness);
  if (d.depthSoftness > 0.0f) c *= smoothstep01(depth / d.depthSoftness);
  const float angle = glm::degrees(std::acos(std::clamp(glm::dot(n, d.facing), -1.0f, 1.0f)));
  return c * smoothstep01((d.fadeEnd - angle) / (d.fadeEnd - d.fadeStart));
}

void attachDecals(Scene& scene, const SceneDesc& desc) {
  if (desc.decals.empty()) return;
  const auto textureIndex = [&](TextureRef& r) {
    if (!r.present()) return;
    for (std::size_t i = 0; i < scene.textures.size(); ++i)
      if (scene.textures[i].name == r.name) r.index = static_cast<int>(i);
  };
  std::vector<Bounds> boxes;
  for (const Decal& declared : desc.decals) {
    Decal d = declared;
    forEachTexture(d.surface, textureIndex);
    textureIndex(d.alpha.texture);
    boxes.push_back(boxBounds(d.toWorld, Bounds{glm::vec3(-0.5f), glm::vec3(0.5f)}));
    scene.decals.push_back(std::move(d));
  }
  std::map<std::string, std::string> nameOf;  // shape JSON path -> its "name"
  for (const ShapeDecl& s : desc.shapes) nameOf[s.jsonPath] = s.name;
  std::map<std::pair<int, std::vector<int>>, int> copies;  // (material, decals) -> material
  for (Shape& shape : scene.shapes) {
    const std::string& name = nameOf[shape.jsonPath];
    const Bounds bounds = shapeBounds(shape);
    std::vector<int> list;
    for (std::size_t k = 0; k < scene.decals.size(); ++k) {
      const auto& targets = scene.decals[k].targets;
      const bool targeted =
          targets.empty() || std::find(targets.begin(), targets.end(), name) != targets.end();
      if (targeted && bounds.meets(boxes[k])) list.push_back(static_cast<int>(k));
    }
    if (list.empty()) continue;
    for (int& material : shape.triangleMaterial) {
      const Material& m = scene.materials[material];
      if (m.kind == MaterialKind::Emissive || m.isEmissive()) continue;
      auto [it, added] = copies.try_emplace({material, list}, 0);
      if (added) {
        Material copy = m;
        copy.decals = list;
        copy.usesTextures = true;  // decals need the footprints (and never a constant BSDF)
        it->second = static_cast<int>(scene.materials.size());
        scene.materials.push_back(std::move(copy));
      }
      material = it->second;
    }
  }
}

}  // namespace tessera
