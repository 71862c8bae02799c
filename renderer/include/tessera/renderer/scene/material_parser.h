// JSON -> Material (docs/scene-format.md, "materials"). Texture names are checked against the
// declared textures; errors name the JSON path.
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/material.h"

namespace tessera {

Material parseMaterial(const std::string& name, JsonObject object,
                       const std::vector<std::string>& textureNames, const std::string& fileName);

}  // namespace tessera
