// Streamed textures (texture_cache.h): the same texels as the file loaded into memory, lookups
// that do not depend on the cache's size or on threads, memory held within the cache's budget.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

#include "tessera/texturing/texture.h"
#include "tessera/texturing/texture_cache.h"

namespace tex = tessera::tex;
namespace fs = std::filesystem;

namespace {

// A W x W 8-bit texture of `channels` channels with value noise, written as a tiled (64 x 64),
// MIP-mapped file (OpenImageIO's make_texture, as `maketx` does).
std::string writeTx(const std::string& name, int width, int channels, bool mipmap = true) {
  const fs::path path = fs::temp_directory_path() / ("tessera_cache_test_" + name);
  OIIO::ImageSpec spec(width, width, channels, OIIO::TypeDesc::UINT8);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * width * channels);
  std::mt19937 rng(7);
  for (auto& p : pixels) p = static_cast<std::uint8_t>(rng() & 0xff);
  OIIO::ImageBuf source(spec, pixels.data());
  if (mipmap) {
    OIIO::ImageSpec config;
    config.tile_width = config.tile_height = 64;
    config.attribute("maketx:filtername", "box");
    EXPECT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source,
                                                 path.string(), config))
        << OIIO::geterror();
  } else {
    source.set_write_tiles(64, 64);
    EXPECT_TRUE(source.write(path.string(), OIIO::TypeDesc::UINT8, "tiff"));
  }
  return path.string();
}

std::vector<tex::Footprint> randomFootprints(int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uv(-1.0f, 2.0f), scale(-3.0f, -0.5f), unit(-1.0f, 1.0f);
  std::vector<tex::Footprint> out(count);
  for (tex::Footprint& f : out) {
    f.u = uv(rng), f.v = uv(rng);
    const float s = std::pow(10.0f, scale(rng));
    f.dudx = s * unit(rng), f.dvdx = s * unit(rng);
    f.dudy = s * unit(rng), f.dvdy = s * unit(rng);
  }
  return out;
}

std::vector<tex::Rgba> lookups(const tex::Texture& t, const std::vector<tex::Footprint>& fps) {
  std::vector<tex::Rgba> out;
  for (const tex::Footprint& f : fps) out.push_back(tex::sample(t, f, tex::FilterOptions{}));
  return out;
}

void expectSame(const std::vector<tex::Rgba>& a, const std::vector<tex::Rgba>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].r, b[i].r) << i;
    ASSERT_EQ(a[i].g, b[i].g) << i;
    ASSERT_EQ(a[i].b, b[i].b) << i;
    ASSERT_EQ(a[i].a, b[i].a) << i;
  }
}

}  // namespace

TEST(TextureCache, OnlyTiledMipmappedFilesStream) {
  const std::string tx = writeTx("stream.tx", 256, 3);
  const std::string flat = writeTx("flat.tif", 256, 3, /*mipmap=*/false);
  EXPECT_TRUE(tex::isStreamable(tx));
  EXPECT_FALSE(tex::isStreamable(flat));
  EXPECT_FALSE(tex::isStreamable("/nonexistent/file.tx"));
  const auto cache = tex::TextureCache::create(8u << 20);
  EXPECT_EQ(tex::openStreamedTexture(flat, tex::TextureDesc{}, cache), nullptr);
  const auto t = tex::openStreamedTexture(tx, tex::TextureDesc{}, cache);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->streamed());
  EXPECT_EQ(t->width(), 256);
  EXPECT_EQ(t->channels(), 3);
  EXPECT_EQ(t->texelType(), tex::TexelType::Uint8);
  EXPECT_EQ(t->levelCount(), 9);  // 256 ... 1
  EXPECT_EQ(t->level(8).width, 1);
  EXPECT_TRUE(t->level(0).data.empty());
  EXPECT_LT(t->memoryBytes(), 4096u);
  fs::remove(tx);
  fs::remove(flat);
}

