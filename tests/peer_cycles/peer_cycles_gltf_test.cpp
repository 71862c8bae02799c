// Peer test against Blender Cycles, the newer glTF features (label: peer-cycles;
// docs/peer-cycles.md): a camera and KHR_lights_punctual lights read from the file by both
// renderers, alphaMode MASK, a tangent-space normal map with generated tangents, and an emissive
// texture lighting the floor. Each is compared where both renderers evaluate the same model.
#include <glm/gtc/quaternion.hpp>

#include "peer_harness.h"

namespace tessera::test {
namespace {

// A glTF node rotation (quaternion x, y, z, w) turning the node's -Z towards `forward`, with its
// +Y as near the world's +Y as possible: how a glTF camera or light is aimed.
std::string aimRotation(const glm::vec3& forward) {
  const glm::vec3 back = -glm::normalize(forward);
  const glm::vec3 hint = std::abs(back.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 right = glm::normalize(glm::cross(hint, back));
  const glm::quat q = glm::quat_cast(glm::mat3(right, glm::cross(back, right), back));
  return "[" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " + std::to_string(q.z) +
         ", " + std::to_string(q.w) + "]";
}

// (f) The camera and the lights read from the glTF by both renderers: a perspective camera at
// the test's view, a directional light in lux and a point light in candela
// (KHR_lights_punctual), which Tessera converts with 683 lm/W (docs/gltf.md, "Units") and
// Blender's importer with its PBR_WATTS_TO_LUMENS = 683; the sphere is Lambertian in both, so
// every region is compared. The point light is far (8.6 units from the floor's centre): Blender's
// importer leaves a new light's radius at its 0.25 default, and Cycles' disk of radius r then
// gives d^2 / (d^2 + r^2) of the point's irradiance, 0.1 % there (of the point light's share).
TEST(PeerCycles, GltfCameraAndLights) {
  PeerCase c;
  c.name = "gltf-lights";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.model.cameras = {R"({"type": "perspective", "perspective": {"yfov": )" +
                     std::to_string(glm::radians(kFovY)) +
                     R"(, "aspectRatio": 1.3333333, "znear": 0.01}})"};
  c.model.punctualLights = {R"({"type": "directional", "intensity": )" +
                                std::to_string(683.0 * 2.4) +
                                R"(, "color": [1, 0.9583333, 0.875]})",
                            R"({"type": "point", "intensity": )" + std::to_string(683.0 * 60.0) +
                                R"(, "color": [1, 0.9, 0.8]})"};
  c.model.extensionsUsed = {"KHR_lights_punctual"};
  c.model.extraNodes = {
      R"({"camera": 0, "translation": )" + vec(kEye) + R"(, "rotation": )" +
          aimRotation(kTarget - kEye) + "}",
      R"({"extensions": {"KHR_lights_punctual": {"light": 0}}, "rotation": )" +
          aimRotation({-0.35f, -0.8f, -0.5f}) + "}",
      R"({"extensions": {"KHR_lights_punctual": {"light": 1}}, "translation": [3, 7, 4]})"};
  c.gltfCameraAndLights = true;
  c.lights = kSky;
  c.lambertOverride = "[0.8, 0.35, 0.2]";
  c.floorClearance = 0.0f;
  runPeer(c);
}

// (g) alphaMode MASK: a horizontal grey quad above the floor whose base colour texture's alpha
// is a sharp pattern (stripes of 0 and 255, nearest-texel in both), casting a striped shadow.
// Tessera removes the masked-out hits for every ray (docs/gltf.md, "How alpha is applied");
// Blender's importer sets blend_method CLIP (an EEVEE setting) and links the texture's alpha to
// the Principled BSDF's Alpha, which Cycles renders as transparency: binary here, so the same
// cut-out. Direct lighting only (max_depth 1, Cycles 0 bounces; transparent bounces are
// counted apart in Cycles): the floor, seen through and around the quad, lit by the sun and
// the sky both partly blocked by the quad, is then the same model and compared whole.
TEST(PeerCycles, AlphaMask) {
  TempDir tmp;
  PeerCase c;
  c.name = "alpha-mask";
  c.model.primitives = {horizontalQuad(0.9f, 0.6f, 0)};
  std::vector<unsigned char> rgba;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool solid = x % 3 == 0 || y == 2;
      rgba.insert(rgba.end(), {150, 150, 150, static_cast<unsigned char>(solid ? 255 : 0)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgba, 4)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "stencil", "alphaMode": "MASK", "doubleSided": true,
      "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
      "metallicFactor": 0, "roughnessFactor": 1}})"};
  c.lights =
      std::string(
          R"({"type": "directional", "direction": [0.2, -0.7, 0.6], "irradiance": [2.4, 2.3, 2.1]})") +
      "," + kSky;
  c.maxDepth = 1;
  c.floorClearance = 0.0f;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (h) A tangent-space normal map (linear PNG, OpenGL +Y green, nearest-texel) on a sphere
// without TANGENT: Tessera generates MikkTSpace-style per-vertex tangents, Blender's importer
// links a Normal Map node in tangent space, whose tangents Cycles takes from MikkTSpace. The
// texels tilt the normal by 24 degrees in four directions (+-tangent x +-bitangent), so a
// wrong handedness or green convention shows. The material is Lambert in both: Tessera's
// principled material with metallic 0 and KHR_materials_specular factor 0 is exactly Lambert,
// and render_cycles.py's --lambert-principled swaps each imported Principled BSDF for a Diffuse
// BSDF of roughness 0 with the same base colour and Normal input. The sphere is compared, and
// the floor beyond 4 radii: nearer, the light the sphere reflects onto it differs by ~0.15 %
// (z 3 to 5, systematic across seeds), the two renderers' treatment of shading normals bent
// away from the light or the viewer at grazing angles (docs/peer-cycles.md).
TEST(PeerCycles, NormalMap) {
  TempDir tmp;
  PeerCase c;
  c.name = "normal-map";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const glm::vec3 n =
          glm::normalize(glm::vec3(x % 2 ? 0.32f : -0.32f, y % 2 ? 0.32f : -0.32f, 1.0f));
      for (int i = 0; i < 3; ++i) {
        rgb.push_back(static_cast<unsigned char>(std::lround((n[i] * 0.5f + 0.5f) * 255.0f)));
      }
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "bumpy", "normalTexture": {"index": 0},
      "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.35, 0.2, 1],
      "metallicFactor": 0, "roughnessFactor": 1},
      "extensions": {"KHR_materials_specular": {"specularFactor": 0}}})"};
  c.model.extensionsUsed = {"KHR_materials_specular"};
  c.lights = std::string(kSun) + "," + kSky;
    c.objectIsLambert = true;
  c.tesseraOptions = {"--filter", "point"};
  c.cyclesOptions = {"--lambert-principled"};
  runPeer(c);
}

