#include "tessera/cli/render_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "tessera/cli/cli_args.h"
#include "tessera/cli/default_scene.h"
#include "tessera/cli/progress_reporter.h"
#include "tessera/cli/render_interrupt.h"
#include "tessera/cli/render_partial.h"
#include "tessera/cli/render_stats_json.h"
#include "tessera/cli/version.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/io/partial_exr.h"
#include "tessera/renderer/render/memory_estimate.h"
#include "tessera/renderer/render/pixel_rect.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/gltf_scene_import.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_limits.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {

namespace {

// Exit status of a render stopped by --time-limit (EX_TEMPFAIL: resume it with --resume).
constexpr int kExitTimeLimit = 75;

struct RenderOptions {
  std::string scenePath;  // empty = the embedded default scene
  std::string output;
  std::optional<int> spp, threads, maxDepth, width, height;
  std::optional<uint64_t> seed;
  std::string statsJson;
  std::string filter;
  std::optional<SamplerKind> sampler;
  std::optional<PixelRect> region;                   // --region
  std::optional<SampleRange> sampleRange;            // --sample-range
  std::optional<RenderPart> samplePart, regionPart;  // --sample-part, --region-part K/N
  bool partial = false;                              // --partial, or implied by --sample-range
  std::string resume;                                // --resume STATE
  double timeLimit = 0.0;                            // --time-limit seconds; 0 = none
  // The arguments that decide the image (all but --resume, --time-limit, --threads, --quiet),
  // recorded in partial EXRs for --resume.
  std::vector<std::string> recorded;
  std::string lodPng;
  std::string camera;  // --camera: a glTF camera's name or index; empty = the scene's camera
  std::optional<std::string> maxMemory;       // --max-memory, as given
  std::optional<std::uint64_t> textureCache;  // --texture-cache, in bytes
  bool preview = false;
  bool quiet = false;
  float exposure = 0.0f;
};

RenderOptions parseOptions(const std::vector<std::string>& args) {
  RenderOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    const std::size_t first = i;
    const bool record =
        a != "--resume" && a != "--time-limit" && a != "--threads" && a != "-q" && a != "--quiet";
    if (record) o.recorded.push_back(a);
    if (a == "--sample-range") {
      o.sampleRange = parseSampleRange(value(), a);
    } else if (a == "--partial") {
      o.partial = true;
    } else if (a == "--resume") {
      o.resume = value();
    } else if (a == "--time-limit") {
      o.timeLimit = static_cast<double>(parseIntegerOption(a, value(), 1, 1ll << 31));
    } else if (a == "-o" || a == "--output") {
      o.output = value();
    } else if (a == "--spp") {
      o.spp = static_cast<int>(parseIntegerOption(a, value(), 1, 1 << 20));
    } else if (a == "--threads") {
      o.threads = static_cast<int>(parseIntegerOption(a, value(), 0, 4096));
    } else if (a == "--seed") {
      o.seed = static_cast<uint64_t>(parseIntegerOption(a, value(), 0, (1ll << 53)));
    } else if (a == "--max-depth") {
      o.maxDepth = static_cast<int>(parseIntegerOption(a, value(), 1, 1024));
    } else if (a == "--resolution") {
      const std::string v = value();
      const auto x = v.find('x');
      if (x == std::string::npos)
        throw InputError("--resolution: expected WxH, got '" + excerptForMessage(v) + "'");
      o.width = static_cast<int>(parseIntegerOption(a, v.substr(0, x), 1, 32768));
      o.height = static_cast<int>(parseIntegerOption(a, v.substr(x + 1), 1, 32768));
    } else if (a == "--region") {
      o.region = parseRegion(value(), "--region");
    } else if (a == "--sample-part" || a == "--region-part") {
      (a == "--sample-part" ? o.samplePart : o.regionPart) = parseRenderPart(value(), a);
    } else if (a == "--stats-json") {
      o.statsJson = value();
    } else if (a == "--filter") {
      o.filter = value();
      tex::FilterMode m;
      if (!tex::parseFilterMode(o.filter, m))
        throw InputError("--filter: unknown filter '" + excerptForMessage(o.filter) + "'");
    } else if (a == "--sampler") {
      const std::string v = value();
      SamplerKind kind;
      if (!parseSamplerKind(v, kind))
        throw InputError("--sampler: unknown sampler '" + excerptForMessage(v) + "' (expected " +
                         samplerKindNames() + ")");
      o.sampler = kind;
    } else if (a == "--exposure") {
      const std::string v = value();
      char* end = nullptr;
      o.exposure = std::strtof(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(o.exposure) ||
          std::abs(o.exposure) > 30.0f) {
        throw InputError("--exposure: expected a number of stops in -30..30, got '" +
                         excerptForMessage(v) + "'");
      }
    } else if (a == "--camera") {
      o.camera = value();
      if (o.camera.empty()) throw InputError("--camera: expected a camera name or index");
    } else if (a == "--lod-png") {
      o.lodPng = value();
    } else if (a == "--max-memory") {
      o.maxMemory = value();
    } else if (a == "--texture-cache") {
      o.textureCache = parseMemorySize(a, value());
    } else if (a == "--preview") {
      o.preview = true;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option '" + excerptForMessage(a) + "' (see tessera render --help)");
    } else if (o.scenePath.empty()) {
      o.scenePath = a;
    } else {
      throw InputError("more than one scene given: '" + excerptForMessage(o.scenePath) + "' and '" +
                       excerptForMessage(a) + "'");
    }
    if (record && i > first) o.recorded.push_back(args[i]);  // the option's value
  }
  if (o.sampleRange || o.samplePart || o.regionPart) o.partial = true;
  return o;
}

