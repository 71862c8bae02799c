// `tessera bake`: options, the scenes (tessera::bake buildBakeScenes), the bake with the render
// command's progress reporter, the map files and the --json summary.
#include "tessera/cli/bake_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "tessera/bake/bake.h"
#include "tessera/bake/bake_output.h"
#include "tessera/bake/bake_scene.h"
#include "tessera/cli/cli_args.h"
#include "tessera/cli/progress_reporter.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {

namespace {

struct BakeOptions {
  std::string scenePath, shape, from, outputDir;
  std::vector<bake::BakeMapKind> maps;
  bake::BakeSettings settings;
  bake::MapFileFormat format = bake::MapFileFormat::Png8;
  std::optional<std::string> maxMemory;
  bool json = false, quiet = false;
};

float parseFloatOption(const std::string& flag, const std::string& v, float lo, float hi) {
  char* end = nullptr;
  const float f = std::strtof(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(f) || f < lo || f > hi)
    throw InputError(flag + ": expected a number in " + excerptForMessage(std::to_string(lo)) +
                     ".." + excerptForMessage(std::to_string(hi)) + ", got '" +
                     excerptForMessage(v) + "'");
  return f;
}

std::vector<bake::BakeMapKind> parseMapList(const std::string& list) {
  std::vector<bake::BakeMapKind> maps;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    bake::BakeMapKind k;
    if (!bake::parseBakeMap(name, k))
      throw InputError("--maps: unknown map '" + excerptForMessage(name) + "' (expected " +
                       bake::bakeMapNames() + ")");
    if (std::find(maps.begin(), maps.end(), k) == maps.end()) maps.push_back(k);
    start = comma + 1;
  }
  return maps;
}

// One option with a value; false if `a` is not one of them.
bool parseValueOption(const std::string& a, const std::string& v, BakeOptions& o) {
  bake::BakeSettings& s = o.settings;
  auto integer = [&](long long lo, long long hi) { return parseIntegerOption(a, v, lo, hi); };
  if (a == "-o" || a == "--output") {
    o.outputDir = v;
  } else if (a == "--shape") {
    o.shape = v;
  } else if (a == "--from") {
    o.from = v;
  } else if (a == "--maps") {
    o.maps = parseMapList(v);
  } else if (a == "--resolution") {
    s.resolution = static_cast<int>(integer(1, bake::kMaxBakeResolution));
  } else if (a == "--padding") {
    s.padding = static_cast<int>(integer(0, 4096));
  } else if (a == "--seed") {
    s.seed = static_cast<std::uint64_t>(integer(0, 1ll << 53));
  } else if (a == "--threads") {
    s.threads = static_cast<int>(integer(0, 4096));
  } else if (a == "--rays") {
    s.aoRays = static_cast<int>(integer(1, 256));
  } else if (a == "--ao-radius") {
    s.aoRadius = parseFloatOption(a, v, 1e-6f, 1e9f);
  } else if (a == "--cage") {
    s.cage = parseFloatOption(a, v, 1e-9f, 1e9f);
  } else if (a == "--curvature-scale") {
    s.curvatureScale = parseFloatOption(a, v, -1e9f, 1e9f);
  } else if (a == "--max-memory") {
    o.maxMemory = v;
  } else if (a == "--format") {
    if (!bake::parseMapFileFormat(v, o.format))
      throw InputError("--format: unknown format '" + excerptForMessage(v) +
                       "' (expected png, png16 or exr)");
  } else {
    return false;
  }
  return true;
}

// The options parseValueOption takes.
constexpr std::array<std::string_view, 15> kValueOptions = {
    "-o",      "--output",  "--shape", "--from",      "--maps", "--resolution",      "--padding",
    "--seed",  "--threads", "--rays",  "--ao-radius", "--cage", "--curvature-scale", "--max-memory",
    "--format"};

