// Clamping an environment map's negative texels at load (environment_map.h).
#include "environment_map.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "tessera/core/error.h"

namespace tessera {

// An environment map whose negative colour texels (HDR files may hold some, e.g. from
// ringing of a resampling filter) are clamped to 0, with a one-line warning: negative radiance
// has no meaning and would subtract light. The texture is rebuilt from the clamped level 0 only
// when there are such texels, so every other map is used exactly as loaded.
std::shared_ptr<const tex::Texture> withoutNegativeRadiance(std::shared_ptr<const tex::Texture> map,
                                                            const std::string& file) {
  const tex::MipLevel& base = map->level(0);
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < base.texels.size(); i += 4)
    clamped += base.texels[i] < 0.0f || base.texels[i + 1] < 0.0f || base.texels[i + 2] < 0.0f;
  if (clamped == 0) return map;
  std::fprintf(stderr, "warning: %s: %zu environment texels with negative values clamped to 0\n",
               excerptForMessage(file).c_str(), clamped);
  std::vector<float> texels = base.texels;
  for (std::size_t i = 0; i < texels.size(); ++i) {
    if (i % 4 != 3) texels[i] = std::max(texels[i], 0.0f);
  }
  tex::TextureDesc desc = map->desc();
  desc.colorSpace = tex::ColorSpace::Linear;  // level 0 holds linear values already
  return tex::Texture::fromPixels(base.width, base.height, 4, texels.data(), desc);
}

}  // namespace tessera