SceneDesc loadDesc(const RenderOptions& o) {
  if (o.scenePath.empty())
    return parseScene(parseJsonText(kDefaultSceneJson, "(default scene)"), "(default scene)", "");
  const std::string name = excerptForMessage(o.scenePath);
  if (o.scenePath.size() > kMaxPathBytes)
    throw InputError(name + ": the path is longer than " + std::to_string(kMaxPathBytes) +
                     " bytes");
  std::error_code ec;  // an unusable name (ENAMETOOLONG, ...) is not found: exit 2
  if (!std::filesystem::exists(o.scenePath, ec))
    throw InputError(name + ": scene file not found" + (ec ? " (" + ec.message() + ")" : ""));
  // A glTF file on its own: its camera and lights, or a default view and lighting around it.
  if (isGltfPath(o.scenePath)) return gltfViewerScene(o.scenePath, o.camera);
  return parseSceneFile(o.scenePath);
}

void applyOverrides(const RenderOptions& o, SceneDesc& d) {
  if (o.spp) d.render.spp = *o.spp;
  if (o.threads) d.render.threads = *o.threads;
  if (o.seed) d.render.seed = *o.seed;
  if (o.maxDepth) d.render.maxDepth = *o.maxDepth;
  if (o.sampler) d.render.sampler = *o.sampler;
  if (o.textureCache) d.render.textureCacheBytes = *o.textureCache;
  if (o.width) {
    d.camera.width = *o.width;
    d.camera.height = *o.height;
  }
  if (o.region) d.render.region = *o.region;
  if (o.regionPart) {  // rows K H / N .. (K + 1) H / N of the frame (of --region if given)
    const PixelRect r = d.render.region.value_or(PixelRect::frame(d.camera.width, d.camera.height));
    const SampleRange rows = o.regionPart->of(r.y0, r.y1);
    if (rows.count() <= 0) throw InputError("--region-part: more parts than rows");
    d.render.region = PixelRect{r.x0, rows.first, r.x1, rows.end};
  }
  // The region against the final frame (the scene's was checked against its own resolution).
  if (d.render.region) {
    checkRegionInFrame(*d.render.region, d.camera.width, d.camera.height,
                       o.region ? std::string("--region") : d.fileName + ": render.region",
                       o.width ? "--resolution" : "camera.resolution");
  }
  // A glTF file rendered on its own took its --camera already (gltfViewerScene).
  if (!o.camera.empty() && !isGltfPath(o.scenePath)) selectGltfCamera(d, o.camera);
}

std::string outputPath(const RenderOptions& o, const SceneDesc& d) {
  if (!o.output.empty()) return o.output;
  if (!d.output.path.empty()) return d.output.path;
  if (o.scenePath.empty()) return "tessera-default.exr";
  return std::filesystem::path(o.scenePath).stem().string() + ".exr";
}

std::string previewPath(const std::string& out) {
  return std::filesystem::path(out).replace_extension(".png").string();
}

