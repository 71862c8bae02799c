// The contact sheet of `tessera compare-filters`: one row per image (reference first), each
// with the full render (crop window outlined), a nearest-neighbour zoom of the crop window and
// an error heat map against the reference, labelled with a built-in bitmap font.
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/render/film.h"
#include "tessera/renderer/render/image_metrics.h"

namespace tessera {

struct CropRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// The (width/zoom) x (height/zoom) window of `score` with the largest sum (ties: the first in
// row-major order). zoom >= 1.
CropRect chooseCrop(const Plane& score, int zoom);

struct SheetRow {
  std::string label;
  const Film* film = nullptr;
  const Plane* error = nullptr;  // per-pixel error magnitude; nullptr = no heat map (reference)
};

struct ContactSheet {
  std::string title;
  std::vector<SheetRow> rows;  // every film has the same size
  CropRect crop;
  int zoom = 4;
  float errorScale = 1.0f;  // error mapped to the top of the heat-map colour ramp
};

// Draws the sheet into an sRGB 8-bit RGB raster (row-major, 3 bytes per pixel).
std::vector<unsigned char> drawContactSheet(const ContactSheet& sheet, int& width, int& height);

// Draws and writes it as a PNG (atomically: temporary file, then rename).
void writeContactSheet(const std::string& path, const ContactSheet& sheet);

// Heat-map colour ramp for t in [0, 1] (clamped): black, purple, red, yellow, white.
glm::vec3 heatColor(float t);

}  // namespace tessera
