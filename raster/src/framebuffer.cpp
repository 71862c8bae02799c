// The framebuffer's storage (raster/framebuffer.h).
#include "tessera/raster/framebuffer.h"

#include <algorithm>
#include <stdexcept>

namespace tessera::raster {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 0 || height < 0 || width > kMaxViewportSide || height > kMaxViewportSide)
    throw std::invalid_argument("raster::Framebuffer: size outside [0, 32768]");
  const std::size_t n = static_cast<std::size_t>(width) * height;
  invW_.assign(n, 0.0f);
  id_.assign(n, -1);
  color_.assign(n, glm::vec4(0.0f));
}

void Framebuffer::clear() {
  std::fill(invW_.begin(), invW_.end(), 0.0f);
  std::fill(id_.begin(), id_.end(), -1);
  std::fill(color_.begin(), color_.end(), glm::vec4(0.0f));
}

}  // namespace tessera::raster