// Every file the command will write, checked before any work so that a bad path fails at once
// (exit 2) rather than after the whole render.
// A PNG is written through the OpenImageIO module: checking its path loads the module now.
void checkOutputs(const RenderOptions& o, const std::string& out, const std::string& ext) {
  if (o.partial && (ext != ".exr" || o.preview || !o.lodPng.empty()))
    throw InputError(
        "--partial / --sample-range: the output is a partial EXR (.exr), without "
        "--preview or --lod-png");
  if (ext != ".exr" && ext != ".png") {
    checkOutputPath(out);
    throw InputError(excerptForMessage(out) + ": output must end in .exr or .png");
  }
  if (ext == ".png") checkImageOutputPath(out);
  if (ext == ".exr") checkOutputPath(out);
  if (o.preview && ext == ".exr") checkImageOutputPath(previewPath(out));
  if (!o.statsJson.empty()) checkOutputPath(o.statsJson);
  if (!o.lodPng.empty()) checkImageOutputPath(o.lodPng);
}

// The film and the output images against the memory limit, before the scene is built.
void checkRenderMemory(const RenderOptions& o, const SceneDesc& desc, const std::string& ext) {
  OutputImages images;
  if (ext == ".exr") {
    images.exrLayers = desc.output.aovs;
    images.half = desc.output.half;
  }
  images.previewPng = ext == ".png" || o.preview;
  images.lodPng = !o.lodPng.empty();
  const char* source = o.region                         ? "--region"
                       : desc.render.region.has_value() ? "render.region"
                       : o.width                        ? "--resolution"
                                                        : "camera.resolution";
  requireRenderMemory(desc, images, source);
}

void writeOutputs(const RenderOptions& o, const std::string& out, const Scene& scene,
                  const Film& film, const RenderStats& stats, const tex::FilterOptions& filter,
                  uint64_t memoryLimitBytes) {
  const ImageAttributes attributes{stats.interrupted, stats.spp, stats.sppRequested};
  if (extensionOf(out) == ".png") {
    writePreviewPng(out, film, o.exposure, attributes);
  } else {
    writeExr(out, film, scene.output.aovs, scene.output.half, attributes, stats.threads);
    if (o.preview) writePreviewPng(previewPath(out), film, o.exposure, attributes);
  }
  if (!o.statsJson.empty()) writeRenderStats(o.statsJson, stats, memoryLimitBytes, scene);
  if (!o.lodPng.empty()) {
    // Colour scale: MIP levels 0 .. the highest level any pixel uses (at least 1).
    float maxLevel = 1.0f;
    for (float l : film.plane(Aov::MipLevel)) maxLevel = std::max(maxLevel, l);
    writeLodPng(o.lodPng, film, maxLevel, filter.maxAnisotropy, attributes);
  }
}

// The --sampler lines of --help: one per sampler kind.
std::string samplerHelp() {
  std::string text;
  for (const SamplerKindInfo& s : kSamplerKinds) {
    std::string name = std::string("    ") + s.name;
    name.resize(std::max<std::size_t>(name.size() + 1, 27), ' ');
    text += name + s.help + "\n";
  }
  return text;
}

}  // namespace

void printRenderUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: tessera render [SCENE.json | MODEL.glb | MODEL.gltf] [options]\n"
      "  Renders SCENE.json (or the embedded default scene) to a multi-layer EXR. A glTF\n"
      "  file renders on its own: its camera (else a view framing it) and its lights (else\n"
      "  a sky and a sun).\n"
      "  -o, --output FILE      output .exr (or .png); default: the scene's output.path,\n"
      "                         else SCENE.exr (tessera-default.exr for the default scene)\n"
      "  --spp N                samples per pixel\n"
      "  --threads N            worker threads (0 = all cores)\n"
      "  --seed S               random seed\n"
      "  --sampler NAME         random numbers of the paths:\n"
      "%s"
      "  --resolution WxH       image size\n"
      "  --region X0,Y0,X1,Y1   render only pixels X0 <= x < X1, Y0 <= y < Y1 of the frame\n"
      "                         (origin top-left; overrides render.region): each exactly as in\n"
      "                         the whole frame; an EXR keeps the frame as its display window\n"
      "                         and the region as its data window, a PNG is cropped to it\n"
      "  --camera NAME|INDEX    a camera of the glTF file (the scene's camera \"gltf\", else\n"
      "                         its first glTF mesh): by name, or by index into `cameras`\n"
      "  --max-depth N          maximum surface interactions per path\n"
      "  --filter MODE          texture filter for textures without their own \"filter\":\n"
      "%s"
      "  --texture-cache SIZE   stream textures of tiled, MIP-mapped files (.tx) through a\n"
      "                         tile cache of SIZE (bytes, K/M/G/T) instead of loading them\n"
      "                         whole (overrides render.texture_cache_mb; 0 = off)\n"
      "  --stats-json FILE      write timing, throughput, geometry counts and texture memory\n"
      "                         as JSON\n"
      "  --preview              also write an sRGB PNG next to the EXR\n"
      "  --lod-png FILE         write a false-colour PNG of the texture MIP level (left) and\n"
      "                         footprint anisotropy (right) at each pixel's first hit\n"
      "  --exposure E           preview exposure in stops\n"
      "%s"
      "  -q, --quiet            no progress output\n"
      "  --sample-range A:B     take samples A .. B-1 of each pixel only, and write a partial\n"
      "                         EXR (exact sums) for `tessera merge` (docs/scale-out.md)\n"
      "  --sample-part K/N      --sample-range of part K of N equal ones (0 <= K < N)\n"
      "  --region-part K/N      --region of band K of N of the frame's rows (a partial EXR)\n"
      "  --partial              write a partial EXR of all samples (of --region, say)\n"
      "  --time-limit S         stop after S seconds as Ctrl-C would, exit 75\n"
      "  --resume STATE         continue the render STATE was written by (its scene and\n"
      "                         options; only --threads, -q, --time-limit may be added)\n"
      "  Ctrl-C (SIGINT) or SIGTERM while rendering writes the samples so far (whole passes\n"
      "  of 16 samples per pixel, noted in the EXR's tessera:spp_reached) and exits 130 or\n"
      "  143; a second one exits at once without writing. Beyond 16 spp it also writes\n"
      "  OUT.resume.exr for --resume (a partial render's own output is its state), and the\n"
      "  resumed image equals the uninterrupted one bit for bit.\n"
      "exit status: 0 written, 2 bad input or output path, 130/143 interrupted, 75 stopped\n"
      "  at --time-limit, 1 internal error\n",
      samplerHelp().c_str(), tex::filterModeHelp("    ", true).c_str(), maxMemoryHelp().c_str());
}

namespace {

// The options of `tessera render --resume STATE`: the ones recorded in the state, in the
// working directory it was rendered in, with this command's --threads, --quiet, --time-limit.
RenderOptions resumedOptions(const RenderOptions& now) {
  if (!now.recorded.empty())
    throw InputError(
        "--resume: the scene and its options come from the state; only --threads, "
        "--quiet and --time-limit may be given with it");
  const std::string state = std::filesystem::absolute(now.resume).string();
  const PartialInfo info = readPartialInfo(state);
  std::error_code ec;
  std::filesystem::current_path(info.cwd, ec);
  if (ec)
    throw InputError(excerptForMessage(now.resume) + ": cannot enter the render's directory '" +
                     excerptForMessage(info.cwd) + "' (" + ec.message() + ")");
  RenderOptions o = parseOptions(info.args);
  if (now.threads) o.threads = now.threads;
  o.quiet = now.quiet;
  o.timeLimit = now.timeLimit;
  o.resume = state;
  return o;
}

// Writes the partial EXR, or the image and (when interrupted) the state to resume from.
void writeRender(const RenderOptions& o, const std::string& out, const Scene& scene,
                 const Film& film, const RenderStats& stats, const tex::FilterOptions& filter,
                 uint64_t memoryLimitBytes, const FilmSums* sums, const PartialInfo* part) {
  if (scene.textureCache) {
    if (const std::uint64_t n = scene.textureCache->stats().failedLookups; n > 0)
      std::fprintf(stderr,
                   "warning: %llu texture lookups could not read their tiles (a streamed file "
                   "changed or was cut short while rendering) and took the texture's mean\n",
                   static_cast<unsigned long long>(n));
  }
  PartialInfo info = part ? *part : PartialInfo{};
  if (sums) info.held = sums->held;
  if (o.partial) {
    writePartialExr(out, *sums, info);
    if (!o.statsJson.empty()) writeRenderStats(o.statsJson, stats, memoryLimitBytes, scene);
    return;
  }
  writeOutputs(o, out, scene, film, stats, filter, memoryLimitBytes);
  if (stats.interrupted && sums) {
    const std::string state = resumeStatePath(out);
    writePartialExr(state, *sums, info);
    std::fprintf(stderr, "wrote the state to resume from: tessera render --resume %s\n",
                 state.c_str());
  }
}

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
  if (asksForHelp(args)) {
    printRenderUsage(stdout);
    return 0;
  }
  RenderInterrupt interrupt;  // before any work: a signal while loading exits at once
  RenderOptions options = parseOptions(args);
  if (!options.resume.empty()) options = resumedOptions(options);
  std::optional<TimeLimit> timeLimit;
  if (options.timeLimit > 0) timeLimit.emplace(options.timeLimit, [&] { interrupt.stop(); });
  const uint64_t memoryLimitBytes = applyMemoryLimit(options.maxMemory);
  const auto loadStart = std::chrono::steady_clock::now();
  SceneDesc desc = loadDesc(options);
  applyOverrides(options, desc);
  const std::string out = outputPath(options, desc);
  checkOutputs(options, out, extensionOf(out));
  checkRenderMemory(options, desc, extensionOf(out));
  const SampleRange requested =
      requestedSamples(options.samplePart, options.sampleRange, desc.render.spp);

