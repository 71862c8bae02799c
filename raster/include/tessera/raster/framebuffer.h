// A framebuffer for the rasterizer: a depth buffer of 1/w (larger = nearer; 1/w is linear in
// screen space, so the test needs no division), the caller's id of the nearest surface, and an
// RGBA colour per pixel.
//
// Thread-safety: not synchronised; one writer at a time. Allocation: the constructor only
// (width * height * 24 bytes). Degenerate input: sizes outside [0, kMaxViewportSide] throw
// std::invalid_argument.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

#include "tessera/raster/raster_types.h"

namespace tessera::raster {

class Framebuffer {
 public:
  Framebuffer(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  Viewport viewport() const { return {width_, height_}; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  // Keeps the fragment when it is nearer than what the pixel holds (strictly: of two surfaces
  // at the same depth the first drawn stays), recording its id; returns whether it was kept.
  bool depthTest(int x, int y, double invW, int id) {
    const std::size_t i = index(x, y);
    const float d = static_cast<float>(invW);
    if (!(d > invW_[i])) return false;
    invW_[i] = d;
    id_[i] = id;
    return true;
  }
  float invW(std::size_t i) const { return invW_[i]; }  // 0: nothing drawn
  int id(std::size_t i) const { return id_[i]; }        // -1: nothing drawn
  glm::vec4& color(std::size_t i) { return color_[i]; }
  const glm::vec4& color(std::size_t i) const { return color_[i]; }
  // Back to empty: depth 0, id -1, colour transparent black.
  void clear();

 private:
  int width_, height_;
  std::vector<float> invW_;
  std::vector<int> id_;
  std::vector<glm::vec4> color_;
};

}  // namespace tessera::raster
