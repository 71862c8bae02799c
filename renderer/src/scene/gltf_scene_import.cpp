// glTF cameras and KHR_lights_punctual lights as scene cameras and lights, and the default
// scene around a glTF file rendered on its own (gltf_scene_import.h).
#include "tessera/renderer/scene/gltf_scene_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "tessera/core/error.h"
#include "tessera/geometry/gltf_scene.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

namespace {

void warn(const std::string& message) {
  std::fprintf(stderr, "warning: %s\n", message.c_str());
}

// Each file's cameras and lights, read once however many keys refer to it.
class PartsCache {
 public:
  explicit PartsCache(std::string sceneFile) : sceneFile_(std::move(sceneFile)) {}

  const GltfSceneParts& of(const std::string& file, const std::string& key) {
    auto it = parts_.find(file);
    if (it != parts_.end()) return it->second;
    std::error_code ec;  // an unusable name is not found, not an internal error
    if (!std::filesystem::exists(file, ec))
      throw InputError(sceneFile_ + ": " + key + ": file not found: " + excerptForMessage(file));
    try {
      // The parser's warnings are about meshes and materials: the mesh loader reports them.
      std::vector<std::string> ignored;
      return parts_.emplace(file, loadGltfSceneParts(file, &ignored)).first->second;
    } catch (const InputError& e) {
      // The viewer scene is named after the file itself: no second prefix then.
      if (sceneFile_ == file) throw;
      throw InputError(sceneFile_ + ": " + key + ": " + e.what());
    }
  }

