// Corrupt PNG chunk lengths (found by fuzzing the image loader): a chunk that claims far more
// bytes than the file has is refused with a TextureError naming the file and the chunk, at
// once, instead of libpng allocating and clearing what the chunk claims (a 370-byte file
// claiming a 962 MB text chunk took 45 s and 1 GB per decode attempt). Valid files, also with
// bytes after IEND, still load.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>

#include "refusal_checks.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// A 2x2 RGB PNG written by OpenImageIO.
std::vector<unsigned char> smallPng(const TempDir& dir) {
  const std::string path = dir.file("small.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out) << OIIO::geterror();
  const std::vector<unsigned char> pixels(2 * 2 * 3, 128);
  EXPECT_TRUE(out->open(path, OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Inserts, after IHDR (8 + 25 bytes), a tEXt chunk header claiming `length` bytes and a few
// bytes of it.
std::vector<unsigned char> withClaimedTextChunk(std::vector<unsigned char> png,
                                                std::uint32_t length) {
  const std::vector<unsigned char> chunk = {static_cast<unsigned char>(length >> 24),
                                            static_cast<unsigned char>(length >> 16),
                                            static_cast<unsigned char>(length >> 8),
                                            static_cast<unsigned char>(length),
                                            't',
                                            'E',
                                            'X',
                                            't',
                                            'a',
                                            'b',
                                            0,
                                            'c'};
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());
  return png;
}

void expectCorruptChunkError(const std::function<void()>& load, const std::string& name) {
  testing::expectRefused(load, name, "corrupt PNG: the chunk at byte 33 claims 962658436 bytes");
}

TEST(PngChunks, AChunkLongerThanTheFileIsRefusedAtOnce) {
  TempDir dir("tessera-png-chunks");
  const std::vector<unsigned char> bad = withClaimedTextChunk(smallPng(dir), 962658436);
  expectCorruptChunkError(
      [&] { loadTextureFromMemory(bad.data(), bad.size(), "model.glb#image0", TextureDesc{}); },
      "model.glb#image0");
  const std::string path = dir.file("bad.png");
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bad.data()), static_cast<std::streamsize>(bad.size()));
  expectCorruptChunkError([&] { loadTexture(path, TextureDesc{}); }, path);
}

TEST(PngChunks, ValidFilesStillLoadAlsoWithBytesAfterTheEnd) {
  TempDir dir("tessera-png-chunks");
  std::vector<unsigned char> png = smallPng(dir);
  EXPECT_EQ(loadTextureFromMemory(png.data(), png.size(), "ok", TextureDesc{})->width(), 2);
  png.insert(png.end(), {0xff, 0xff, 0xff, 0xff, 'j', 'u', 'n', 'k'});
  EXPECT_EQ(loadTextureFromMemory(png.data(), png.size(), "ok", TextureDesc{})->width(), 2);
}

}  // namespace
}  // namespace tessera::tex