// (i) An emissive texture (sRGB, nearest-texel) times emissiveFactor x
// KHR_materials_emissive_strength on a black upright panel facing the camera, standing on the
// floor it lights, under a dim sky. Tessera's area lights are one-sided (the front emits) and
// Cycles' mesh emission two-sided: the floor behind the panel (z < 0) sees its back, so only
// floor points at least 0.25 in front of it are compared (a pixel's footprint on the floor is
// ~0.15 deep there), and the back stays out of view.
// Tessera evaluates the texture where next-event estimation samples the panel (docs/gltf.md),
// Cycles through the importer's Emission input. Direct lighting only, so the floor is the same
// model and compared whole. The factor is grey: Blender 3.4's importer puts a grey factor into
// the Emission Strength, but links a coloured one's Multiply node by its disabled float output
// (`outputs[0]`, io_scene_gltf2 gltf2_blender_pbrMetallicRoughness.py `emission`), so a
// textured emitter with a coloured factor emits nothing in Blender (docs/peer-cycles.md).
// The panel's triangulation matters to Cycles 3.4, not to Tessera: split along the other
// diagonal, Cycles' floor is 3.6 % too red and 3.0 % too little blue against the closed form
// (docs/peer-cycles.md, "The emissive texture case"), Tessera's within 0.3 % in both splits.
TEST(PeerCycles, EmissiveTexture) {
  TempDir tmp;
  PeerCase c;
  c.name = "emissive-tex";
  c.model.primitives = {verticalQuad({0, 0.55f, 0}, 0.5f, 0)};
  c.floorMinZ = 0.25f;
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const bool warm = x < 2;
      const bool bright = (x + y) % 2 == 0;
      rgb.insert(rgb.end(), {static_cast<unsigned char>(warm ? 255 : 60),
                             static_cast<unsigned char>(bright ? 200 : 90),
                             static_cast<unsigned char>(warm ? 40 : 255)});
    }
  }
  c.model.images = {pngBytes(tmp, 4, 4, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "panel", "pbrMetallicRoughness": {
      "baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 1},
      "emissiveTexture": {"index": 0}, "emissiveFactor": [0.9, 0.9, 0.9],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})"};
  c.model.extensionsUsed = {"KHR_materials_emissive_strength"};
  c.lights = R"({"type": "environment", "radiance": [0.05, 0.06, 0.08]})";
  c.maxDepth = 1;
  c.floorClearance = 0.0f;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

}  // namespace
}  // namespace tessera::test