BakeOptions parseOptions(const std::vector<std::string>& args) {
  BakeOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      o.json = true;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      const bool known =
          std::find(kValueOptions.begin(), kValueOptions.end(), a) != kValueOptions.end();
      if (!known)
        throw InputError("unknown option '" + excerptForMessage(a) + "' (see tessera bake --help)");
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      if (!parseValueOption(a, args[i + 1], o))
        throw InputError("unknown option '" + excerptForMessage(a) + "' (see tessera bake --help)");
      ++i;
    } else if (o.scenePath.empty()) {
      o.scenePath = a;
    } else {
      throw InputError("more than one scene given: '" + excerptForMessage(o.scenePath) + "' and '" +
                       excerptForMessage(a) + "'");
    }
  }
  if (o.scenePath.empty()) throw InputError("bake: no scene given (tessera bake --help)");
  if (o.shape.empty()) throw InputError("--shape: which shape to bake is required");
  if (o.maps.empty())
    throw InputError("--maps: the maps to bake are required (" + bake::bakeMapNames() + ")");
  if (o.outputDir.empty()) throw InputError("-o: the output directory is required");
  return o;
}

// The output directory (created if missing) and every map file in it, checked before the bake.
std::vector<std::string> prepareOutputs(const BakeOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.outputDir, ec);
  if (ec || !std::filesystem::is_directory(o.outputDir))
    throw InputError(excerptForMessage(o.outputDir) + ": cannot create the output directory" +
                     (ec ? " (" + ec.message() + ")" : ""));
  std::vector<std::string> paths;
  for (bake::BakeMapKind k : o.maps) {
    paths.push_back((std::filesystem::path(o.outputDir) / bake::mapFileName(k, o.format)).string());
    checkImageOutputPath(paths.back());
  }
  return paths;
}

nlohmann::json summary(const BakeOptions& o, const Scene& scene, int shape,
                       const bake::BakeResult& r, const std::vector<std::string>& paths,
                       bool highPoly) {
  nlohmann::json maps = nlohmann::json::array();
  for (std::size_t i = 0; i < r.maps.size(); ++i) {
    const bake::BakedMap& m = r.maps[i];
    maps.push_back({{"map", bake::bakeMapInfo(m.kind).name},
                    {"file", paths[i]},
                    {"seconds", m.seconds},
                    {"pass", m.pass},
                    {"texels_per_s", m.seconds > 0 ? r.coveredTexels / m.seconds : 0.0}});
  }
  return {{"scene", o.scenePath},
          {"shape", scene.shapes[shape].jsonPath},
          {"resolution", r.resolution},
          {"texels", static_cast<std::uint64_t>(r.resolution) * r.resolution},
          {"covered_texels", r.coveredTexels},
          {"padded_texels", r.paddedTexels},
          {"overlapping_texels", r.overlappingTexels},
          {"skipped_triangles", r.skippedTriangles},
          {"padding", o.settings.padding},
          {"rays", o.settings.aoRays},
          {"ao_radius", o.settings.aoRadius},
          {"seed", o.settings.seed},
          {"high_poly", highPoly},
          {"cage", r.cage},
          {"bounds_min", {r.boundsMin.x, r.boundsMin.y, r.boundsMin.z}},
          {"bounds_max", {r.boundsMax.x, r.boundsMax.y, r.boundsMax.z}},
          {"raster_seconds", r.rasterSeconds},
          {"maps", maps}};
}

}  // namespace

