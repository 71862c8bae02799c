// Streamed textures through the program: `tessera texture make-tx` writes a tiled, MIP-mapped
// linear texture; a render with a tile cache (--texture-cache, render.texture_cache_mb) reads
// it tile by tile — the image independent of the cache's size, the process's peak memory far
// below the loaded texture's — and bad input exits with 2 naming the option or key.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "test_support.h"

namespace tessera {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using test::TempDir;

// A W x W 8-bit RGB PNG of value noise.
void writeNoisePng(const std::string& path, int w) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * w * 3);
  std::mt19937 rng(5);
  for (auto& p : pixels) p = static_cast<unsigned char>(rng() & 0xff);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, OIIO::ImageSpec(w, w, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
}

// A plane seen at a grazing angle (every MIP level is read), lit by the sun.
std::string planeScene(const std::string& file, const std::string& render = "",
                       const std::string& scale = "[8, 8]") {
  return R"({
    "camera": {"position": [0, 0.6, 2], "look_at": [0, 0, -4], "fov_y": 50, "resolution": [96, 64]},
    "render": {"spp": 2, "max_depth": 1, "seed": 9)" +
         render + R"(},
    "textures": {"t": {"file": ")" +
         file + R"(", "color_space": "linear"}},
    "materials": {"m": {"type": "diffuse", "base_color": {"texture": "t", "transform": {"scale": )" +
         scale + R"(}}}},
    "shapes": [{"type": "quad", "material": "m", "transform": {"scale": 10}}],
    "lights": [{"type": "directional", "direction": [-0.3, -1, -0.2], "irradiance": 3}]
  })";
}

std::vector<float> readPixels(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> p(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, p.data()));
  return p;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

TEST(StreamingRender, MakeTxWritesATiledMipmappedLinearTexture) {
  TempDir dir;
  writeNoisePng(dir.file("noise.png"), 300);
  const test::CommandResult r =
      test::runTessera({"texture", "make-tx", dir.file("noise.png"), "-o", dir.file("noise.tx")});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto in = OIIO::ImageInput::open(dir.file("noise.tx"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().tile_width, 64);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  int levels = 1;
  while (in->seek_subimage(0, levels)) ++levels;
  EXPECT_EQ(levels, 9);  // 300, 150, 75, 37, 18, 9, 4, 2, 1
}

TEST(StreamingRender, TheImageDoesNotDependOnTheCacheSize) {
  TempDir dir;
  writeNoisePng(dir.file("noise.png"), 1024);
  ASSERT_EQ(test::runTessera({"texture", "make-tx", dir.file("noise.png"), "-o", dir.file("n.tx")})
                .exitCode,
            0);
  // The texture once across the plane: the foreground reads level 0, many of its tiles.
  const std::string scene = dir.write("scene.json", planeScene("n.tx", "", "[1, 1]"));
  for (const char* size : {"1M", "64M"}) {
    const test::CommandResult r = test::runTessera(
        {"render", scene, "-o", dir.file(std::string(size) + ".exr"), "--texture-cache", size,
         "--stats-json", dir.file(std::string(size) + ".json"), "-q"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  EXPECT_EQ(readPixels(dir.file("1M.exr")), readPixels(dir.file("64M.exr")));
  const nlohmann::json small = readJson(dir.file("1M.json")),
                       large = readJson(dir.file("64M.json"));
  EXPECT_TRUE(small["textures"][0]["streamed"].get<bool>());
  EXPECT_EQ(small["texture_cache"]["max_bytes"].get<std::uint64_t>(), 1u << 20);
  // The small cache evicted tiles and read them again; the large one held every tile it read.
  EXPECT_GT(small["texture_cache"]["tiles_read"].get<std::uint64_t>(),
            small["texture_cache"]["tiles_peak"].get<std::uint64_t>());
  EXPECT_EQ(large["texture_cache"]["tiles_read"].get<std::uint64_t>(),
            large["texture_cache"]["tiles_peak"].get<std::uint64_t>());
  EXPECT_LE(small["texture_cache"]["bytes"].get<std::uint64_t>(), (1u << 20) + 64u * 64u * 8u);
  // Too large for the memory limit when loaded: the message says how to stream it.
  const test::CommandResult limited = test::runTessera(
      {"render", scene, "-o", dir.file("limited.exr"), "--max-memory", "6M", "-q"});
  EXPECT_EQ(limited.exitCode, 2);
  EXPECT_NE(limited.output.find("tiled and MIP-mapped: --texture-cache SIZE"), std::string::npos)
      << limited.output;
  // Without a cache the same file is loaded whole.
  ASSERT_EQ(test::runTessera({"render", scene, "-o", dir.file("held.exr"), "--stats-json",
                              dir.file("held.json"), "-q"})
                .exitCode,
            0);
  const nlohmann::json held = readJson(dir.file("held.json"));
  EXPECT_FALSE(held["textures"][0]["streamed"].get<bool>());
  EXPECT_FALSE(held.contains("texture_cache"));
  EXPECT_GT(held["texture_bytes"].get<std::uint64_t>(), 1024u * 1024u * 3u * 2u);
}

// A 2048^2 float RGB texture (64 MiB of texels with its pyramid) streamed through an 8 MiB
// cache: the process's peak resident memory stays far below that of the render that loads it.
TEST(StreamingRender, PeakMemoryStaysBelowTheLoadedTexture) {
  TempDir dir;
  writeNoisePng(dir.file("noise.png"), 2048);
  ASSERT_EQ(test::runTessera({"texture", "make-tx", dir.file("noise.png"), "-o", dir.file("f.tx"),
                              "--type", "float"})
                .exitCode,
            0);
  const std::string scene = dir.write("scene.json", planeScene("f.tx"));
  ASSERT_EQ(test::runTessera({"render", scene, "-o", dir.file("a.exr"), "--stats-json",
                              dir.file("held.json"), "-q"})
                .exitCode,
            0);
  ASSERT_EQ(test::runTessera({"render", scene, "-o", dir.file("b.exr"), "--texture-cache", "8M",
                              "--stats-json", dir.file("streamed.json"), "-q"})
                .exitCode,
            0);
  const nlohmann::json held = readJson(dir.file("held.json")),
                       streamed = readJson(dir.file("streamed.json"));
  const auto textureBytes = held["texture_bytes"].get<std::uint64_t>();
  EXPECT_GT(textureBytes, 60u << 20);
  const auto heldPeak = held["peak_rss_bytes"].get<std::uint64_t>();
  const auto streamedPeak = streamed["peak_rss_bytes"].get<std::uint64_t>();
  EXPECT_LT(streamedPeak + textureBytes / 2, heldPeak)
      << "held " << heldPeak << ", streamed " << streamedPeak;
}

TEST(StreamingRender, BadInputExitsWithTwo) {
  TempDir dir;
  writeNoisePng(dir.file("noise.png"), 64);
  const std::string scene = dir.write("scene.json", planeScene("noise.png"));
  test::CommandResult r = test::runTessera({"render", scene, "--texture-cache", "lots", "-q"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--texture-cache"), std::string::npos) << r.output;
  const std::string bad =
      dir.write("bad.json", planeScene("noise.png", R"(, "texture_cache_mb": -1)"));
  r = test::runTessera({"render", bad, "-q"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("render.texture_cache_mb"), std::string::npos) << r.output;
  // A cache larger than the memory limit.
  r = test::runTessera({"render", scene, "--texture-cache", "1G", "--max-memory", "512M", "-q"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("does not fit"), std::string::npos) << r.output;
  // A PNG file is not tiled: the cache leaves it loaded, and the render works.
  r = test::runTessera({"render", scene, "-o", dir.file("png.exr"), "--texture-cache", "4M", "-q"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  r = test::runTessera({"texture", "make-tx", dir.file("missing.png"), "-o", dir.file("m.tx")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("missing.png"), std::string::npos) << r.output;
  r = test::runTessera({"texture", "make-tx", dir.file("noise.png"), "-o", dir.file("out.png")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("out.png"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.png")));
}

}  // namespace
}  // namespace tessera
