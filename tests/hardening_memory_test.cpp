// The memory limit (label: hardening): `--max-memory` / TESSERA_MAX_MEMORY, the film and its
// output images estimated right after parsing, and images checked from their headers against
// the limit and against what the film and the images before them left of it. Each input that
// needs too much fails with exit 2 within seconds and under an address-space limit, naming the
// input and the memory it needs; inputs that fit render.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gltf_files.h"
#include "tessera/cli/cli_args.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/texturing/filter_modes.h"
#include "test_images.h"
#include "test_support.h"
#include "texturing/tests/png_test_bytes.h"

namespace tessera::test {
namespace {

constexpr RunLimits kLimits{20, 4096};  // seconds, MiB of address space

using tex::testing::truncatedPng;

std::string bytesOf(const std::vector<unsigned char>& v) {
  return {v.begin(), v.end()};
}

// A real n x n grey PNG.
std::string greyPng(const TempDir& dir, int n) {
  return bytesOf(makePng(dir, n, [](int x, int y) -> std::array<unsigned char, 3> {
    const auto v = static_cast<unsigned char>((x ^ y) & 0xFF);
    return {v, v, v};
  }));
}

// A small scene with a quad in view; `extra` adds top-level members (with a leading comma).
std::string sceneJson(int width, int height, const std::string& material = "",
                      const std::string& extra = "") {
  return R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "resolution": [)" +
         std::to_string(width) + ", " + std::to_string(height) +
         R"(]}, "render": {"spp": 1, "max_depth": 1},
    "shapes": [{"type": "quad")" +
         (material.empty() ? "" : R"(, "material": ")" + material + "\"") + "}]" + extra + "}";
}

// A scene whose quad uses image texture `file` (scene texture `name`): scene texture k of
// `names` reads files[k], or `file` when files is empty.
std::string texturedScene(const std::vector<std::string>& names, const std::string& file,
                          const std::vector<std::string>& files = {}) {
  std::string textures, materials;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& n = names[k];
    textures += (textures.empty() ? "" : ", ") + ("\"" + n + R"(": {"type": "image", "file": ")" +
                                                  (files.empty() ? file : files[k]) + "\"}");
    materials += (materials.empty() ? "" : ", ") +
                 ("\"m_" + n + R"(": {"type": "diffuse", "base_color": ")" + n + "\"}");
  }
  return sceneJson(16, 16, "m_" + names.front(),
                   R"(, "textures": {)" + textures + R"(}, "materials": {)" + materials + "}");
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expectContains(const std::string& output, const std::vector<std::string>& parts) {
  for (const std::string& p : parts) EXPECT_NE(output.find(p), std::string::npos) << output;
}

TEST(MemoryLimit, FilmOfTheLargestResolutionIsRefusedAtOnce) {
  // 32768 x 32768 is inside the documented range but needs 84 GiB of film.
  TempDir dir;
  const std::string scene = dir.write("big.json", sceneJson(32768, 32768));
  const LimitedResult r =
      runTesseraLimited({"render", scene, "-q", "-o", dir.file("o.exr")}, kLimits);
  ASSERT_FALSE(r.timedOut);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"big.json: camera.resolution: rendering 32768 x 32768 pixels",
                            "needs 84 GiB", "more than the memory limit"});
  EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
}

TEST(MemoryLimit, ResolutionFromTheCommandLineIsNamed) {
  TempDir dir;
  const std::string scene = dir.write("s.json", sceneJson(8, 8));
  const LimitedResult r = runTesseraLimited(
      {"render", scene, "--resolution", "32768x32768", "-q", "-o", dir.file("o.exr")}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"s.json: --resolution: rendering 32768 x 32768", "needs"});
}

TEST(MemoryLimit, FilmWithAovsAgainstAnExplicitLimit) {
  TempDir dir;
  const std::string aovs =
      R"(, "output": {"aovs": ["beauty", "albedo", "normal", "depth", "mask"]})";
  const std::string big = dir.write("aovs.json", sceneJson(2048, 2048, "", aovs));
  LimitedResult r = runTesseraLimited(
      {"render", big, "--max-memory", "64M", "-q", "-o", dir.file("o.exr")}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"aovs.json: camera.resolution: rendering 2048 x 2048 pixels",
                            "5 EXR layers written", "needs 336 MiB",
                            "memory limit of 64 MiB (set with --max-memory)"});
  // 512 x 512 needs 21 MiB of film: refused under 16 MiB, rendered under 24 MiB.
  const std::string small = dir.write("small.json", sceneJson(512, 512, "", aovs));
  r = runTesseraLimited({"render", small, "--max-memory", "16M", "-q", "-o", dir.file("o.exr")},
                        kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  const std::string stats = dir.file("stats.json");
  r = runTesseraLimited({"render", small, "--max-memory", "24M", "--stats-json", stats, "-q", "-o",
                         dir.file("o.exr")},
                        kLimits);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(stats);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("memory_limit_bytes").get<std::uint64_t>(), std::uint64_t{24} << 20);
  EXPECT_GT(j.at("peak_rss_bytes").get<std::uint64_t>(), std::uint64_t{20} << 20);
}

