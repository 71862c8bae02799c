// Writing a film: multi-layer OpenEXR (float or half) and an sRGB preview PNG.
//
// EXR layout: the beauty is the default layer (channels R, G, B, as production renderers and
// image viewers expect); AOVs are named layers, their channels as render/aov.h names them:
// albedo.R/G/B, normal.X/Y/Z, depth.Z, mask.layer0.., ao.Y, ... Every layer's display window is
// the whole frame and its data window the film's rectangle (Film::dataWindow: the frame, or a
// render region). PNGs hold the film's rectangle only (a region is cropped).
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/render/film.h"

namespace tessera {

// What an image says about the render that made it. Only an interrupted render adds
// attributes, so that a complete render's files stay byte for byte what they always were:
// EXR int attributes (PNG text chunks) "tessera:interrupted" = 1, "tessera:spp_reached" and
// "tessera:spp_requested" (samples per pixel in the image and asked for).
struct ImageAttributes {
  bool interrupted = false;
  int sppReached = 0;
  int sppRequested = 0;
};

// `threads` > 1 compresses the file's blocks on that many threads (OpenEXR's pool); the bytes
// written are the same for any count.
void writeExr(const std::string& path, const Film& film, const std::vector<std::string>& aovs,
              bool half, const ImageAttributes& attributes = {}, int threads = 1);
// Tone mapping: linear radiance times 2^exposure, clamped to [0, 1], sRGB-encoded, 8-bit.
void writePreviewPng(const std::string& path, const Film& film, float exposure = 0.0f,
                     const ImageAttributes& attributes = {});
// Texture level-of-detail debug image: the first-hit MIP level (left half, blue = level 0 to
// red = maxLevel) and anisotropy (right half, blue = 1 to red = maxAnisotropy, log scale)
// side by side, in false colour; pixels without a textured hit are dark grey.
void writeLodPng(const std::string& path, const Film& film, float maxLevel, float maxAnisotropy,
                 const ImageAttributes& attributes = {});
// An 8-bit RGB image (rows top to bottom, RGB interleaved) in the format of path's extension
// (PNG for .png), written atomically.
void writeRgb8Png(const std::string& path, int width, int height,
                  const std::vector<unsigned char>& pixels, const ImageAttributes& attributes = {});
// checkOutputPath (io/atomic_output.h), and the extension names an image format OpenImageIO
// writes.
void checkImageOutputPath(const std::string& path);

}  // namespace tessera
