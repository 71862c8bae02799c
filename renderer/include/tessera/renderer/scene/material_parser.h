// JSON -> Material (docs/scene-format.md, "materials"). Texture names are checked against the
// declared textures; errors name the JSON path.
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/material.h"

namespace tessera {

struct SceneTextureSets;  // renderer/src/scene/scene_texture_sets.h

// `textureSets`: the scanned sets the "texture_set" keys name (null: the key is unknown).
Material parseMaterial(const std::string& name, JsonObject object,
                       const std::vector<std::string>& textureNames, const std::string& fileName,
                       const SceneTextureSets* textureSets = nullptr);

}  // namespace tessera
