// The cameras and KHR_lights_punctual lights of a glTF 2.0 file, placed in scene space by the
// node hierarchy (docs/gltf.md). The triangles and materials are loadGltf's (gltf_loader.h);
// this reads only the nodes that carry a camera or a light.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace tessera {

// A camera as a node places it: glTF cameras look down their local -Z with +Y up.
struct GltfCamera {
  std::string name;          // the camera's name, else its node's name (may be empty)
  std::string nodeName;      // the node's name (may be empty)
  int index = -1;            // index into the file's `cameras`
  bool perspective = true;   // false: orthographic (xmag / ymag are not kept)
  float yfov = 0.7f;         // perspective: vertical field of view, radians (0, pi)
  float aspectRatio = 0.0f;  // perspective: width / height; 0 = not given
  float znear = 0.0f;        // near plane (kept for reference; Tessera does not clip)
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit: the node's -Z
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit: the node's +Y
};

// A KHR_lights_punctual light as a node places it; lights shine down their local -Z.
struct GltfLight {
  enum class Type { Point, Spot, Directional };
  Type type = Type::Point;
  std::string name;  // the light's name (may be empty)
  int index = -1;    // index into the extension's `lights`
  glm::vec3 color{1.0f};
  float intensity = 1.0f;       // point and spot: candela (lm/sr); directional: lux (lm/m^2)
  float range = 0.0f;           // 0 = infinite (not given)
  float innerConeAngle = 0.0f;  // spot: radians, [0, outer)
  float outerConeAngle = 0.78539816339744831f;  // spot: radians, (0, pi/2]
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit: where the light shines (the node's -Z)
};

struct GltfSceneParts {
  // Every node of the rendered scene that has a camera, in depth-first node order (a camera
  // used by several nodes appears once per node).
  std::vector<GltfCamera> cameras;
  std::vector<GltfLight> lights;  // every node with a KHR_lights_punctual light, same order
};

// Reads the cameras and lights of the scene loadGltf renders (the default scene, else scene 0,
// else every root node). Throws InputError naming the file and the JSON path for invalid
// cameras or lights (e.g. a light index that does not exist, a negative intensity, cone angles
// out of order). Non-fatal problems (ignored `range`, orthographic cameras) are not reported
// here: they depend on what the caller uses.
GltfSceneParts loadGltfSceneParts(const std::string& path,
                                  std::vector<std::string>* warnings = nullptr);

}  // namespace tessera
