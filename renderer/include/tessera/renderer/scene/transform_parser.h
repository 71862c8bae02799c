// The `transform` object of shapes: a 4x4 `matrix` (row-major), or position / look_at /
// rotation_deg / scale composed as T * R * S.
#pragma once

#include <glm/glm.hpp>

#include "tessera/renderer/scene/json_reader.h"

namespace tessera {

glm::mat4 parseTransform(JsonObject& transform);

}  // namespace tessera
