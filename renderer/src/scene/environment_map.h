// The environment map of an "environment" light as the scene keeps it (scene_textures.cpp).
#pragma once

#include <memory>
#include <string>

#include "tessera/texturing/texture.h"

namespace tessera {

// `map` with its negative colour texels clamped to 0 (a one-line warning on stderr names
// `file` and how many there were); `map` itself when it has none.
std::shared_ptr<const tex::Texture> withoutNegativeRadiance(std::shared_ptr<const tex::Texture> map,
                                                            const std::string& file);

}  // namespace tessera