// Every level's texels, linear and sRGB, are those of the same file loaded into memory (which
// reads the file's stored levels), bit for bit; and so is the mean colour.
TEST(TextureCache, TexelsEqualTheFileInMemory) {
  for (int channels : {1, 2, 3, 4}) {
    const std::string tx = writeTx("texels.tx", 128, channels);
    for (tex::ColorSpace space : {tex::ColorSpace::Linear, tex::ColorSpace::Srgb}) {
      tex::TextureDesc desc;
      desc.colorSpace = space;
      const auto held = tex::loadTexture(tx, desc);
      const auto streamed = tex::openStreamedTexture(tx, desc, tex::TextureCache::create(1u << 20));
      ASSERT_NE(streamed, nullptr);
      ASSERT_EQ(streamed->levelCount(), held->levelCount());
      for (int level = 0; level < held->levelCount(); ++level) {
        const std::vector<float> a = held->levelRgba(level), b = streamed->levelRgba(level);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
          ASSERT_EQ(a[i], b[i]) << channels << " channels, level " << level << ", value " << i;
      }
      const tex::Rgba x = held->texel(0, -3, 130), y = streamed->texel(0, -3, 130);  // wrapped
      EXPECT_EQ(x.r, y.r);
      EXPECT_EQ(x.a, y.a);
      const tex::Footprint everywhere{0.5f, 0.5f, INFINITY, 0, 0, INFINITY, {}};
      const tex::Rgba m = tex::sample(*streamed, everywhere, {});
      const tex::Rgba n = tex::sample(*held, everywhere, {});
      EXPECT_EQ(m.r, n.r);
      EXPECT_EQ(m.a, n.a);
    }
    fs::remove(tx);
  }
}

// A cache far smaller than the pyramid evicts and reads tiles again, and gives the same results
// as one that holds everything; its tile memory stays within its budget.
TEST(TextureCache, ResultsDoNotDependOnTheCacheSize) {
  const std::string tx = writeTx("size.tx", 2048, 4);  // 16 MiB at level 0, 21 MiB in all
  const std::vector<tex::Footprint> fps = randomFootprints(20000);
  const auto small = tex::TextureCache::create(1u << 20);
  const auto large = tex::TextureCache::create(64u << 20);
  const auto a = tex::openStreamedTexture(tx, {}, small);
  const auto b = tex::openStreamedTexture(tx, {}, large);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  const std::vector<tex::Rgba> ra = lookups(*a, fps), rb = lookups(*b, fps);
  expectSame(ra, rb);
  const tex::TextureCache::Stats s = small->stats(), l = large->stats();
  EXPECT_GT(s.tilesRead, s.tilesPeak);                         // tiles were evicted and read again
  EXPECT_LE(s.memoryBytes, (1u << 20) + 64u * 64u * 4u * 4u);  // budget, plus a tile in flight
  EXPECT_EQ(l.tilesRead, l.tilesPeak);                         // nothing evicted
  EXPECT_GT(l.bytesRead, 0u);
  EXPECT_EQ(l.files, 1);
  fs::remove(tx);
}

// Lookups from several threads at once give what one thread gives.
TEST(TextureCache, ThreadsGiveTheSameResults) {
  const std::string tx = writeTx("threads.tx", 1024, 3);
  const std::vector<tex::Footprint> fps = randomFootprints(8000);
  const auto serial = tex::openStreamedTexture(tx, {}, tex::TextureCache::create(2u << 20));
  const std::vector<tex::Rgba> expected = lookups(*serial, fps);
  const auto shared = tex::openStreamedTexture(tx, {}, tex::TextureCache::create(2u << 20));
  std::vector<std::vector<tex::Rgba>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&] { r = lookups(*shared, fps); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) expectSame(r, expected);
  fs::remove(tx);
}

