// Embedding the Tessera texturing library: only the public headers, found through
// find_package(tessera_texturing). Builds a small texture (or loads one given on the command
// line), then filters one anisotropic footprint with every filter.
#include <tessera/texturing/texture.h>
#include <tessera/texturing/weight_map.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

namespace tex = tessera::tex;

int main(int argc, char** argv) {
  try {
    std::shared_ptr<const tex::Texture> texture;
    tex::TextureDesc desc;
    if (argc > 1) {
      desc.colorSpace = tex::ColorSpace::Srgb;
      texture = tex::loadTexture(argv[1], desc);
    } else {
      // A 97x61 checkerboard (deliberately not a power of two).
      const int w = 97, h = 61;
      std::vector<float> pixels(static_cast<std::size_t>(w) * h * 3);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c)
            pixels[(static_cast<std::size_t>(y) * w + x) * 3 + c] =
                ((x / 4 + y / 4) % 2) ? 1.0f : 0.1f;
      texture = tex::Texture::fromPixels(w, h, 3, pixels.data(), desc);
    }
    std::printf("texture %dx%d, %d channels, %d MIP levels, %zu bytes\n", texture->width(),
                texture->height(), texture->channels(), texture->levelCount(),
                texture->memoryBytes());
    // A footprint squeezed 8:1 along a diagonal, as a renderer derives from ray differentials.
    tex::Footprint fp{0.37f, 0.61f, 0.08f, 0.08f, -0.01f, 0.01f};
    for (const tex::FilterModeInfo& mode : tex::allFilterModes()) {
      tex::FilterOptions options;
      options.mode = mode.mode;
      tex::prepareFilter(options);
      const tex::Rgba c = tex::sample(*texture, fp, options);
      if (!std::isfinite(c.r) || !std::isfinite(c.a)) return 1;
      std::printf("%-22s %.5f %.5f %.5f %.5f\n", mode.name, c.r, c.g, c.b, c.a);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: %s\n", e.what());
    return 1;
  }
}
