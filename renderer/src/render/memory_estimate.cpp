// Per-pixel memory of a render (film and output buffers), checked before the scene is built.
#include "tessera/renderer/render/memory_estimate.h"

#include <algorithm>

#include "tessera/core/memory_budget.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/render_job.h"

namespace tessera {

namespace {

std::uint64_t pixelCount(int width, int height) {
  return multiplyBytes(static_cast<std::uint64_t>(std::max(width, 0)),
                       static_cast<std::uint64_t>(std::max(height, 0)));
}

// The EXR channels the layers write (names the parser did not accept write none).
int exrChannels(const std::vector<std::string>& layers) {
  int channels = 0;
  for (const std::string& name : layers) {
    if (name == kBeautyName) {
      channels += 3;
    } else if (const AovInfo* aov = findAov(name)) {
      channels += aov->floats;
    }
  }
  return channels;
}

}  // namespace

std::uint64_t filmBytes(int width, int height) {
  constexpr std::uint64_t kBytesPerPixel = 3 * sizeof(float) + kAovFloats * sizeof(float);
  return multiplyBytes(pixelCount(width, height), kBytesPerPixel);
}

std::uint64_t outputImageBytes(int width, int height, const OutputImages& outputs) {
  const std::uint64_t pixels = pixelCount(width, height);
  std::uint64_t largest = 0;
  // A float EXR is written straight from the film; a half one from converted channel copies.
  if (outputs.half) largest = multiplyBytes(pixels, 2 * exrChannels(outputs.exrLayers));
  if (outputs.previewPng) largest = std::max(largest, multiplyBytes(pixels, 3));
  if (outputs.lodPng) largest = std::max(largest, multiplyBytes(pixels, 6));  // two halves, RGB
  return largest;
}

void requireRenderMemory(const SceneDesc& desc, const OutputImages& outputs,
                         const std::string& resolutionSource) {
  const PixelRect rect = renderedRect(desc.camera, desc.render);  // only these are stored
  const int w = rect.width(), h = rect.height();
  const std::uint64_t bytes =
      addBytes(filmMemoryBytes(w, h, desc.render.spp), outputImageBytes(w, h, outputs));
  std::string written;
  if (!outputs.exrLayers.empty()) {
    const std::size_t n = outputs.exrLayers.size();
    written += std::to_string(n) + (n == 1 ? " EXR layer" : " EXR layers");
  }
  if (outputs.previewPng) written += std::string(written.empty() ? "" : ", ") + "a PNG";
  if (outputs.lodPng) written += std::string(written.empty() ? "" : ", ") + "a level-of-detail PNG";
  requireMemory(bytes, desc.fileName + ": " + resolutionSource + ": rendering " +
                           std::to_string(w) + " x " + std::to_string(h) +
                           " pixels (a film of the beauty and " + std::to_string(kAovs.size()) +
                           " AOVs" + (written.empty() ? "" : "; " + written + " written") + ")");
}

}  // namespace tessera
