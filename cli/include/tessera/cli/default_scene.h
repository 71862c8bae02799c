#pragma once

namespace tessera {
// The scene `tessera render` renders when no scene file is given (compiled into the binary).
extern const char* const kDefaultSceneJson;
}  // namespace tessera