 private:
  std::string sceneFile_;
  std::map<std::string, GltfSceneParts> parts_;
};

std::string describe(const GltfCamera& c) {
  return c.name.empty() ? "camera " + std::to_string(c.index) : "'" + c.name + "'";
}

// The camera `desc` selects among the file's, or null if the file has none and none was asked
// for by name or index.
const GltfCamera* selectCamera(const GltfSceneParts& parts, const CameraDesc& desc,
                               const std::string& where) {
  const auto& cams = parts.cameras;
  if (desc.gltfCameraIndex >= 0) {
    for (const GltfCamera& c : cams)
      if (c.index == desc.gltfCameraIndex) return &c;
    throw InputError(where + ": no camera with index " + std::to_string(desc.gltfCameraIndex) +
                     " is placed by a node of the scene in " + desc.gltfFile + " (" +
                     std::to_string(cams.size()) + " placed)");
  }
  if (!desc.gltfCamera.empty()) {
    std::vector<std::string> names;
    for (const GltfCamera& c : cams) {
      if (c.name == desc.gltfCamera || c.nodeName == desc.gltfCamera) return &c;
      if (!c.name.empty()) names.push_back(c.name);
    }
    std::string message =
        "no camera named '" + excerptForMessage(desc.gltfCamera) + "' in " + desc.gltfFile;
    const std::string sug = closestMatch(desc.gltfCamera, names);
    if (!sug.empty()) message += " (did you mean '" + excerptForMessage(sug) + "'?)";
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    message += names.empty() ? "; it has no named cameras" : "; its cameras: " + list;
    throw InputError(where + ": " + message);
  }
  // The first perspective camera, else the first one.
  const auto perspective =
      std::find_if(cams.begin(), cams.end(), [](const GltfCamera& c) { return c.perspective; });
  if (perspective != cams.end()) return &*perspective;
  return cams.empty() ? nullptr : &cams.front();
}

// Places `desc` as the glTF camera `c`.
void placeCamera(CameraDesc& desc, const GltfCamera& c) {
  desc.position = c.position;
  desc.lookAt = c.position + c.forward;
  desc.up = c.up;
  if (c.perspective) {
    desc.fovYDegrees = glm::degrees(c.yfov);
  } else {
    warn(desc.gltfFile + ": orthographic camera " + describe(c) +
         " is rendered as a perspective camera (fov_y " + std::to_string(desc.fovYDegrees) +
         " degrees) at its node: Tessera has no orthographic camera");
  }
  desc.gltfFile.clear();
  desc.gltfCamera.clear();
  desc.gltfCameraIndex = -1;
  desc.frameScene = false;
}

glm::vec3 directionBy(const glm::mat4& m, const glm::vec3& d, const glm::vec3& fallback) {
  const glm::vec3 v = glm::mat3(m) * d;
  const float length = glm::length(v);
  return length > 1e-12f && std::isfinite(length) ? v / length : fallback;
}

// KHR_lights_punctual light `l` (placed in the file's space) as a scene light placed by
// `toWorld`. Photometric to radiometric: candela / 683 = W/sr, lux / 683 = W/m^2 (Blender 3.4's
// importer, "Standard" lighting mode: point and spot watts = cd * 4 pi / 683, which Cycles
// emits as cd / 683 W/sr; sun strength = lux / 683 W/m^2).
LightKind sceneLight(const GltfLight& l, const glm::mat4& toWorld) {
  const glm::vec3 power = l.color * (l.intensity / kLumensPerWatt);
  const glm::vec3 position(toWorld * glm::vec4(l.position, 1.0f));
  const glm::vec3 direction = directionBy(toWorld, l.direction, glm::vec3(0, 0, -1));
  switch (l.type) {
    case GltfLight::Type::Point:
      return PointLight{position, power};
    case GltfLight::Type::Spot: {
      SpotLight s;
      s.position = position;
      s.direction = direction;
      s.intensity = power;
      s.innerConeDegrees = glm::degrees(l.innerConeAngle);
      s.outerConeDegrees = std::min(90.0f, glm::degrees(l.outerConeAngle));
      return s;
    }
    case GltfLight::Type::Directional:
      break;
  }
  DirectionalLight d;
  d.direction = direction;
  d.irradiance = power;
  return d;
}

void importLights(SceneDesc& desc, ShapeDecl& shape, PartsCache& cache) {
  const auto* mesh = std::get_if<MeshFile>(&shape.source);
  if (!mesh) return;
  const GltfSceneParts& parts = cache.of(mesh->file, shape.jsonPath + ".file");
  bool rangeWarned = false;
  for (std::size_t i = 0; i < parts.lights.size(); ++i) {
    const GltfLight& l = parts.lights[i];
    if (l.range > 0.0f && !rangeWarned) {
      warn(mesh->file +
           ": KHR_lights_punctual light range is ignored: Tessera's lights fall off "
           "with the inverse square of the distance everywhere (as Blender's)");
      rangeWarned = true;
    }
    LightDecl decl;
    decl.kind = sceneLight(l, shape.transform);
    decl.jsonPath = shape.jsonPath + ".import_lights[" + std::to_string(i) + "]";
    desc.lights.push_back(std::move(decl));
  }
  shape.importLights = false;
}

// Resolves the camera; returns the glTF camera used (null: none, or none asked for).
std::optional<GltfCamera> resolveCamera(SceneDesc& desc, PartsCache& cache) {
  CameraDesc& camera = desc.camera;
  if (camera.gltfFile.empty()) return std::nullopt;
  const std::string where = desc.fileName + ": camera.gltf";
  const GltfSceneParts& parts = cache.of(camera.gltfFile, "camera.gltf");
  const GltfCamera* chosen = selectCamera(parts, camera, where);
  if (!chosen) {
    if (camera.frameScene) {
      camera.gltfFile.clear();
      return std::nullopt;
    }
    throw InputError(where + ": " + camera.gltfFile + " has no camera placed by a node");
  }
  const GltfCamera result = *chosen;
  placeCamera(camera, result);
  return result;
}

std::optional<GltfCamera> resolveAll(SceneDesc& desc) {
  PartsCache cache(desc.fileName);
  std::optional<GltfCamera> camera = resolveCamera(desc, cache);
  for (ShapeDecl& s : desc.shapes)
    if (s.importLights) importLights(desc, s, cache);
  return camera;
}

bool allDigits(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

bool isGltfPath(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".gltf" || e == ".glb";
}

bool hasGltfSceneParts(const SceneDesc& desc) {
  if (!desc.camera.gltfFile.empty()) return true;
  return std::any_of(desc.shapes.begin(), desc.shapes.end(),
                     [](const ShapeDecl& s) { return s.importLights; });
}

void resolveGltfSceneParts(SceneDesc& desc) {
  resolveAll(desc);
}

void selectGltfCamera(SceneDesc& desc, const std::string& selector) {
  if (desc.camera.gltfFile.empty()) {
    for (const ShapeDecl& s : desc.shapes) {
      const auto* mesh = std::get_if<MeshFile>(&s.source);
      if (mesh && isGltfPath(mesh->file)) {
        desc.camera.gltfFile = mesh->file;
        break;
      }
    }
  }
  if (desc.camera.gltfFile.empty()) {
    throw InputError("--camera " + selector + ": " + desc.fileName +
                     " has no glTF file to take a camera from (no camera \"gltf\" and no glTF "
                     "mesh shape)");
  }
  desc.camera.gltfCamera.clear();
  desc.camera.gltfCameraIndex = -1;
  if (allDigits(selector)) {
    desc.camera.gltfCameraIndex = std::stoi(selector);
  } else {
    desc.camera.gltfCamera = selector;
  }
}

SceneDesc gltfViewerScene(const std::string& path, const std::string& cameraSelector) {
  SceneDesc d;
  d.fileName = path;
  d.baseDir = std::filesystem::path(path).parent_path().string();
  d.render.spp = 64;
  ShapeDecl shape;
  shape.source = MeshFile{path};
  shape.jsonPath = "shapes[0]";
  shape.importLights = true;
  d.shapes.push_back(shape);
  d.camera.gltfFile = path;
  d.camera.frameScene = true;
  d.camera.width = 640;
  d.camera.height = 480;
  if (!cameraSelector.empty()) selectGltfCamera(d, cameraSelector);
  const std::optional<GltfCamera> camera = resolveAll(d);
  if (camera && camera->perspective && camera->aspectRatio > 0.0f) {
    const float width = std::round(static_cast<float>(d.camera.height) * camera->aspectRatio);
    d.camera.width = static_cast<int>(std::clamp(width, 1.0f, 32768.0f));
  }
  if (d.lights.empty()) {
    // A dim uniform sky and a warm sun from above front left (a three-quarter light).
    LightDecl sky{EnvironmentLightDesc{}, "lights[0]"};
    std::get<EnvironmentLightDesc>(sky.kind).radiance = glm::vec3(0.25f, 0.28f, 0.33f);
    DirectionalLight sun;
    sun.direction = glm::normalize(glm::vec3(0.45f, -1.0f, -0.55f));
    sun.irradiance = glm::vec3(2.6f, 2.45f, 2.2f);
    sun.angularRadiusDegrees = 0.27f;
    d.lights.push_back(std::move(sky));
    d.lights.push_back(LightDecl{sun, "lights[1]"});
  }
  return d;
}

void frameSceneCamera(Scene& scene) {
  CameraDesc& c = scene.camera;
  if (!c.frameScene) return;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const auto& s : scene.shapes) {
    for (const auto& p : s.mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  // The sphere fits in a cone of half-angle a seen from distance radius / sin(a); the cone
  // of the narrower image axis lies inside the view frustum. 5 % margin.
  const float tanHalfY = std::tan(glm::radians(c.fovYDegrees) * 0.5f);
  const float tanHalfX = tanHalfY * static_cast<float>(c.width) / static_cast<float>(c.height);
  const float halfAngle = std::atan(std::min(tanHalfX, tanHalfY));
  const float distance = 1.05f * radius / std::sin(halfAngle);
  // 35 degrees to the right of the model's front (+Z, glTF's convention), 25 degrees above.
  const float azimuth = glm::radians(35.0f), elevation = glm::radians(25.0f);
  const glm::vec3 towardsCamera(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                std::cos(azimuth) * std::cos(elevation));
  c.position = centre + distance * towardsCamera;
  c.lookAt = centre;
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  c.frameScene = false;
}

}  // namespace tessera
