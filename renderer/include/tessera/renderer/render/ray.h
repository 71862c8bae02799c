// Rays and the intersections the Embree scene reports, as the integrator sees them.
#pragma once

#include <glm/glm.hpp>

#include <limits>

namespace tessera {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // unit length
  float tMax = std::numeric_limits<float>::infinity();
};

// A ray's closest intersection: the scene's shape (and which of its instances, for an
// instanced shape), the triangle, and where on the triangle.
struct RayHit {
  float t = 0.0f;
  int shape = -1;
  int triangle = -1;           // index into scene.shapes[shape].mesh.triangles
  float b1 = 0.0f, b2 = 0.0f;  // barycentrics of vertices 1 and 2 (of the mesh's own order)
  int instance = -1;           // index into scene.shapes[shape].instances, or -1
};

}  // namespace tessera