void printBakeUsage(std::FILE* out) {
  std::string maps;
  for (const bake::BakeMapInfo& m : bake::kBakeMaps) {
    std::string name = "    " + std::string(m.name);
    name.resize(std::max<std::size_t>(name.size() + 1, 19), ' ');
    maps += name + std::string(m.help) + "\n";
  }
  std::fprintf(
      out,
      "usage: tessera bake SCENE.json --shape NAME --maps LIST -o DIR [options]\n"
      "  Bakes maps of one shape's surface into its UV space (docs/baking.md): one image per\n"
      "  map, DIR/<map>.png (or .exr).\n"
      "  --shape NAME           the shape: its index, JSON path (shapes[2]), or its mesh\n"
      "                         file's name / built-in type when only one shape has it\n"
      "  --maps LIST            comma-separated, of:\n"
      "%s"
      "  --resolution N         map side in texels (default 1024, 1..%d)\n"
      "  -o, --output DIR       output directory (created if missing)\n"
      "  --format F             png (8-bit, default), png16 or exr (float, unclamped)\n"
      "  --from SHAPE           high-poly source for normal and height (default: the shape's\n"
      "                         own subdivided and displaced surface, if it is subdivided)\n"
      "  --cage D               high-poly search distance along the normal, both ways\n"
      "                         (default 2%% of the shape's bounding-box diagonal)\n"
      "  --padding N            texels padded past the UV islands' borders (default 4)\n"
      "  --rays N               ambient-occlusion rays per texel (1..256, default 16)\n"
      "  --ao-radius R          ambient-occlusion radius (default 1)\n"
      "  --curvature-scale S    cavity / curvature scale (default 1)\n"
      "  --seed S               random seed (default 0)\n"
      "  --threads N            worker threads (0 = all cores)\n"
      "  --json                 print a JSON summary (texels, per-map seconds, texels/s)\n"
      "%s"
      "  -q, --quiet            no progress output\n"
      "exit status: 0 written, 2 bad input or output path, 1 internal error\n",
      maps.c_str(), bake::kMaxBakeResolution, maxMemoryHelp().c_str());
}

int runBakeCommand(const std::vector<std::string>& args) {
  if (asksForHelp(args)) {
    printBakeUsage(stdout);
    return 0;
  }
  const BakeOptions o = parseOptions(args);
  applyMemoryLimit(o.maxMemory);
  std::error_code ec;
  if (!std::filesystem::exists(o.scenePath, ec))
    throw InputError(excerptForMessage(o.scenePath) + ": scene file not found");
  const SceneDesc desc = parseSceneFile(o.scenePath);
  const int shape = bake::findShape(desc, o.shape, "--shape");
  const int from = o.from.empty() ? -1 : bake::findShape(desc, o.from, "--from");
  const std::vector<std::string> paths = prepareOutputs(o);

  bake::BakeScenes scenes = bake::buildBakeScenes(desc, shape, from, tex::FilterOptions{});
  bake::BakeRequest request;
  request.scene = &scenes.scene;
  request.shape = scenes.shape;
  request.objectToWorld = scenes.objectToWorld;
  request.highPoly.scene = scenes.highPoly.get();
  request.maps = o.maps;
  request.settings = o.settings;
  if (!o.quiet) {
    std::fprintf(stderr, "baking %zu map%s of %s at %dx%d%s\n", o.maps.size(),
                 o.maps.size() == 1 ? "" : "s", desc.shapes[shape].jsonPath.c_str(),
                 o.settings.resolution, o.settings.resolution,
                 scenes.highPoly ? " (with a high-poly source)" : "");
  }
  ProgressReporter progress("bake", !o.quiet);
  const bake::BakeResult result = bake::bakeShape(request, [&](double f) { progress.update(f); });
  progress.finish();
  if (result.overlappingTexels > 0)
    std::fprintf(stderr,
                 "tessera: warning: %s: %llu texels are covered by overlapping UVs (the first "
                 "triangle's value kept)\n",
                 desc.shapes[shape].jsonPath.c_str(),
                 static_cast<unsigned long long>(result.overlappingTexels));
  if (result.skippedTriangles > 0)
    std::fprintf(stderr,
                 "tessera: warning: %s: %llu triangles with UVs outside [-64, 64] skipped\n",
                 desc.shapes[shape].jsonPath.c_str(),
                 static_cast<unsigned long long>(result.skippedTriangles));
  for (std::size_t i = 0; i < result.maps.size(); ++i)
    bake::writeBakedMap(paths[i], result.maps[i], result.resolution, o.format);
  if (o.json) {
    std::printf("%s\n",
                summary(o, scenes.scene, scenes.shape, result, paths, scenes.highPoly != nullptr)
                    .dump(2)
                    .c_str());
  }
  if (!o.quiet) {
    std::fprintf(stderr, "wrote %zu map%s to %s (%llu texels covered, %llu padded)\n",
                 result.maps.size(), result.maps.size() == 1 ? "" : "s", o.outputDir.c_str(),
                 static_cast<unsigned long long>(result.coveredTexels),
                 static_cast<unsigned long long>(result.paddedTexels));
  }
  return 0;
}

}  // namespace tessera