  tex::FilterOptions filter;
  if (!options.filter.empty()) tex::parseFilterMode(options.filter, filter.mode);
  Scene scene = buildScene(desc, filter);
  // Sums are kept whenever they can be written: a partial render's, a state to resume from.
  FilmSums sums;
  const bool keepSums = options.partial || !options.resume.empty() || desc.render.spp > 16;
  std::optional<PartialInfo> info;
  if (options.partial || !options.resume.empty())
    info = describePart(desc, scene, readSceneText(options.scenePath), options.camera,
                        options.filter, requested, options.recorded);
  if (!options.resume.empty()) loadResumeState(options.resume, *info, sums);
  const double loadSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();

  ProgressReporter progress("render", !options.quiet);
  RenderStats stats;
  RenderControl control;
  control.progress = [&](double f) { progress.update(f); };
  control.cancel = &interrupt.cancel();
  control.samples = options.resume.empty() ? requested : SampleRange{sums.held.end, requested.end};
  control.sums = keepSums ? &sums : nullptr;
  control.started = [&] {
    interrupt.renderingStarted();
    if (!options.quiet) printRenderStart(scene, requested, !options.resume.empty());
  };
  const Film film = renderScene(scene, stats, control);
  stats.loadSeconds = loadSeconds;
  stats.textureLoadSeconds = scene.textureLoadSeconds;
  const bool limitReached = timeLimit && timeLimit->reached() && stats.interrupted;
  timeLimit.reset();
  interrupt.writingStarted();
  progress.finish();
  const int stopped = interrupt.signal() != 0 ? RenderInterrupt::exitStatus(interrupt.signal())
                      : limitReached          ? kExitTimeLimit
                                              : 0;
  if (stopped != 0 && stats.spp == 0) {
    std::fprintf(stderr,
                 "tessera: %s before the first pass of samples was complete: nothing written\n",
                 interrupt.signal() != 0 ? "interrupted" : "stopped at the time limit");
    return stopped;
  }
  if (stats.interrupted && keepSums && !info)
    info = describePart(desc, scene, readSceneText(options.scenePath), options.camera,
                        options.filter, requested, options.recorded);
  writeRender(options, out, scene, film, stats, filter, memoryLimitBytes,
              keepSums ? &sums : nullptr, info ? &*info : nullptr);
  if (stopped != 0) {
    if (stats.interrupted) {
      std::fprintf(stderr, "%s: wrote %d of %d samples per pixel to %s\n",
                   limitReached ? "time limit reached" : "interrupted", stats.spp,
                   stats.sppRequested, out.c_str());
    } else {
      std::fprintf(stderr, "interrupted after the render was complete: wrote %s\n", out.c_str());
    }
    return stopped;
  }
  if (!options.quiet) {
    std::fprintf(stderr, "wrote %s%s (%dx%d, %d spp, %.2f s, %.3g paths/s, %d threads)\n",
                 options.partial ? "partial render " : "", out.c_str(), film.width, film.height,
                 stats.spp, stats.seconds, stats.seconds > 0 ? stats.paths / stats.seconds : 0.0,
                 stats.threads);
  }
  return 0;
}

}  // namespace tessera
