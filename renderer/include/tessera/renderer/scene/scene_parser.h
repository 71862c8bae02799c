// JSON (format v1) -> SceneDesc. Every error is an InputError naming the file and the JSON path.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

SceneDesc parseSceneFile(const std::string& path);
// `fileName` is used in messages, `baseDir` resolves relative paths.
SceneDesc parseScene(const nlohmann::json& root, const std::string& fileName,
                     const std::string& baseDir);

}  // namespace tessera