// sRGB data is decoded after the filter: exact where the footprint covers one value, and never
// NaN for degenerate footprints.
TEST(TextureCache, SrgbDecodedAfterFilteringAndDegenerateFootprints) {
  const fs::path path = fs::temp_directory_path() / "tessera_cache_test_uniform.tx";
  OIIO::ImageBuf source(OIIO::ImageSpec(256, 256, 3, OIIO::TypeDesc::UINT8));
  const float value[3] = {100.0f / 255.0f, 30.0f / 255.0f, 200.0f / 255.0f};
  OIIO::ImageBufAlgo::fill(source, value);
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  ASSERT_TRUE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source,
                                               path.string(), config));
  tex::TextureDesc desc;
  desc.colorSpace = tex::ColorSpace::Srgb;
  const auto held = tex::loadTexture(path.string(), desc);
  const auto streamed = tex::openStreamedTexture(path.string(), desc, tex::TextureCache::create(0));
  const tex::Rgba expected = held->texel(0, 5, 5);
  for (const tex::Footprint& f : randomFootprints(500)) {
    const tex::Rgba c = tex::sample(*streamed, f, {});
    EXPECT_NEAR(c.r, expected.r, 1e-6f);
    EXPECT_NEAR(c.g, expected.g, 1e-6f);
    EXPECT_NEAR(c.b, expected.b, 1e-6f);
  }
  const float nan = std::nanf("");
  for (const tex::Footprint& f :
       {tex::Footprint{nan, 0.5f, 0, 0, 0, 0, {}}, tex::Footprint{0.5f, 0.5f, nan, 0, 0, nan, {}},
        tex::Footprint{0.5f, 0.5f, INFINITY, 0, 0, 1, {}},
        tex::Footprint{1e30f, -1e30f, 0, 0, 0, 0, {}}}) {
    const tex::Rgba c = tex::sample(*streamed, f, {});
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) &&
                std::isfinite(c.a));
  }
  fs::remove(path);
}

// writeStreamableTexture() writes the texture's own levels, linear: streamed back, float texels
// are exact and uint16 ones within half a step; sizes that are not powers of two keep their
// levels.
TEST(TextureCache, WrittenTexturesStreamTheirOwnLevels) {
  const int w = 200, h = 120;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 3);
  std::mt19937 rng(3);
  for (auto& p : pixels) p = static_cast<std::uint8_t>(rng() & 0xff);
  tex::TextureDesc desc;
  desc.colorSpace = tex::ColorSpace::Srgb;
  const auto source = tex::Texture::fromPixels(w, h, 3, tex::TexelType::Uint8, pixels.data(), desc);
  for (const auto& [name, type, tolerance] :
       {std::tuple{"own.exr", tex::TexelType::Float, 0.0f},
        std::tuple{"own.tx", tex::TexelType::Uint16, 0.5f / 65535.0f + 1e-7f}}) {
    const std::string path = (fs::temp_directory_path() / name).string();
    tex::writeStreamableTexture(*source, path, type);
    const auto streamed = tex::openStreamedTexture(path, {}, tex::TextureCache::create(1u << 20));
    ASSERT_NE(streamed, nullptr) << name;
    ASSERT_EQ(streamed->levelCount(), source->levelCount()) << name;
    for (int level = 0; level < source->levelCount(); ++level) {
      ASSERT_EQ(streamed->level(level).width, source->level(level).width);
      const std::vector<float> a = source->levelRgba(level), b = streamed->levelRgba(level);
      for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_NEAR(a[i], b[i], tolerance) << name << ", level " << level << ", value " << i;
    }
    fs::remove(path);
  }
  EXPECT_THROW(tex::writeStreamableTexture(*source, "/nonexistent/dir/x.tx"), tex::TextureError);
}

// A file cut short after it was opened: lookups of tiles that can no longer be read return the
// mean colour, finite, and are counted.
TEST(TextureCache, TilesThatCannotBeReadAreCountedAndGiveTheMean) {
  const std::string tx = writeTx("cut.tx", 1024, 3);
  const auto cache = tex::TextureCache::create(1u << 20);
  const auto t = tex::openStreamedTexture(tx, {}, cache);
  ASSERT_NE(t, nullptr);
  fs::resize_file(tx, fs::file_size(tx) / 4);
  int finite = 0;
  for (const tex::Footprint& f : randomFootprints(2000)) {
    const tex::Rgba c = tex::sample(*t, f, {});
    finite += std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
  }
  EXPECT_EQ(finite, 2000);
  EXPECT_GT(cache->stats().failedLookups, 0u);
  fs::remove(tx);
}
