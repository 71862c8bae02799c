// The film: per-pixel means of the beauty and the AOVs (render/aov.h), stored as planar float
// images: the beauty as RGB, each AOV channel as one plane of width x height floats. A film holds
// a rectangle of the frame (dataWindow: the whole frame, or a render region): pixel (0, 0) of
// its planes is frame pixel (dataWindow.x0, dataWindow.y0).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/pixel_rect.h"
#include "tessera/texturing/texel_memory.h"

namespace tessera {

// The allocator of the film's planes and a render's pixel sums (tens to hundreds of megabytes):
// from kFilmHugeFrom bytes a block of its own, aligned to 2 MiB and on huge pages
// (tex::allocatePageBlock), so that zeroing them takes a few page faults, not one per 4 KiB
// (about a thousand for a 256^2 film; in virtual machines a large share of a short render's
// time). Elements are value-initialised as by std::allocator.
inline constexpr std::size_t kFilmHugeFrom = std::size_t(512) << 10;

template <class T>
using FilmAllocator = tex::PageBlockAllocator<T, kFilmHugeFrom>;

template <class T>
using FilmPlanes = std::vector<T, FilmAllocator<T>>;

struct Film {
  int width = 0, height = 0;  // of the planes: dataWindow's size
  FilmPlanes<glm::vec3> beauty;
  FilmPlanes<float> aovs;  // kAovFloats planes in table order (AovInfo::offset + channel)
  // The pixels held, in frame coordinates, and the frame's size (an EXR's data window and
  // display window).
  PixelRect dataWindow;
  int frameWidth = 0, frameHeight = 0;

  Film() = default;
  // The whole frame of w x h pixels.
  Film(int w, int h) : Film(PixelRect::frame(w, h), w, h) {}
  // The rectangle `window` of a frame of frameW x frameH pixels.
  Film(const PixelRect& window, int frameW, int frameH)
      : width(window.width()),
        height(window.height()),
        dataWindow(window),
        frameWidth(frameW),
        frameHeight(frameH) {
    beauty.resize(static_cast<std::size_t>(width) * height);
    aovs.resize(static_cast<std::size_t>(kAovFloats) * beauty.size());
  }
  // Whether the film holds less than the whole frame.
  bool cropped() const { return dataWindow != PixelRect::frame(frameWidth, frameHeight); }
  // Index into the planes of pixel (x, y) of the film (not of the frame).
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }

  // One channel of an AOV (channel 0 of a one-float AOV; layer k of the masks).
  std::span<float> plane(Aov aov, int channel = 0) {
    return {aovs.data() + planeStart(aov, channel), beauty.size()};
  }
  std::span<const float> plane(Aov aov, int channel = 0) const {
    return {aovs.data() + planeStart(aov, channel), beauty.size()};
  }
  // A three-float AOV (albedo, normal) at pixel i.
  glm::vec3 vec3(Aov aov, std::size_t i) const {
    return {plane(aov, 0)[i], plane(aov, 1)[i], plane(aov, 2)[i]};
  }
  void setVec3(Aov aov, std::size_t i, const glm::vec3& v) {
    for (int c = 0; c < 3; ++c) plane(aov, c)[i] = v[c];
  }

 private:
  std::size_t planeStart(Aov aov, int channel) const {
    return static_cast<std::size_t>(aovInfo(aov).offset + channel) * beauty.size();
  }
};

}  // namespace tessera
