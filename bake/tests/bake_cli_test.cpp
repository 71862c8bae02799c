// `tessera bake` through the binary (label bake): maps written with a --json summary, and bad
// input (unknown map or shape, a shape without UVs, resolution out of range, an unwritable
// output directory) exits 2 naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.h"

namespace tessera::test {
namespace {

// A quad under a box, and a triangle from an OBJ without UVs.
std::string writeScene(const TempDir& dir) {
  dir.write("no-uvs.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 3 2\n");
  return dir.write("bake.json", R"({
    "shapes": [
      {"type": "quad", "transform": {"scale": 4}},
      {"type": "box", "transform": {"position": [0, 0.75, 0]}},
      {"type": "mesh", "file": "no-uvs.obj"}
    ]})");
}

std::vector<std::string> bakeArgs(const std::string& scene, const std::string& out,
                                  std::vector<std::string> extra) {
  std::vector<std::string> args = {"bake", scene, "-o", out, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(BakeCommand, WritesEveryMapAndAJsonSummary) {
  TempDir dir;
  const std::string scene = writeScene(dir);
  const CommandResult r =
      runTessera(bakeArgs(scene, dir.file("maps"),
                          {"--shape", "quad", "--maps", "ao,albedo,normal,position", "--resolution",
                           "16", "--rays", "4", "--padding", "2", "--json"}));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* f : {"ao.png", "albedo.png", "normal.png", "position.png"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("maps/") + f))) << f;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["covered_texels"], 256);
  EXPECT_EQ(j["shape"], "shapes[0]");
  ASSERT_EQ(j["maps"].size(), 4u);
  EXPECT_EQ(j["maps"][0]["map"], "ao");
  EXPECT_GT(j["maps"][0]["texels_per_s"].get<double>(), 0.0);

  const CommandResult exr = runTessera(
      bakeArgs(scene, dir.file("exr"),
               {"--shape", "1", "--maps", "ao", "--resolution", "8", "--format", "exr"}));
  ASSERT_EQ(exr.exitCode, 0) << exr.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("exr/ao.exr")));
  EXPECT_NE(exr.output.find("overlapping UVs"), std::string::npos)
      << "the box maps each face to the whole square: " << exr.output;
}

TEST(BakeCommand, HelpListsEveryMap) {
  const CommandResult r = runTessera({"bake", "--help"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"ao", "cavity", "curvature", "albedo", "roughness", "metallic", "normal",
                           "height", "position", "object_normal"})
    EXPECT_NE(r.output.find(std::string("    ") + name + " "), std::string::npos) << name;
  EXPECT_NE(runTessera({"--help"}).output.find("bake SCENE.json"), std::string::npos);
}

TEST(BakeCommand, BadInputExitsTwoNamingIt) {
  TempDir dir;
  const std::string scene = writeScene(dir);
  const std::string out = dir.file("maps");
  struct Case {
    std::vector<std::string> extra;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--shape", "0", "--maps", "ao,glossiness"}, "unknown map 'glossiness'"},
      {{"--shape", "teapot", "--maps", "ao"}, "unknown shape 'teapot'"},
      {{"--shape", "no-uvs", "--maps", "ao"}, "shapes[2]: the shape has no UVs"},
      {{"--shape", "0", "--maps", "ao", "--resolution", "0"}, "--resolution"},
      {{"--shape", "0", "--maps", "ao", "--resolution", "99999"}, "--resolution"},
      {{"--shape", "0", "--maps", "ao", "--rays", "300"}, "--rays"},
      {{"--shape", "0", "--maps", "ao", "--format", "tga"}, "unknown format 'tga'"},
      {{"--shape", "0", "--maps", "ao", "--from", "0"}, "--from"},
      {{"--maps", "ao"}, "--shape"},
  };
  for (const Case& c : cases) {
    const CommandResult r = runTessera(bakeArgs(scene, out, c.extra));
    EXPECT_EQ(r.exitCode, 2) << c.message << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  }
  dir.write("file", "");
  const CommandResult r =
      runTessera(bakeArgs(scene, dir.file("file/maps"), {"--shape", "0", "--maps", "ao"}));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("file/maps"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tessera::test
