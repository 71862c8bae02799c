// A GIF whose logical screen claims more than the texel limits or the memory budget (found by
// fuzzing the image loader: 112 bytes claiming a 25966 x 29263 screen made OpenImageIO's GIF
// reader allocate its 3 GB canvas on open) is refused with a TextureError naming the image, from
// the header alone; a valid GIF still loads, from a file and from memory.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "gif_header.h"
#include "refusal_checks.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// A 4x3 GIF written by OpenImageIO, as bytes.
std::vector<unsigned char> smallGif(const TempDir& dir) {
  const std::string path = dir.file("small.gif");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out) << OIIO::geterror();
  const std::vector<unsigned char> pixels(4 * 3 * 3, 200);
  EXPECT_TRUE(out->open(path, OIIO::ImageSpec(4, 3, 3, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The same bytes with the logical screen set to width x height.
std::vector<unsigned char> withScreen(std::vector<unsigned char> gif, int width, int height) {
  gif[6] = static_cast<unsigned char>(width & 0xff);
  gif[7] = static_cast<unsigned char>(width >> 8);
  gif[8] = static_cast<unsigned char>(height & 0xff);
  gif[9] = static_cast<unsigned char>(height >> 8);
  return gif;
}

void writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

TEST(GifHeader, AValidGifLoads) {
  TempDir dir("tessera-gif-header");
  const std::vector<unsigned char> gif = smallGif(dir);
  ASSERT_GE(gif.size(), 10u);
  const auto fromMemory = loadTextureFromMemory(gif.data(), gif.size(), "small.gif", {});
  EXPECT_EQ(fromMemory->width(), 4);
  EXPECT_EQ(fromMemory->height(), 3);
  const auto fromFile = loadTexture(dir.file("small.gif"), {});
  EXPECT_EQ(fromFile->width(), 4);
}

TEST(GifHeader, AHugeScreenIsRefusedFromTheHeader) {
  TempDir dir("tessera-gif-header");
  const std::vector<unsigned char> huge = withScreen(smallGif(dir), 25966, 29263);
  testing::expectRefused(
      [&] { (void)loadTextureFromMemory(huge.data(), huge.size(), "huge.gif", {}); }, "huge.gif",
      "more than");
  const std::string path = dir.file("huge.gif");
  writeFile(path, huge);
  testing::expectRefused([&] { (void)loadTexture(path, {}); }, path, "more than");
}

// The check itself, before any reader opens the bytes: the screen alone decides.
TEST(GifHeader, TheHeaderAloneDecides) {
  TempDir dir("tessera-gif-header");
  const std::vector<unsigned char> gif = smallGif(dir);
  EXPECT_NO_THROW(detail::checkGifHeader(gif.data(), gif.size(), "small.gif", {}));
  const std::vector<unsigned char> huge = withScreen(gif, 25966, 29263);
  EXPECT_THROW(detail::checkGifHeader(huge.data(), 10, "huge.gif", {}), TextureError);
  EXPECT_NO_THROW(detail::checkGifHeader(huge.data(), 9, "short.gif", {}));  // no screen yet
  const std::string path = dir.file("huge.gif");
  writeFile(path, huge);
  EXPECT_THROW(detail::checkGifFileHeader(path, {}), TextureError);
  EXPECT_NO_THROW(detail::checkGifFileHeader(dir.file("missing.gif"), {}));
}

TEST(GifHeader, AScreenOverTheBudgetIsAMemoryError) {
  TempDir dir("tessera-gif-header");
  const std::vector<unsigned char> big = withScreen(smallGif(dir), 4000, 4000);
  TextureDesc desc;
  desc.maxBytes = std::size_t{16} << 20;  // 4000 x 4000 RGBA needs more than 16 MB
  EXPECT_THROW((void)loadTextureFromMemory(big.data(), big.size(), "big.gif", desc),
               TextureMemoryError);
}

TEST(GifHeader, AnEmptyScreenIsRefused) {
  TempDir dir("tessera-gif-header");
  const std::vector<unsigned char> empty = withScreen(smallGif(dir), 0, 3);
  testing::expectRefused(
      [&] { (void)loadTextureFromMemory(empty.data(), empty.size(), "empty.gif", {}); },
      "empty.gif", "not a 2D image");
}

}  // namespace
}  // namespace tessera::tex