TEST(MemoryLimit, PreviewAndLodPngAreCounted) {
  TempDir dir;
  const std::string scene = dir.write("s.json", sceneJson(512, 512));
  // 21 MiB of film and a 1.5 MiB level-of-detail PNG: 22.5 MiB, more than 21 MiB.
  const LimitedResult r = runTesseraLimited({"render", scene, "--max-memory", "21M", "--lod-png",
                                             dir.file("lod.png"), "-q", "-o", dir.file("o.exr")},
                                            kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"a level-of-detail PNG written", "needs 22 MiB"});
}

TEST(MemoryLimit, SizesParse) {
  EXPECT_EQ(parseMemorySize("--max-memory", "1048576"), 1048576u);
  EXPECT_EQ(parseMemorySize("--max-memory", "64M"), std::uint64_t{64} << 20);
  EXPECT_EQ(parseMemorySize("--max-memory", "64m"), std::uint64_t{64} << 20);
  EXPECT_EQ(parseMemorySize("--max-memory", "8G"), std::uint64_t{8} << 30);
  EXPECT_EQ(parseMemorySize("--max-memory", "0.5GiB"), std::uint64_t{512} << 20);
  EXPECT_EQ(parseMemorySize("--max-memory", "2gb"), std::uint64_t{2} << 30);
  EXPECT_EQ(parseMemorySize("--max-memory", "1T"), std::uint64_t{1} << 40);
  EXPECT_EQ(parseMemorySize("--max-memory", "3KB"), 3072u);
  EXPECT_EQ(parseMemorySize("--max-memory", "7B"), 7u);
  const std::uint64_t half = parseMemorySize("--max-memory", "50%");
  EXPECT_NEAR(static_cast<double>(half), availableMemoryBytes() / 2.0, 1.0);
  for (const std::string v :
       {"0", "-1", "abc", "1.5", "12Q", "8GB!", "1.G", ".5G", "200%", "0%", "", " 8G", "1e9",
        "0x10", "99999999999T", "18446744073709551616", "16384P"}) {
    try {
      parseMemorySize("--max-memory", v);
      ADD_FAILURE() << "accepted '" << v << "'";
    } catch (const InputError& e) {
      expectContains(e.what(), {"--max-memory: expected a memory size", "'" + v + "'"});
    }
  }
  // A long value is echoed as an excerpt.
  try {
    parseMemorySize("--max-memory", std::string(5000, '7') + "X");
    ADD_FAILURE() << "accepted a 5000-digit value";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
  }
}

