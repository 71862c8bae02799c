// The checks of scene_limits.h.
#include "tessera/renderer/scene/scene_limits.h"

#include <cmath>
#include <cstdio>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

std::string boundText(double bound) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", bound);
  std::string s = buffer;
  const auto e = s.find("e+");
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 2);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return s.substr(0, e) + "e" + exponent;
}

void requireWithin(JsonObject& o, const std::string& key, const glm::vec3& v, double bound) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(static_cast<double>(v[i])) > bound)
      o.fail(key, "components must be within +-" + boundText(bound));
  }
}

void requireWithin(JsonObject& o, const std::string& key, double v, double bound) {
  if (std::abs(v) > bound) o.fail(key, "must be within +-" + boundText(bound));
}

std::string requireFileName(JsonObject& o, const std::string& key) {
  const std::string name = o.requireString(key);
  if (name.size() > kMaxPathBytes) {
    o.fail(key, "file name '" + excerptForMessage(name) + "' is longer than " +
                    std::to_string(kMaxPathBytes) + " bytes");
  }
  if (name.find('\0') != std::string::npos)
    o.fail(key, "file name '" + excerptForMessage(name) + "' contains a NUL character");
  if (name.empty()) o.fail(key, "file name is empty");
  return name;
}

std::string cameraProblem(const CameraDesc& c) {
  const auto within = [](const glm::vec3& v) {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(v[i]) <= kMaxCameraCoordinate)) return false;  // NaN fails too
    return true;
  };
  const std::string bound = "within +-" + boundText(kMaxCameraCoordinate);
  if (!within(c.position)) return "its position is not " + bound;
  if (!within(c.lookAt)) return "its look_at point is not " + bound;
  if (!(c.fovYDegrees > 0.0f && c.fovYDegrees < 180.0f))
    return "its vertical field of view is not in (0, 180) degrees";
  // The camera's own basis (render/camera.cpp), which must be finite.
  const glm::vec3 forward = glm::normalize(c.lookAt - c.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  const auto finite = [](const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(forward) || !finite(right))
    return "its view direction is zero or parallel to its up vector";
  return {};
}

}  // namespace tessera
