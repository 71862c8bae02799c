#include "tessera/renderer/io/image_output.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <memory>

#include "exr_output_stream.h"
#include "output_file.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/texturing/color_space.h"
#include "tessera/texturing/image_io.h"

namespace tessera {

namespace {

// One EXR channel as a view into the film: pixel i at data[i * stride].
struct Plane {
  std::string name;
  const float* data;
  std::size_t stride;  // in floats: 1 for an AOV plane, 3 for a beauty channel
};

// The EXR channels of the requested layers, in the order requested (each AOV's channels in
// table order); names the parser did not accept are not asked for.
std::vector<Plane> planesOf(const Film& film, const std::vector<std::string>& aovs) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  std::vector<Plane> planes;
  for (const auto& name : aovs) {
    if (name == kBeautyName) {
      for (int c = 0; c < 3; ++c)
        planes.push_back({std::string(1, "RGB"[c]), &film.beauty.data()->x + c, 3});
    } else if (const AovInfo* aov = findAov(name)) {
      for (int c = 0; c < aov->floats; ++c)
        planes.push_back({exrChannel(*aov, c), film.plane(aov->id, c).data(), 1});
    }
  }
  return planes;
}

void addAttributes(Imf::Header& header, const ImageAttributes& a) {
  if (!a.interrupted) return;
  header.insert("tessera:interrupted", Imf::IntAttribute(1));
  header.insert("tessera:spp_reached", Imf::IntAttribute(a.sppReached));
  header.insert("tessera:spp_requested", Imf::IntAttribute(a.sppRequested));
}

// The film's rectangle as an EXR box (inclusive corners) in frame coordinates.
Imath::Box2i exrBox(const PixelRect& r) {
  return Imath::Box2i(Imath::V2i(r.x0, r.y0), Imath::V2i(r.x1 - 1, r.y1 - 1));
}

void writeExrFile(OutputFile& out, const std::string& name, const Film& film,
                  const std::vector<Plane>& planes, bool half, const ImageAttributes& attributes) {
  // Display window = the whole frame, data window = the pixels the film holds (a render
  // region's, or the frame again): viewers place a region where it lies in the frame.
  const Imath::Box2i dataWindow = exrBox(film.dataWindow);
  Imf::Header header(exrBox(PixelRect::frame(film.frameWidth, film.frameHeight)), dataWindow);
  header.compression() = Imf::ZIP_COMPRESSION;
  addAttributes(header, attributes);
  const Imf::PixelType type = half ? Imf::HALF : Imf::FLOAT;
  std::vector<std::vector<Imath::half>> halves;
  halves.reserve(planes.size());
  Imf::FrameBuffer fb;
  for (const auto& p : planes) header.channels().insert(p.name, Imf::Channel(type));
  const std::size_t n = film.beauty.size();
  for (const auto& p : planes) {
    if (half) {
      std::vector<Imath::half>& h = halves.emplace_back(n);
      for (std::size_t i = 0; i < n; ++i) h[i] = Imath::half(p.data[i * p.stride]);
      // Slice::Make: the buffer's first element is the data window's top-left pixel.
      fb.insert(p.name, Imf::Slice::Make(Imf::HALF, h.data(), dataWindow, sizeof(Imath::half),
                                         sizeof(Imath::half) * film.width));
    } else {
      const std::size_t xStride = sizeof(float) * p.stride;
      fb.insert(p.name,
                Imf::Slice::Make(Imf::FLOAT, p.data, dataWindow, xStride, xStride * film.width));
    }
  }
  ExrOutputStream stream(out, name);
  Imf::OutputFile file(stream, header);
  file.setFrameBuffer(fb);
  file.writePixels(film.height);
}

// A blue -> cyan -> green -> yellow -> red ramp for t in [0, 1].
glm::vec3 falseColour(float t) {
  static const glm::vec3 stops[5] = {{0.1f, 0.2f, 0.9f},
                                     {0.1f, 0.8f, 0.9f},
                                     {0.2f, 0.85f, 0.2f},
                                     {0.95f, 0.85f, 0.1f},
                                     {0.9f, 0.15f, 0.1f}};
  const float x = std::clamp(t, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(x), 3);
  return glm::mix(stops[i], stops[i + 1], x - static_cast<float>(i));
}

// The image encoded in memory in the format of `path`'s extension, so that the file itself is
// written by writeFileAtomically (with the OS's reason for a failure).
std::vector<unsigned char> encodeImage(const std::string& path, const tex::ImageLayout& layout,
                                       const unsigned char* pixels) {
  std::vector<unsigned char> bytes;
  std::string error;
  switch (tex::encodeImage(path, layout, pixels, bytes, error)) {
    case tex::EncodeResult::Ok:
      break;
    case tex::EncodeResult::NoWriter:
      throw InputError(excerptForMessage(path) + ": no image writer for this file type");
    case tex::EncodeResult::NoMemoryWriter:
      throw InputError(excerptForMessage(path) + ": this image type cannot be written here");
    case tex::EncodeResult::Failed:
      throw InputError(excerptForMessage(path) + ": cannot encode image: " + error);
  }
  return bytes;
}

}  // namespace