// A fake /proc/self/cgroup and cgroup mount: the lowest limit of the group and its ancestors
// counts, "max" and cgroup v1's "no limit" (2^63 rounded to a page) are none.
TEST(MemoryLimit, CgroupLimitsOfTheGroupAndItsAncestors) {
  TempDir dir;
  const auto limitFile = [&](const std::string& folder, const std::string& file,
                             const std::string& value) {
    std::filesystem::create_directories(dir.file("cg") + folder);
    std::ofstream(dir.file("cg") + folder + "/" + file) << value << "\n";
  };
  // cgroup v2: the job's step has no limit of its own, the job has 3 GiB, the root none.
  limitFile("/slurm/job_7/step_0", "memory.max", "max");
  limitFile("/slurm/job_7", "memory.max", "3221225472");
  limitFile("", "memory.max", "max");
  const std::string v2 = dir.write("cgroup-v2", "0::/slurm/job_7/step_0\n");
  EXPECT_EQ(cgroupMemoryLimitBytes(v2, dir.file("cg")), std::uint64_t{3} << 30);
  // cgroup v1: the memory controller's own hierarchy; a group path not visible in the mount (a
  // container) falls back to the mount's root.
  limitFile("/memory", "memory.limit_in_bytes", "1073741824");
  const std::string v1 = dir.write("cgroup-v1", "5:cpu,cpuacct:/x\n4:memory:/docker/abc\n");
  EXPECT_EQ(cgroupMemoryLimitBytes(v1, dir.file("cg")), std::uint64_t{1} << 30);
  limitFile("/memory", "memory.limit_in_bytes", "9223372036854771712");
  EXPECT_EQ(cgroupMemoryLimitBytes(v1, dir.file("cg")), 0u);
  // Missing or malformed files are no limit.
  EXPECT_EQ(cgroupMemoryLimitBytes(dir.file("absent"), dir.file("cg")), 0u);
  const std::string bad = dir.write("cgroup-bad", "garbage\n0::relative\n0::/../..\n");
  EXPECT_EQ(cgroupMemoryLimitBytes(bad, dir.file("cg")), 0u);
  // This machine: the limit is never above physical memory.
  EXPECT_LE(availableMemoryBytes(), physicalMemoryBytes());
}

TEST(MemoryLimit, BadValuesAreUsageErrors) {
  TempDir dir;
  const std::string scene = dir.write("s.json", sceneJson(8, 8));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", scene, "--max-memory", "12Q"},
        {"render", scene, "--max-memory"},
        {"compare-filters", scene, "--max-memory", "0"},
        {"texture", "compare", "--max-memory", "-3"}}) {
    const CommandResult r = runTessera(args);
    EXPECT_EQ(r.exitCode, 2) << args[0] << ": " << r.output;
    expectContains(r.output, {"--max-memory: "});
  }
  const CommandResult good =
      runTessera({"render", scene, "--max-memory", "0.5G", "-q", "-o", dir.file("o.exr")});
  EXPECT_EQ(good.exitCode, 0) << good.output;
}

// Sets an environment variable for the runs of one test (children inherit it).
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnvironment() { ::unsetenv(name_); }

 private:
  const char* name_;
};

