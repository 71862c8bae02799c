// tessera/texturing/image_io.h: images written and read back through the OpenImageIO module
// (this test does not link OpenImageIO), and the error when the module cannot be loaded.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tessera/texturing/image_io.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::TempDir;

TEST(ImageIo, WritesAndReadsPixelsAndAttributes) {
  TempDir dir("tessera-image-io");
  const std::string path = dir.file("a.png");
  std::vector<unsigned char> pixels(5 * 3 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<unsigned char>(i * 7);
  const ImageLayout layout{5, 3, 3, PixelFormat::Uint8, {}, {{"tessera:note", std::string("x")}}};
  std::string error;
  ASSERT_TRUE(writeImageFile(path, layout, pixels.data(), error)) << error;

  const std::unique_ptr<ImageReader> in = ImageReader::openFile(path, error);
  ASSERT_TRUE(in) << error;
  const ImageInfo info = in->info();
  EXPECT_EQ(info.width, 5);
  EXPECT_EQ(info.height, 3);
  EXPECT_EQ(info.channels, 3);
  EXPECT_EQ(info.format, PixelFormat::Uint8);
  EXPECT_TRUE(info.uniformFormat);
  EXPECT_EQ(info.pixelBytes, 3u);
  EXPECT_EQ(in->stringAttribute("tessera:note"), "x");
  EXPECT_EQ(in->stringAttribute("tessera:absent"), "");
  EXPECT_EQ(in->intAttribute("tessera:absent", 42), 42);
  EXPECT_FALSE(in->seekLevel(1));  // a PNG has one level
  std::vector<unsigned char> back(pixels.size());
  ASSERT_TRUE(in->readLevel(0, 3, PixelFormat::Uint8, back.data(), error)) << error;
  EXPECT_EQ(back, pixels);
}

TEST(ImageIo, EncodesInMemoryAsTheFileWouldBe) {
  TempDir dir("tessera-image-io");
  const std::vector<unsigned char> pixels = {0, 64, 128, 255, 32, 16};
  const ImageLayout layout{2, 1, 3, PixelFormat::Uint8, {}, {}};
  std::vector<unsigned char> bytes;
  std::string error;
  ASSERT_EQ(encodeImage(dir.file("m.png"), layout, pixels.data(), bytes, error), EncodeResult::Ok)
      << error;
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  const std::unique_ptr<ImageReader> in =
      ImageReader::openMemory(bytes.data(), bytes.size(), "memory.png", error);
  ASSERT_TRUE(in) << error;
  std::vector<unsigned char> back(pixels.size());
  ASSERT_TRUE(in->readLevel(0, 3, PixelFormat::Uint8, back.data(), error)) << error;
  EXPECT_EQ(back, pixels);
  EXPECT_EQ(encodeImage(dir.file("m.no-such-format"), layout, pixels.data(), bytes, error),
            EncodeResult::NoWriter);
  EXPECT_TRUE(hasImageWriter("x.png"));
  EXPECT_FALSE(hasImageWriter("x.no-such-format"));
}

TEST(ImageIo, OpenFailureGivesTheDecodersMessage) {
  std::string error;
  EXPECT_FALSE(ImageReader::openFile("/nonexistent/a.png", error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(imageIoLibraryVersion().empty());
}

// The module is loaded once per process, so the missing one is tried in a fresh process (the
// threadsafe death-test style re-runs this test alone): every image call then throws
// ImageIoModuleError, not TextureError, naming the path and dlopen's reason.
TEST(ImageIoDeathTest, MissingModuleNamesThePathAndTheReason) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        ::setenv("TESSERA_OIIO_MODULE", "/nonexistent/libtessera_oiio.so", 1);
        for (int attempt = 0; attempt < 2; ++attempt) {
          try {
            loadTexture("/nonexistent/a.png", TextureDesc{});
            std::exit(2);
          } catch (const TextureError&) {
            std::exit(3);
          } catch (const ImageIoModuleError& e) {
            std::fprintf(stderr, "%s\n", e.what());
          }
        }
        try {
          hasImageWriter("x.png");
        } catch (const ImageIoModuleError&) {
          std::exit(1);  // every call, the same error
        }
        std::exit(4);
      },
      ::testing::ExitedWithCode(1),
      "cannot load the OpenImageIO module.*/nonexistent/libtessera_oiio.so: .*No such file");
}

}  // namespace
}  // namespace tessera::tex
