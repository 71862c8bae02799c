// Writing a film: multi-layer OpenEXR (float or half) and an sRGB preview PNG.
//
// EXR layout: the beauty is the default layer (channels R, G, B, as production renderers and
// image viewers expect); AOVs are named layers, their channels as render/aov.h names them:
// albedo.R/G/B, normal.X/Y/Z, depth.Z, mask.layer0.., ao.Y, ...
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/render/film.h"

namespace tessera {

void writeExr(const std::string& path, const Film& film, const std::vector<std::string>& aovs,
              bool half);
// Tone mapping: linear radiance times 2^exposure, clamped to [0, 1], sRGB-encoded, 8-bit.
void writePreviewPng(const std::string& path, const Film& film, float exposure = 0.0f);
// Texture level-of-detail debug image: the first-hit MIP level (left half, blue = level 0 to
// red = maxLevel) and anisotropy (right half, blue = 1 to red = maxAnisotropy, log scale)
// side by side, in false colour; pixels without a textured hit are dark grey.
void writeLodPng(const std::string& path, const Film& film, float maxLevel, float maxAnisotropy);

}  // namespace tessera