TEST(MemoryLimit, EnvironmentVariableIsTheDefaultAndTheOptionWins) {
  TempDir dir;
  const std::string scene = dir.write("s.json", sceneJson(8, 8));  // 5 KiB of film
  {
    const ScopedEnvironment env("TESSERA_MAX_MEMORY", "1K");
    CommandResult r = runTessera({"render", scene, "-q", "-o", dir.file("o.exr")});
    EXPECT_EQ(r.exitCode, 2) << r.output;
    expectContains(r.output, {"camera.resolution", "memory limit of 1.0 KiB"});
    r = runTessera({"render", scene, "--max-memory", "1G", "-q", "-o", dir.file("o.exr")});
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
  {
    const ScopedEnvironment env("TESSERA_MAX_MEMORY", "plenty");
    const CommandResult r = runTessera({"render", scene, "-q", "-o", dir.file("o.exr")});
    EXPECT_EQ(r.exitCode, 2) << r.output;
    expectContains(r.output, {"TESSERA_MAX_MEMORY: expected a memory size", "'plenty'"});
  }
}

TEST(ImageLimits, TruncatedPngClaimingAHugeImageFailsFromItsHeader) {
  // 60000 x 60000 RGBA would be 54 GiB of float texels; the file is 60 bytes.
  TempDir dir;
  std::ofstream(dir.file("huge.png"), std::ios::binary) << truncatedPng(60000, 60000);
  std::ofstream(dir.file("wide.png"), std::ios::binary) << truncatedPng(70000, 8);
  for (const std::string file : {"huge.png", "wide.png"}) {
    const std::string scene = dir.write("s.json", texturedScene({"t"}, file));
    const LimitedResult r =
        runTesseraLimited({"render", scene, "-q", "-o", dir.file("o.exr")}, kLimits);
    ASSERT_FALSE(r.timedOut) << file;
    EXPECT_EQ(r.exitCode, 2) << r.output;
    expectContains(r.output, {"s.json: textures.t.file: ", file + ": the image ("});
  }
}

TEST(ImageLimits, HugeHeaderWithinTheTexelLimitMeetsTheMemoryLimit) {
  // 16000 x 16000 16-bit RGBA passes the size limits but needs about 4.7 GiB to load: the
  // default limit under a 4 GiB address space (3/4 of it) refuses it before a pixel is read.
  TempDir dir;
  std::ofstream(dir.file("big.png"), std::ios::binary) << truncatedPng(16000, 16000, 16);
  const std::string scene = dir.write("s.json", texturedScene({"t"}, "big.png"));
  const LimitedResult r =
      runTesseraLimited({"render", scene, "-q", "-o", dir.file("o.exr")}, kLimits);
  ASSERT_FALSE(r.timedOut);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(
      r.output,
      {"textures.t.file", "big.png: the image (16000 x 16000, 4 channels) needs", "memory budget"});
}

TEST(ImageLimits, TextureThatFitsButNotTheLimit) {
  // 512 x 512 8-bit RGB needs about 2.0 MiB to load (stored as 8-bit).
  TempDir dir;
  std::ofstream(dir.file("grey.png"), std::ios::binary) << greyPng(dir, 512);
  const std::string scene = dir.write("s.json", texturedScene({"wood"}, "grey.png"));
  LimitedResult r = runTesseraLimited(
      {"render", scene, "--max-memory", "1M", "-q", "-o", dir.file("o.exr")}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"s.json: textures.wood.file: ",
                            "grey.png: the image (512 x 512, 3 channels) needs",
                            "the memory limit of 1.0 MiB (set with --max-memory)"});
  r = runTesseraLimited({"render", scene, "--max-memory", "8M", "-q", "-o", dir.file("o.exr")},
                        kLimits);
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(ImageLimits, ManyTexturesFailWithTheirTotal) {
  // Each 512 x 512 8-bit RGB image needs about 2.0 MiB to load and keeps 1.0 MiB: six of them
  // do not fit in 6 MiB, though each one alone does.
  TempDir dir;
  std::ofstream(dir.file("grey.png"), std::ios::binary) << greyPng(dir, 512);
  const std::string scene =
      dir.write("s.json", texturedScene({"t0", "t1", "t2", "t3", "t4", "t5"}, "grey.png"));
  const LimitedResult r = runTesseraLimited(
      {"render", scene, "--max-memory", "6M", "-q", "-o", dir.file("o.exr")}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"s.json: textures.t", "of images loaded before", "for the film"});
  EXPECT_EQ(r.output.find("textures.t0.file"), std::string::npos) << r.output;
}

// Images are decoded several at a time ahead of the builder (with more than one thread), each
// within a share of the budget; which image fails, and how, is still what loading them one
// after another gives, and a scene that fits renders the same image whatever the threads.
TEST(ImageLimits, DecodingAheadChangesNeitherTheFailureNorTheImage) {
  TempDir dir;
  const std::string png = greyPng(dir, 512);
  std::vector<std::string> names, files;
  for (const char* k : {"0", "1", "2", "3", "4", "5"}) {
    names.push_back(std::string("t") + k);
    files.push_back(std::string("grey") + k + ".png");  // six images, not one six times
    std::ofstream(dir.file(files.back()), std::ios::binary) << png;
  }
  const std::string scene = dir.write("s.json", texturedScene(names, "", files));
  const auto run = [&](const char* memory, const char* threads, const std::string& out) {
    return runTesseraLimited(
        {"render", scene, "--max-memory", memory, "--threads", threads, "-q", "-o", dir.file(out)},
        kLimits);
  };
  const LimitedResult one = run("6M", "1", "a.exr"), two = run("6M", "2", "b.exr");
  EXPECT_EQ(one.exitCode, 2) << one.output;
  EXPECT_EQ(two.exitCode, 2) << two.output;
  EXPECT_EQ(one.output, two.output);
  // 8 MiB: the images fit one after another, but some loads ahead get a share under the
  // 2.0 MiB a load needs and are loaded again in their turn; 64 MiB: all are decoded ahead.
  for (const char* memory : {"8M", "64M"}) {
    const LimitedResult a = run(memory, "1", "a.exr"), b = run(memory, "2", "b.exr");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_EQ(fileBytes(dir.file("a.exr")), fileBytes(dir.file("b.exr"))) << memory;
  }
}

