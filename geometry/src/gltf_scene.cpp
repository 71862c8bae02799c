// The cameras and KHR_lights_punctual lights of a glTF file (gltf_scene.h): a walk over the node
// hierarchy of the rendered scene, separate from the mesh loader's (gltf_loader.cpp), sharing
// only the parse, the root nodes and the node transforms (gltf_model.h).
#include "tessera/geometry/gltf_scene.h"

#include "gltf_model.h"
#include "tessera/core/error.h"

#include <cmath>

namespace tessera {
namespace {

using geometry_detail::localTransform;

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPi = 3.141592653589793;

// The unit direction `m` maps the local vector `v` to; `fallback` if it collapses (a singular
// transform).
glm::vec3 mappedDirection(const glm::dmat4& m, const glm::dvec3& v, const glm::vec3& fallback) {
  const glm::dvec3 d = glm::dmat3(m) * v;
  const double length = glm::length(d);
  return length > 1e-12 && std::isfinite(length) ? glm::vec3(d / length) : fallback;
}

// Validates and converts light `index` of the file's KHR_lights_punctual array.
GltfLight convertLight(const tinygltf::Model& model, int index, const std::string& path) {
  const std::string where =
      path + ": extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
  const tinygltf::Light& in = model.lights[static_cast<size_t>(index)];
  GltfLight l;
  l.index = index;
  l.name = in.name;
  if (in.type == "point") {
    l.type = GltfLight::Type::Point;
  } else if (in.type == "spot") {
    l.type = GltfLight::Type::Spot;
  } else if (in.type == "directional") {
    l.type = GltfLight::Type::Directional;
  } else {
    throw InputError(where + ".type: unknown light type '" + in.type +
                     "' (expected point, spot or directional)");
  }
  if (!in.color.empty()) {
    if (in.color.size() != 3) throw InputError(where + ".color: needs 3 numbers");
    l.color = glm::vec3(in.color[0], in.color[1], in.color[2]);
    if (!(l.color.r >= 0 && l.color.g >= 0 && l.color.b >= 0))
      throw InputError(where + ".color: must be >= 0");
  }
  l.intensity = static_cast<float>(in.intensity);
  if (!(in.intensity >= 0.0) || !std::isfinite(in.intensity))
    throw InputError(where + ".intensity: must be a finite number >= 0");
  l.range = static_cast<float>(in.range);
  if (!(in.range >= 0.0)) throw InputError(where + ".range: must be > 0");
  if (l.type == GltfLight::Type::Spot) {
    const double inner = in.spot.innerConeAngle, outer = in.spot.outerConeAngle;
    if (!(outer > 0.0 && outer <= kHalfPi + 1e-6))
      throw InputError(where + ".spot.outerConeAngle: must be in (0, pi/2]");
    if (!(inner >= 0.0 && inner < outer))
      throw InputError(where + ".spot.innerConeAngle: must be >= 0 and less than outerConeAngle");
    l.innerConeAngle = static_cast<float>(inner);
    l.outerConeAngle = static_cast<float>(std::min(outer, kHalfPi));
  }
  return l;
}

// Validates and converts camera `index` of the file's `cameras`.
GltfCamera convertCamera(const tinygltf::Model& model, int index, const std::string& path) {
  const std::string where = path + ": cameras[" + std::to_string(index) + "]";
  const tinygltf::Camera& in = model.cameras[static_cast<size_t>(index)];
  GltfCamera c;
  c.index = index;
  c.name = in.name;
  c.perspective = in.type != "orthographic";
  if (c.perspective) {
    const double yfov = in.perspective.yfov;
    if (!(yfov > 0.0 && yfov < kPi))
      throw InputError(where + ".perspective.yfov: must be in (0, pi)");
    if (!(in.perspective.aspectRatio >= 0.0) || !std::isfinite(in.perspective.aspectRatio))
      throw InputError(where + ".perspective.aspectRatio: must be > 0");
    c.yfov = static_cast<float>(yfov);
    c.aspectRatio = static_cast<float>(in.perspective.aspectRatio);
    c.znear = static_cast<float>(in.perspective.znear);
  } else {
    c.znear = static_cast<float>(in.orthographic.znear);
  }
  return c;
}

// The KHR_lights_punctual light index a node refers to, or -1.
int nodeLight(const tinygltf::Node& node, const std::string& context, size_t lightCount) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end()) return -1;
  const tinygltf::Value& light = it->second.Get("light");
  if (!light.IsNumber() && !light.IsInt())
    throw InputError(context + ": extensions.KHR_lights_punctual.light: expected a light index");
  const int index = light.GetNumberAsInt();
  if (index < 0 || static_cast<size_t>(index) >= lightCount) {
    throw InputError(context + ": extensions.KHR_lights_punctual.light: light " +
                     std::to_string(index) + " does not exist");
  }
  return index;
}

// Walks the node hierarchy, collecting the cameras and lights nodes place.
class PartsCollector {
 public:
  PartsCollector(const tinygltf::Model& model, const std::string& path)
      : model_(model), path_(path) {}

  // Visits every node under `roots`, in order (gltf_model.h walkNodeTrees).
  void visitTrees(const std::vector<int>& roots) {
    geometry_detail::walkNodeTrees(model_, roots, path_, [&](size_t i, const glm::dmat4& parent) {
      const tinygltf::Node& node = model_.nodes[i];
      const std::string context = path_ + ": nodes[" + std::to_string(i) + "]";
      const glm::dmat4 world = parent * localTransform(node, context);
      if (node.camera >= 0) addCamera(node, world, context);
      if (const int light = nodeLight(node, context, model_.lights.size()); light >= 0)
        addLight(light, world);
      return world;
    });
  }

  GltfSceneParts& result() { return result_; }

 private:
  void addCamera(const tinygltf::Node& node, const glm::dmat4& world, const std::string& context) {
    if (static_cast<size_t>(node.camera) >= model_.cameras.size()) {
      throw InputError(context + ".camera: camera " + std::to_string(node.camera) +
                       " does not exist");
    }
    GltfCamera c = convertCamera(model_, node.camera, path_);
    c.nodeName = node.name;
    if (c.name.empty()) c.name = node.name;
    c.position = glm::vec3(world[3]);
    c.forward = mappedDirection(world, glm::dvec3(0, 0, -1), c.forward);
    c.up = mappedDirection(world, glm::dvec3(0, 1, 0), c.up);
    result_.cameras.push_back(c);
  }

  // The spec: a light's properties ignore the node's scale; only its position and
  // orientation come from the transform.
  void addLight(int index, const glm::dmat4& world) {
    GltfLight l = convertLight(model_, index, path_);
    l.position = glm::vec3(world[3]);
    l.direction = mappedDirection(world, glm::dvec3(0, 0, -1), l.direction);
    result_.lights.push_back(l);
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  GltfSceneParts result_;
};

}  // namespace

GltfSceneParts loadGltfSceneParts(const std::string& path, std::vector<std::string>* warnings) {
  const tinygltf::Model model = geometry_detail::parseGltfModel(path, warnings);
  PartsCollector collector(model, path);
  collector.visitTrees(geometry_detail::gltfRootNodes(model, path));
  return std::move(collector.result());
}

}  // namespace tessera
