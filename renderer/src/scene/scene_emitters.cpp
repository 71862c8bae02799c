// Scene-wide tables derived from the shapes and materials: the area emitters (every emissive
// triangle of positive area) and the triangle counts statistics report.
#include <stdexcept>

#include "tessera/renderer/scene/scene.h"

namespace tessera {

void assignEmitters(Scene& scene) {
  scene.emitters.clear();
  for (std::size_t s = 0; s < scene.shapes.size(); ++s) {
    Shape& shape = scene.shapes[s];
    shape.triangleEmitter.clear();
    shape.emitterOffset = -1;
    for (std::size_t t = 0; t < shape.mesh.triangles.size(); ++t) {
      const Material& m = scene.materials[shape.triangleMaterial[t]];
      if (!m.isEmissive()) continue;
      if (!shape.instances.empty()) {
        throw std::logic_error(shape.jsonPath + ": an instanced shape cannot be emissive");
      }
      const glm::uvec3 tri = shape.mesh.triangles[t];
      AreaEmitter e;
      e.shape = static_cast<int>(s);
      e.triangle = static_cast<int>(t);
      e.p0 = shape.mesh.positions[tri.x];
      e.e1 = shape.mesh.positions[tri.y] - e.p0;
      e.e2 = shape.mesh.positions[tri.z] - e.p0;
      const glm::vec3 c = glm::cross(e.e1, e.e2);
      e.area = 0.5f * glm::length(c);
      if (e.area <= 0.0f) continue;
      e.normal = glm::normalize(c);
      e.emission = m.emission;
      if (shape.triangleEmitter.empty()) {
        shape.triangleEmitter.assign(shape.mesh.triangles.size(), -1);
        shape.emitterOffset = static_cast<int>(scene.emitters.size());
      }
      shape.triangleEmitter[t] = static_cast<int>(scene.emitters.size());
      scene.emitters.push_back(e);
    }
  }
}

SceneTriangleCounts countTriangles(const Scene& scene) {
  SceneTriangleCounts c;
  for (const Shape& shape : scene.shapes) {
    const std::size_t n = shape.mesh.triangles.size();
    c.unique += n;
    c.instances += shape.instances.size();
    c.instanced += n * shape.instances.size();
    c.rendered += shape.instances.empty() ? n : n * shape.instances.size();
  }
  return c;
}

}  // namespace tessera
