// A material's reference to a scene texture: the name the scene file gives, and the index into
// Scene::textures the scene builder resolves it to.
#pragma once

#include <string>

namespace tessera {

struct TextureRef {
  std::string name;  // empty = none
  int index = -1;    // resolved by the scene builder
  bool present() const { return !name.empty(); }
};

}  // namespace tessera