TEST(ImageLimits, EnvironmentMapWithinTheLimit) {
  TempDir dir;
  std::ofstream(dir.file("sky.png"), std::ios::binary) << greyPng(dir, 512);
  const std::string scene = dir.write(
      "s.json",
      sceneJson(16, 16, "", R"(, "lights": [{"type": "environment", "file": "sky.png"}])"));
  const LimitedResult r = runTesseraLimited(
      {"render", scene, "--max-memory", "1M", "-q", "-o", dir.file("o.exr")}, kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"s.json: lights[0].file: ", "sky.png: the image (512 x 512"});
}

TEST(ImageLimits, EmbeddedGltfImages) {
  TempDir dir;
  TexturedQuad quad;
  quad.textures = {R"({"source": 0})"};
  quad.materials = {
      R"({"name": "m0", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})"};
  const std::string truncated = truncatedPng(60000, 60000);
  quad.images = {std::vector<unsigned char>(truncated.begin(), truncated.end())};
  quad.write(dir.path(), "huge", ImageSource::BufferView);
  const std::string grey = greyPng(dir, 512);
  quad.images = {std::vector<unsigned char>(grey.begin(), grey.end())};
  quad.write(dir.path(), "grey", ImageSource::BufferView);
  const std::string mesh =
      R"({"camera": {"resolution": [16, 16]}, "shapes": [{"type": "mesh", "file": ")";
  LimitedResult r = runTesseraLimited(
      {"render", dir.write("a.json", mesh + "huge.glb\"}]}"), "-q", "-o", dir.file("o.exr")},
      kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"a.json: shapes[0]", "the image (60000 x 60000)"});
  r = runTesseraLimited({"render", dir.write("b.json", mesh + "grey.glb\"}]}"), "--max-memory",
                         "1M", "-q", "-o", dir.file("o.exr")},
                        kLimits);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"b.json: shapes[0]", "the image (512 x 512", "memory budget"});
}

TEST(MemoryLimit, CompareFiltersCountsItsFilms) {
  TempDir dir;
  const std::string scene = dir.write("s.json", sceneJson(8, 8));
  const LimitedResult r = runTesseraLimited(
      {"compare-filters", scene, "--resolution", "4096x4096", "--out", dir.file("out"), "-q"},
      kLimits);
  ASSERT_FALSE(r.timedOut);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  const std::string filters = std::to_string(tex::allFilterModes().size());
  expectContains(
      r.output,
      {"s.json: --resolution: comparing " + filters + " filters at 4096 x 4096 pixels", "needs"});
}

TEST(MemoryLimit, TextureCompareLoadsWithinTheLimit) {
  TempDir dir;
  std::ofstream(dir.file("grey.png"), std::ios::binary) << greyPng(dir, 512);
  CommandResult r = runTessera({"texture", "compare", "--texture", dir.file("grey.png"),
                                "--max-memory", "1M", "--lookups", "100"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"grey.png: the image (512 x 512", "memory budget of 1.0 MiB"});
  std::ofstream(dir.file("huge.png"), std::ios::binary) << truncatedPng(60000, 60000);
  r = runTessera({"texture", "compare", "--texture", dir.file("huge.png"), "--lookups", "100"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  expectContains(r.output, {"huge.png: the image (60000 x 60000)"});
}

}  // namespace
}  // namespace tessera::test
