// A rectangle of image pixels: [x0, x1) x [y0, y1) in the full frame's pixel coordinates, origin
// at the top-left pixel, x right, y down (the convention of `render.region`, `--region` and an
// EXR's data window). The render loop renders a rectangle of the frame (the whole frame unless
// a region is set), the film stores one, and the EXR writer maps it onto the data window.
//
// Thread-safety: a plain value. Allocation: none.
// Degenerate inputs: a rectangle with x1 <= x0 or y1 <= y0 is empty (0 pixels, width() or
// height() 0, never negative); parseRegion and checkRegionInFrame refuse empty ones.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

namespace tessera {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  static PixelRect frame(int width, int height) { return {0, 0, width, height}; }
  int width() const { return std::max(x1 - x0, 0); }
  int height() const { return std::max(y1 - y0, 0); }
  bool empty() const { return width() == 0 || height() == 0; }
  std::uint64_t pixelCount() const {
    return static_cast<std::uint64_t>(width()) * static_cast<std::uint64_t>(height());
  }
  // Whether `inner` lies inside this rectangle (an empty one lies nowhere).
  bool contains(const PixelRect& inner) const {
    return !inner.empty() && inner.x0 >= x0 && inner.y0 >= y0 && inner.x1 <= x1 && inner.y1 <= y1;
  }
  bool operator==(const PixelRect&) const = default;
};

// "x0,y0,x1,y1" for messages.
inline std::string rectText(const PixelRect& r) {
  return std::to_string(r.x0) + "," + std::to_string(r.y0) + "," + std::to_string(r.x1) + "," +
         std::to_string(r.y1);
}

// Throws InputError("<source>: ...") unless `region` is non-empty and inside a frame of
// width x height pixels. `source` names where the region came from ("scene.json: render.region",
// "--region"); `frameSource` where the frame size did ("camera.resolution", "--resolution").
void checkRegionInFrame(const PixelRect& region, int width, int height, const std::string& source,
                        const std::string& frameSource);

// "x0,y0,x1,y1" (four integers separated by commas, as the command line takes it) -> a
// non-empty rectangle with 0 <= x0 < x1 and 0 <= y0 < y1; InputError naming `source` otherwise.
// Whether it fits the frame is checked separately (checkRegionInFrame), once the resolution is
// final.
PixelRect parseRegion(const std::string& text, const std::string& source);

}  // namespace tessera
