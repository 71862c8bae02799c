// Small encoded test images built in memory: 8-bit RGB pixels to PNG bytes (through a file in
// a TempDir, with OpenImageIO), for glTF files written by the tests.
#pragma once

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "test_support.h"

namespace tessera::test {

// Encodes 8-bit RGB pixels (row-major, top row first, 3 per texel) as a PNG file's bytes.
inline std::vector<unsigned char> encodePng(const TempDir& dir, int w, int h,
                                            const std::vector<unsigned char>& rgb) {
  namespace OIIO = OIIO_NAMESPACE;
  const std::string path = dir.file("encode.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An n x n PNG whose texel (column x, row y) is texel(x, y) (RGB).
inline std::vector<unsigned char> makePng(
    const TempDir& dir, int n, const std::function<std::array<unsigned char, 3>(int, int)>& texel) {
  std::vector<unsigned char> rgb;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const auto c = texel(x, y);
      rgb.insert(rgb.end(), c.begin(), c.end());
    }
  }
  return encodePng(dir, n, n, rgb);
}

}  // namespace tessera::test
