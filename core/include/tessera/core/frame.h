// An orthonormal frame around a unit vector, for shading (z = the normal) and for sampling
// directions about an axis (a light's cone). Plain data, pure functions, thread-safe.
#pragma once

#include <glm/glm.hpp>

namespace tessera {

struct Frame {
  glm::vec3 t, b, n;
  // Duff et al. 2017, "Building an Orthonormal Basis, Revisited" (JCGT 6(1)), listing 3: the
  // branchless construction, continuous everywhere but at n.z = -0 / +0.
  static Frame fromNormal(const glm::vec3& n) {
    const float sign = n.z >= 0.0f ? 1.0f : -1.0f;
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return {glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
            glm::vec3(b, sign + n.y * n.y * a, -n.y), n};
  }
  glm::vec3 toLocal(const glm::vec3& v) const {
    return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)};
  }
  glm::vec3 toWorld(const glm::vec3& v) const { return v.x * t + v.y * b + v.z * n; }
};

}  // namespace tessera
