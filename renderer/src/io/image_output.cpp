#include "tessera/renderer/io/image_output.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <memory>

#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/texturing/color_space.h"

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

void writeExrFile(const std::string& path, const Film& film, const std::vector<Plane>& planes,
                  bool half) {
  Imf::Header header(film.width, film.height);
  header.compression() = Imf::ZIP_COMPRESSION;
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
      fb.insert(p.name, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(h.data()),
                                   sizeof(Imath::half), sizeof(Imath::half) * film.width));
    } else {
      const std::size_t xStride = sizeof(float) * p.stride;
      fb.insert(p.name,
                Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(p.data)),
                           xStride, xStride * film.width));
    }
  }
  Imf::OutputFile file(path.c_str(), header);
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

void writeRgb8Png(const std::string& path, int width, int height,
                  const std::vector<unsigned char>& pixels) {
  writeAtomically(path, [&](const std::string& temp) {
    auto out = OIIO::ImageOutput::create(temp);
    const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    if (!out || !out->open(temp, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
        !out->close()) {
      throw InputError(path + ": cannot write PNG: " + (out ? out->geterror() : OIIO::geterror()));
    }
  });
}

}  // namespace

void writeLodPng(const std::string& path, const Film& film, float maxLevel, float maxAnisotropy) {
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
  writeRgb8Png(path, 2 * w, h, pixels);
}

void writeExr(const std::string& path, const Film& film, const std::vector<std::string>& aovs,
              bool half) {
  const std::vector<Plane> planes = planesOf(film, aovs);
  writeAtomically(path, [&](const std::string& temp) {
    try {
      writeExrFile(temp, film, planes, half);
    } catch (const std::exception& e) {
      throw InputError(path + ": cannot write EXR: " + e.what());
    }
  });
}

void writePreviewPng(const std::string& path, const Film& film, float exposure) {
  const float scale = std::exp2(exposure);
  std::vector<unsigned char> pixels(film.beauty.size() * 3);
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      pixels[i * 3 + c] = static_cast<unsigned char>(
          std::lround(255.0f * tex::linearToSrgb(film.beauty[i][c] * scale)));
    }
  }
  writeRgb8Png(path, film.width, film.height, pixels);
}

}  // namespace tessera
