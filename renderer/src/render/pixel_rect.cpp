// Parsing and checking pixel rectangles (render.region, --region).
#include "tessera/renderer/render/pixel_rect.h"

#include <array>
#include <charconv>

#include "tessera/core/error.h"

namespace tessera {

void checkRegionInFrame(const PixelRect& region, int width, int height, const std::string& source,
                        const std::string& frameSource) {
  if (region.empty()) {
    throw InputError(source + ": the region " + rectText(region) +
                     " is empty (expected x0 < x1 and y0 < y1)");
  }
  if (!PixelRect::frame(width, height).contains(region)) {
    throw InputError(source + ": the region " + rectText(region) + " is not inside the " +
                     std::to_string(width) + " x " + std::to_string(height) + " frame (" +
                     frameSource + "; pixels 0.." + std::to_string(width) + " x 0.." +
                     std::to_string(height) + ", right and bottom edges excluded)");
  }
}

PixelRect parseRegion(const std::string& text, const std::string& source) {
  auto bad = [&](const std::string& why) -> InputError {
    return InputError(source + ": expected x0,y0,x1,y1 (four integer pixel coordinates, " + why +
                      "), got '" + excerptForMessage(text) + "'");
  };
  std::array<int, 4> v{};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) {
      if (p == end || *p != ',') throw bad("separated by commas");
      ++p;
    }
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || next == p) throw bad("each an integer");
    p = next;
  }
  if (p != end) throw bad("no more than four");
  const PixelRect r{v[0], v[1], v[2], v[3]};
  if (r.x0 < 0 || r.y0 < 0) throw bad("x0 and y0 at least 0");
  if (r.empty()) throw bad("x0 < x1 and y0 < y1");
  return r;
}

}  // namespace tessera
