// The parallax height fields of a scene's materials (scene/material.h, "parallax"), built by the
// scene builder once per (texture, channel, upsample) and shared by every material reading it.
// Not thread-safe (the builder is single-threaded). Allocates the fields; requireMemory first.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "tessera/renderer/scene/scene.h"

namespace tessera::scene_detail {

class ParallaxHeights {
 public:
  // Sets m's material-level field and, for a layered parallax, each layer's field (its own,
  // else the material's). The layers' fields must share one grid (the blend is traced texel by
  // texel of it); otherwise InputError "<fileName>: <layer's JSON path>.parallax: ...".
  void resolve(const Scene& scene, Material& m, const std::string& fileName);

 private:
  std::shared_ptr<const tex::HeightField> field(const Scene& scene, const TextureRef& texture,
                                                int channel, int upsample);

  std::map<std::pair<int, int>, std::shared_ptr<const tex::HeightField>> fields_;
};

}  // namespace tessera::scene_detail
