// The size limits and the memory budget of texture loading (TextureDesc::maxBytes): checked
// from the image's header, before any pixel is allocated, with the file and the size named.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "png_test_bytes.h"
#include "tessera/texturing/image_io.h"
#include "tessera/texturing/texel_memory.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::TempDir;

using testing::truncatedPng;

TEST(TextureLoadBytes, CountsThePyramidInItsTypeAndTheBuildBuffers) {
  // 1024 x 1024 RGBA 8-bit: building needs the pyramid (4 x 4/3 bytes a texel) and the float
  // copies of levels 1 and 2 (16 x (1/4 + 1/16)): about 10.3 bytes a texel, more than reading
  // (the pyramid and the decoder's 4 bytes a texel).
  const std::uint64_t texels = 1024 * 1024;
  const std::uint64_t bytes = textureLoadBytes(1024, 1024, 4, 4, TexelType::Uint8);
  EXPECT_GE(bytes, texels * 10);
  EXPECT_LE(bytes, texels * 11);
  // The same image stored as float: a pyramid four times the size.
  const std::uint64_t asFloat = textureLoadBytes(1024, 1024, 4, 4, TexelType::Float);
  EXPECT_GE(asFloat, texels * 26);
  EXPECT_LE(asFloat, texels * 27);
  EXPECT_EQ(textureLoadBytes(1024, 1024, 4, 4), asFloat);  // float is the default
  EXPECT_GT(textureLoadBytes(2048, 2048, 4, 4, TexelType::Uint8), 3 * bytes);
  EXPECT_GE(textureLoadBytes(1, 1, 1, 1, TexelType::Uint8), 2u);
  EXPECT_EQ(textureLoadBytes(0, 10, 3, 3), 0u);
  // A thin image's pyramid is nearly twice its first level; the estimate covers it.
  EXPECT_GE(textureLoadBytes(1, 65536, 1, 1, TexelType::Uint8), std::uint64_t{65536} * 2);
  EXPECT_GE(textureLoadBytes(1, 65536, 1, 1), std::uint64_t{65536} * 4 * 2);
}

TEST(TextureLoadBytes, SaturatesInsteadOfWrapping) {
  const auto huge = std::numeric_limits<long long>::max();
  EXPECT_EQ(textureLoadBytes(huge, huge, 4, 16), std::numeric_limits<std::uint64_t>::max());
}

TEST(CheckImageSize, RejectsAbsurdSizesBeforeTheBudget) {
  const TextureDesc desc;
  EXPECT_NO_THROW(checkImageSize(16384, 16384, 4, 4, desc, "ok.png"));
  auto message = [&](long long w, long long h) {
    try {
      checkImageSize(w, h, 4, 4, desc, "big.png");
    } catch (const TextureError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0, 5).find("big.png: not a 2D image (0 x 5)"), std::string::npos);
  EXPECT_NE(message(-3, 5).find("not a 2D image"), std::string::npos);
  EXPECT_NE(message(kMaxTextureSide + 1, 1).find("larger than 65536 texels a side"),
            std::string::npos);
  EXPECT_NE(message(60000, 60000).find("(60000 x 60000) has more than 268435456 texels"),
            std::string::npos);
}

TEST(CheckImageSize, BudgetThrowsTextureMemoryErrorWithTheSizes) {
  TextureDesc desc;
  desc.maxBytes = 1 << 20;
  try {
    checkImageSize(1024, 512, 3, 3, desc, "wood.png");
    FAIL() << "no error";
  } catch (const TextureMemoryError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("wood.png: the image (1024 x 512, 3 channels) needs "), std::string::npos)
        << m;
    EXPECT_NE(m.find("more than the memory budget of 1.0 MiB"), std::string::npos) << m;
  }
  desc.maxBytes = textureLoadBytes(1024, 512, 3, 3);
  EXPECT_NO_THROW(checkImageSize(1024, 512, 3, 3, desc, "wood.png"));
  desc.maxBytes = 0;  // no budget
  EXPECT_NO_THROW(checkImageSize(16384, 16384, 4, 16, desc, "wood.png"));
}

TEST(TextureBudget, FromPixelsChecksTheBudget) {
  const std::vector<float> pixels(64 * 64, 0.5f);
  TextureDesc desc;
  desc.maxBytes = 1000;
  EXPECT_THROW(Texture::fromPixels(64, 64, 1, pixels.data(), desc), TextureMemoryError);
  desc.maxBytes = textureLoadBytes(64, 64, 1, 0);
  const auto texture = Texture::fromPixels(64, 64, 1, pixels.data(), desc);
  EXPECT_LE(texture->memoryBytes(), desc.maxBytes);
  EXPECT_EQ(texture->desc().maxBytes, desc.maxBytes);
}

