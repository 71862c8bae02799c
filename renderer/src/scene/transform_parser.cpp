#include "tessera/renderer/scene/transform_parser.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "tessera/renderer/scene/scene_limits.h"

namespace tessera {

namespace {

// Rotation taking the object's +Y axis (the normal of quads and disks) towards `direction`.
glm::mat4 aimYAxis(const glm::vec3& direction) {
  const glm::vec3 y = glm::normalize(direction);
  const glm::vec3 hint = std::abs(y.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 x = glm::normalize(glm::cross(y, hint));
  const glm::vec3 z = glm::cross(x, y);
  glm::mat4 r(1.0f);
  r[0] = glm::vec4(x, 0.0f);
  r[1] = glm::vec4(y, 0.0f);
  r[2] = glm::vec4(z, 0.0f);
  return r;
}

glm::mat4 eulerDegrees(const glm::vec3& deg) {
  // X is applied first, then Y, then Z: R = Rz * Ry * Rx.
  glm::mat4 r(1.0f);
  r = glm::rotate(r, glm::radians(deg.z), glm::vec3(0, 0, 1));
  r = glm::rotate(r, glm::radians(deg.y), glm::vec3(0, 1, 0));
  r = glm::rotate(r, glm::radians(deg.x), glm::vec3(1, 0, 0));
  return r;
}

}  // namespace

glm::mat4 parseTransform(JsonObject& t) {
  if (t.has("matrix")) {
    for (const char* other : {"position", "look_at", "rotation_deg", "scale"}) {
      if (t.has(other)) t.fail(other, "cannot be combined with 'matrix'");
    }
    const auto m = t.getNumbers("matrix", 16);
    for (const double entry : m) {
      if (std::abs(entry) > kMaxTransformScale)
        t.fail("matrix", "entries must be within +-" + boundText(kMaxTransformScale));
    }
    glm::mat4 out;
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) out[col][row] = static_cast<float>(m[row * 4 + col]);
    }
    if (std::abs(glm::determinant(out)) < 1e-12f) t.fail("matrix", "matrix is singular");
    t.finish();
    return out;
  }
  const glm::vec3 position = t.getVec3("position", glm::vec3(0.0f));
  requireWithin(t, "position", position, kMaxSceneCoordinate);
  glm::mat4 rotation(1.0f);
  if (t.has("look_at")) {
    if (t.has("rotation_deg")) t.fail("look_at", "cannot be combined with 'rotation_deg'");
    const glm::vec3 target = t.requireVec3("look_at");
    requireWithin(t, "look_at", target, kMaxSceneCoordinate);
    if (glm::length(target - position) < 1e-8f) t.fail("look_at", "equals 'position'");
    rotation = aimYAxis(target - position);
  } else {
    rotation = eulerDegrees(t.getVec3("rotation_deg", glm::vec3(0.0f)));
  }
  const glm::vec3 scale = t.getVec3("scale", glm::vec3(1.0f));
  if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
    t.fail("scale", "scale must be non-zero");
  requireWithin(t, "scale", scale, kMaxTransformScale);
  t.finish();
  return glm::translate(glm::mat4(1.0f), position) * rotation * glm::scale(glm::mat4(1.0f), scale);
}

}  // namespace tessera
