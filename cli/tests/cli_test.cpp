// The tessera command line (label: unit): help (listing every filter mode), version, and a small
// render to EXR + PNG with a stats report, texture memory in the stats.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tessera/texturing/filter_modes.h"
#include "test_support.h"

namespace tessera::test {
namespace {

namespace OIIO = OIIO_NAMESPACE;

TEST(Cli, HelpAndVersionExitZero) {
  const CommandResult help = runTessera({"--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("render"), std::string::npos);
  EXPECT_EQ(runTessera({"render", "--help"}).exitCode, 0);
  const CommandResult version = runTessera({"--version"});
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_NE(version.output.find("tessera"), std::string::npos);
}

// Both commands that take filter names list every mode of the table with its help line.
TEST(Cli, HelpListsEveryFilterMode) {
  for (const char* command : {"render", "compare-filters"}) {
    const CommandResult help = runTessera({command, "--help"});
    ASSERT_EQ(help.exitCode, 0) << command;
    for (const tex::FilterModeInfo& m : tex::allFilterModes()) {
      EXPECT_NE(help.output.find("    " + std::string(m.name) + " "), std::string::npos)
          << command << " --help lacks " << m.name << ":\n"
          << help.output;
      EXPECT_NE(help.output.find(m.help), std::string::npos) << command << ": " << m.name;
    }
  }
}

TEST(Cli, DefaultSceneRendersWithOverridesAndStats) {
  TempDir dir;
  const std::string out = dir.file("default.exr");
  const std::string stats = dir.file("stats.json");
  const CommandResult r =
      runTessera({"render", "-o", out, "--spp", "2", "--resolution", "32x20", "--threads", "2",
                  "--stats-json", stats, "--preview", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(dir.file("default.png")));
  std::ifstream in(stats);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["paths"].get<uint64_t>(), 32u * 20u * 2u);
  EXPECT_EQ(j["spp"].get<int>(), 2);
  EXPECT_EQ(j["threads"].get<int>(), 2);
  EXPECT_GT(j["rays"].get<uint64_t>(), j["paths"].get<uint64_t>());
  for (const char* key : {"seconds", "paths_per_s", "rays_per_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The phases before rendering; the default scene's floor is a rasterised checker texture.
  EXPECT_GT(j["texture_load_seconds"].get<double>(), 0.0);
  EXPECT_GT(j["load_seconds"].get<double>(), j["texture_load_seconds"].get<double>());
  EXPECT_GT(j["build_seconds"].get<double>(), 0.0);
}

// --stats-json reports every texture as stored (8-bit files keep 1 byte a channel) and the total.
TEST(Cli, StatsReportTextureMemory) {
  TempDir dir;
  const auto writePng = [&](const std::string& name, int channels) {
    std::vector<unsigned char> px(64 * 32 * channels, 100);
    auto out = OIIO::ImageOutput::create(dir.file(name));
    ASSERT_TRUE(out);
    ASSERT_TRUE(
        out->open(dir.file(name), OIIO::ImageSpec(64, 32, channels, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
  };
  writePng("albedo.png", 4);
  writePng("rough.png", 1);
  const std::string scene = dir.file("scene.json");
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "resolution": [16, 16]},
    "textures": {"albedo": {"file": "albedo.png"},
                 "rough": {"file": "rough.png", "color_space": "linear"}},
    "materials": {"m": {"base_color": "albedo"}},
    "shapes": [{"type": "quad", "material": "m"}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": 1}]})";
  const std::string stats = dir.file("stats.json");
  const CommandResult r = runTessera(
      {"render", scene, "-o", dir.file("out.exr"), "--spp", "1", "--stats-json", stats, "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(stats);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("textures") && j["textures"].is_array()) << j.dump(2);
  ASSERT_EQ(j["textures"].size(), 2u) << j.dump(2);
  // 64 x 32 down to 1 x 1: 2048 + 512 + 128 + 32 + 8 + 2 + 1 texels.
  const std::uint64_t texels = 2731;
  std::uint64_t sum = 0;
  for (const nlohmann::json& t : j["textures"]) {
    const int channels = t["name"] == "albedo" ? 4 : 1;
    EXPECT_EQ(t["channels"].get<int>(), channels) << t.dump();
    EXPECT_EQ(t["type"], "uint8") << t.dump();
    EXPECT_EQ(t["width"].get<int>(), 64);
    EXPECT_EQ(t["height"].get<int>(), 32);
    EXPECT_NE(t["path"].get<std::string>().find(channels == 4 ? "albedo.png" : "rough.png"),
              std::string::npos);
    const auto bytes = t["bytes"].get<std::uint64_t>();
    EXPECT_GE(bytes, texels * channels) << t.dump();
    EXPECT_LT(bytes, texels * channels + 1024) << t.dump();
    sum += bytes;
  }
  EXPECT_EQ(j["texture_bytes"].get<std::uint64_t>(), sum);
}

TEST(Cli, SelfContainedScenesRender) {
  TempDir dir;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(TESSERA_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    const std::string text = [&] {
      std::ifstream f(entry.path());
      return std::string(std::istreambuf_iterator<char>(f), {});
    }();
    if (text.find("/usr/share/") != std::string::npos &&
        !std::filesystem::exists("/usr/share/doc/embree3/models/cornell_box.obj"))
      continue;
    const CommandResult r = runTessera({"render", entry.path().string(), "-o", dir.file("s.exr"),
                                        "--spp", "1", "--resolution", "24x16", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << entry.path() << ": " << r.output;
  }
}

// The environment variable set for one runTessera() call (the child inherits it).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

// OpenImageIO is loaded only for images: not for --version, nor for a render to EXR (written
// through OpenEXR) of an untextured scene or of one whose textures are all PNG (read with
// libpng), but for a PNG output and for an image texture in another format.
TEST(Cli, OpenImageIoIsLoadedOnlyForImages) {
  TempDir dir;
  const std::string cornell = std::string(TESSERA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const std::string sky = std::string(TESSERA_SOURCE_DIR) + "/scenes/sky.json";
  const std::string pngTextures = std::string(TESSERA_SOURCE_DIR) + "/scenes/triplanar.json";
  const std::vector<std::string> small = {"--spp", "1", "--resolution", "16x16", "--quiet"};
  auto loadsOiio = [&](std::vector<std::string> args) {
    if (args[0] == "render") args.insert(args.end(), small.begin(), small.end());
    const ScopedEnv debug("LD_DEBUG", "libs");
    const CommandResult r = runTessera(args);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r.output.find("libOpenImageIO") != std::string::npos;
  };
  EXPECT_FALSE(loadsOiio({"--version"}));
  EXPECT_FALSE(loadsOiio({"render", cornell, "-o", dir.file("c.exr")}));
  EXPECT_FALSE(loadsOiio({"render", pngTextures, "-o", dir.file("t.exr")}));
  EXPECT_TRUE(loadsOiio({"render", cornell, "-o", dir.file("c.png")}));
  EXPECT_TRUE(loadsOiio({"render", sky, "-o", dir.file("s.exr")}));
}

// Without the OpenImageIO module an untextured EXR render still works; reading an image or
// writing a PNG is an internal error (exit 1) naming the path tried and the loader's reason,
// and a PNG output fails before rendering.
TEST(Cli, MissingOpenImageIoModuleIsAnInternalError) {
  TempDir dir;
  const std::string missing = dir.file("no-such-module.so");
  const ScopedEnv module("TESSERA_OIIO_MODULE", missing);
  const std::string cornell = std::string(TESSERA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const std::string sky = std::string(TESSERA_SOURCE_DIR) + "/scenes/sky.json";
  const std::vector<std::string> small = {"--spp", "1", "--resolution", "16x16", "--quiet"};
  auto render = [&](const std::string& scene, const std::string& out) {
    std::vector<std::string> args = {"render", scene, "-o", out};
    args.insert(args.end(), small.begin(), small.end());
    return runTessera(args);
  };
  EXPECT_EQ(render(cornell, dir.file("c.exr")).exitCode, 0);
  for (const auto& [scene, out] :
       {std::pair{sky, dir.file("s.exr")}, std::pair{cornell, dir.file("c.png")}}) {
    const CommandResult r = render(scene, out);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("internal error: cannot load the OpenImageIO module"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(missing + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("No such file"), std::string::npos) << r.output;  // dlerror()
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace tessera::test
