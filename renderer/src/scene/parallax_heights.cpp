// The parallax height fields of a scene's materials (parallax_heights.h).
#include "parallax_heights.h"

#include <cstdint>

#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/renderer/scene/json_reader.h"

namespace tessera::scene_detail {

std::shared_ptr<const tex::HeightField> ParallaxHeights::field(const Scene& scene,
                                                               const TextureRef& texture,
                                                               int channel, int upsample) {
  auto& field = fields_[{texture.index, channel * 64 + upsample}];
  if (!field) {
    const tex::Texture& image = *scene.textures[texture.index].image;
    // Level 0 as RGBA floats while building (16 bytes a texel), then the upsampled level 0
    // and its pyramid (about 4/3 floats a fine texel, twice while it is being built).
    const std::uint64_t texels = static_cast<std::uint64_t>(image.width()) * image.height();
    const std::uint64_t fine = texels * static_cast<std::uint64_t>(upsample * upsample);
    requireMemory(texels * 20 + fine * 12,
                  "the parallax height field of texture '" + texture.name + "'");
    field = std::make_shared<const tex::HeightField>(
        tex::HeightField::fromTexture(image, channel, upsample));
  }
  return field;
}

void ParallaxHeights::resolve(const Scene& scene, Material& m, const std::string& fileName) {
  if (m.parallax.texture.index >= 0)
    m.parallax.field = field(scene, m.parallax.texture, m.parallax.channel, m.parallax.upsample);
  if (!m.parallax.layered) return;
  const tex::HeightField* first = nullptr;
  for (std::size_t i = 0; i < m.layers.size(); ++i) {
    SurfaceInputs::ParallaxHeight& h = m.layers[i].parallaxHeight;
    h.field = h.texture.index >= 0 ? field(scene, h.texture, h.channel, m.parallax.upsample)
                                   : m.parallax.field;
    if (!h.field) continue;
    if (!first) first = h.field.get();
    if (h.field->width() != first->width() || h.field->height() != first->height() ||
        h.field->wrapU() != first->wrapU() || h.field->wrapV() != first->wrapV()) {
      throw InputError(fileName + ": " +
                       pathForMessage(m.jsonPath + ".layers[" + std::to_string(i) + "].parallax") +
                       ": every parallax height of a layered material must have the same size "
                       "and wrap modes as the first (" +
                       std::to_string(first->width()) + " x " + std::to_string(first->height()) +
                       ")");
    }
  }
}

}  // namespace tessera::scene_detail