TEST(TextureBudget, LoadTextureChecksTheHeaderBeforeReading) {
  TempDir dir("tessera-texture-memory");
  const std::string path = dir.file("small.png");
  {
    const std::string png = truncatedPng(300, 200);
    std::ofstream(path, std::ios::binary) << png;
  }
  TextureDesc desc;
  desc.maxBytes = 64 * 1024;  // less than 300 x 200 needs
  try {
    loadTexture(path, desc);
    FAIL() << "no error";
  } catch (const TextureMemoryError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": the image (300 x 200, 4 channels) needs"),
              std::string::npos)
        << e.what();
  }
}

TEST(TextureBudget, HugeHeaderFailsAtOnceWithoutAllocating) {
  // 60000 x 60000 RGBA would be 54 GiB as float texels: refused from the header, in no time.
  const std::string png = truncatedPng(60000, 60000);
  imageIoLibraryVersion();  // loads the OpenImageIO module first: its loading is not the check
  const auto start = std::chrono::steady_clock::now();
  try {
    loadTextureFromMemory(png.data(), png.size(), "model.glb#image0", TextureDesc{});
    FAIL() << "no error";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("model.glb#image0: the image (60000 x 60000)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  const std::string wide = truncatedPng(70000, 4);
  EXPECT_THROW(loadTextureFromMemory(wide.data(), wide.size(), "wide.png", TextureDesc{}),
               TextureError);
}

// Huge-page advice is only advice: any range -- empty, smaller than a page, unaligned, tens of
// megabytes, in a heap block or a texel block -- keeps its bytes and stays writable.
TEST(HugePageAdvice, LeavesAnyRangeUsable) {
  std::vector<std::uint8_t> heap(std::size_t(9) << 20, 7);
  for (const std::size_t offset : {std::size_t(0), std::size_t(1), std::size_t(4095)}) {
    for (const std::size_t bytes : {std::size_t(0), std::size_t(3), std::size_t(5) << 20}) {
      adviseHugePages(heap.data() + offset, bytes);
    }
  }
  adviseHugePages(nullptr, 0);
  for (std::size_t i = 0; i < heap.size(); i += 4093) ASSERT_EQ(heap[i], 7) << i;
  heap.back() = 9;
  EXPECT_EQ(heap.back(), 9);
  std::vector<float, TexelAllocator<float>> block(std::size_t(3) << 20);  // a mapped block
  for (std::size_t i = 0; i < block.size(); i += 1021) block[i] = static_cast<float>(i);
  for (std::size_t i = 0; i < block.size(); i += 1021) ASSERT_EQ(block[i], static_cast<float>(i));
}

// Blocks below the threshold come from operator new, those at or above it are mapped on their
// own, start on a 2 MiB boundary (Linux) and are whole: every byte writable, freed with the same
// size and threshold.
TEST(PageBlocks, AlignedFromTheThresholdAndWhole) {
  constexpr std::size_t kHuge = std::size_t(2) << 20;
  for (const std::size_t hugeFrom :
       {std::size_t(1), std::size_t(512) << 10, std::size_t(4) << 20}) {
    for (const std::size_t bytes : {std::size_t(1), std::size_t(100), (std::size_t(512) << 10) - 1,
                                    std::size_t(512) << 10, kHuge + 3, std::size_t(5) << 20}) {
      auto* block = static_cast<std::uint8_t*>(allocatePageBlock(bytes, hugeFrom));
      ASSERT_NE(block, nullptr);
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block) % alignof(std::max_align_t), 0u);
#if defined(__linux__)
      if (bytes >= hugeFrom) {
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block) % kHuge, 0u) << bytes << " " << hugeFrom;
      }
#endif
      for (std::size_t i = 0; i < bytes; i += 4093) block[i] = static_cast<std::uint8_t>(i);
      block[bytes - 1] = 0xA5;
      for (std::size_t i = 0; i + 1 < bytes; i += 4093)
        ASSERT_EQ(block[i], static_cast<std::uint8_t>(i)) << i;
      EXPECT_EQ(block[bytes - 1], 0xA5);
      freePageBlock(block, bytes, hugeFrom);
    }
  }
  freePageBlock(nullptr, 0, 1);
}

}  // namespace
}  // namespace tessera::tex
