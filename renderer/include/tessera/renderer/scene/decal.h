// Projected decals (docs/scene-format.md, "decals"): a projector box placed in the scene whose
// own surface inputs are applied, as an extra top layer, to the surfaces inside the box. The
// box is the unit cube centred at the origin of its `transform`; it projects along its -Z axis
// (the image faces +Z: seen from +Z it is upright, +X right, +Y up), with (u, v) = (x + 0.5,
// 0.5 - y) in box coordinates, through a planar texture mapping (scene/texture_mapping.h) so
// that its lookups get footprints from the projected ray differentials.
//
// Parsing allocates (names, the surface's mask chains); decalCoverage is a pure function, safe
// from any thread. attachDecals gives each shape that a decal's box overlaps (and that the
// decal targets) copies of its materials carrying the list of those decals (Material::decals),
// so the per-hit search is a short list with a box test first.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/material.h"

namespace tessera {

struct Scene;
struct SceneDesc;

struct Decal {
  std::string jsonPath;              // e.g. "decals[1]"
  glm::mat4 toWorld{1.0f};           // "transform": the projector box in the world
  glm::mat4 fromWorld{1.0f};         // its inverse
  glm::vec3 facing{0, 0, 1};         // unit world normal of the image plane (the box's +Z side)
  SurfaceInputs surface;             // base_color, roughness, metallic, specular, normal_map
  ScalarInput alpha{1.0f};           // "alpha": the coverage before the fades
  float sideSoftness = 0.05f;        // "edge_softness": falloff band at the side faces (box units)
  float depthSoftness = 0.05f;       // ... and at the depth ends (a second number, else the same)
  float fadeStart = 60.0f;           // "angle_fade" [start, end] in degrees between the surface's
  float fadeEnd = 85.0f;             //   front normal and `facing`: 1 up to start, 0 from end
  std::vector<std::string> targets;  // shape names; empty: every shape
};

// The decal at one JSON object of the top-level "decals" list. `shapeNames`: the scene's
// shape "name"s (targets must name one). Throws InputError naming the key.
Decal parseDecal(const nlohmann::json& value, const std::string& path,
                 const std::vector<std::string>& textureNames,
                 const std::vector<std::string>& shapeNames, const std::string& fileName);

// The decal's procedural coverage at world point p with unit front-face normal n, before its
// alpha: 0 outside the box; inside, smoothstep(d_side / sideSoftness) x smoothstep(d_depth /
// depthSoftness) x the angle fade, where d_side = 0.5 - max(|x|, |y|) and d_depth = 0.5 - |z|
// are the box-space distances to the side faces and to the depth ends, and the fade is
// smoothstep((end - angle) / (end - start)) (smoothstep(t) = 3t^2 - 2t^3 on t clamped to
// [0, 1]; a softness of 0 is a hard edge).
float decalCoverage(const Decal& decal, const glm::vec3& p, const glm::vec3& n);

// Resolves the decals' texture names, copies them into scene.decals and gives every shape
// whose world bounds meet a decal's box (and which the decal targets) materials listing those
// decals (non-emissive materials only; copies are appended, so other materials keep their
// indices).
void attachDecals(Scene& scene, const SceneDesc& desc);

}  // namespace tessera