void writeRgb8Png(const std::string& path, int width, int height,
                  const std::vector<unsigned char>& pixels, const ImageAttributes& attributes) {
  tex::ImageLayout layout{width, height, 3, tex::PixelFormat::Uint8, {}, {}};
  if (attributes.interrupted) {  // PNG text chunks
    layout.attributes.push_back({"tessera:interrupted", std::string("1")});
    layout.attributes.push_back({"tessera:spp_reached", std::to_string(attributes.sppReached)});
    layout.attributes.push_back({"tessera:spp_requested", std::to_string(attributes.sppRequested)});
  }
  const std::vector<unsigned char> bytes = encodeImage(path, layout, pixels.data());
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void checkImageOutputPath(const std::string& path) {
  checkOutputPath(path);
  if (!tex::hasImageWriter(path))
    throw InputError(excerptForMessage(path) + ": no image writer for this file type");
}

void writeLodPng(const std::string& path, const Film& film, float maxLevel, float maxAnisotropy,
                 const ImageAttributes& attributes) {
  const int w = film.width, h = film.height;
  const std::span<const float> mipLevel = film.plane(Aov::MipLevel);
  const std::span<const float> anisotropy = film.plane(Aov::Anisotropy);
  std::vector<unsigned char> pixels(static_cast<std::size_t>(2 * w) * h * 3);
  auto put = [&](int x, int y, const glm::vec3& c) {
    for (int k = 0; k < 3; ++k)
      pixels[(static_cast<std::size_t>(y) * 2 * w + x) * 3 + k] =
          static_cast<unsigned char>(std::lround(255.0f * std::clamp(c[k], 0.0f, 1.0f)));
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = film.index(x, y);
      const bool textured = anisotropy[i] > 0.0f;
      const glm::vec3 grey(0.15f);
      put(x, y, textured ? falseColour(mipLevel[i] / std::max(maxLevel, 1e-3f)) : grey);
      const float a =
          std::log(std::max(anisotropy[i], 1.0f)) / std::log(std::max(maxAnisotropy, 1.001f));
      put(w + x, y, textured ? falseColour(a) : grey);
    }
  }
  writeRgb8Png(path, 2 * w, h, pixels, attributes);
}

void writeExr(const std::string& path, const Film& film, const std::vector<std::string>& aovs,
              bool half, const ImageAttributes& attributes, int threads) {
  const std::vector<Plane> planes = planesOf(film, aovs);
  Imf::setGlobalThreadCount(threads > 1 ? threads : 0);
  writeAtomically(path, [&](const std::string& temp) {
    OutputFile out(temp, path);
    try {
      writeExrFile(out, temp, film, planes, half, attributes);
    } catch (const InputError&) {
      throw;  // the OS's reason, from OutputFile
    } catch (const std::exception& e) {
      throw InputError(excerptForMessage(path) + ": cannot write EXR: " + e.what());
    }
    out.close();
  });
}

void writePreviewPng(const std::string& path, const Film& film, float exposure,
                     const ImageAttributes& attributes) {
  const float scale = std::exp2(exposure);
  std::vector<unsigned char> pixels(film.beauty.size() * 3);
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      pixels[i * 3 + c] = static_cast<unsigned char>(
          std::lround(255.0f * tex::linearToSrgb(film.beauty[i][c] * scale)));
    }
  }
  writeRgb8Png(path, film.width, film.height, pixels, attributes);
}

}  // namespace tessera
