// `tessera compare-filters`: renders a scene once per texture filter at low spp and compares
// each render with a point-sampled high-spp reference, cached by everything it depends on
// (reference_cache.h; docs/filtering.md).
#include "tessera/cli/compare_filters_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "tessera/cli/cli_args.h"
#include "tessera/cli/contact_sheet.h"
#include "tessera/cli/progress_reporter.h"
#include "tessera/cli/reference_cache.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/render/image_metrics.h"
#include "tessera/renderer/render/memory_estimate.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/gltf_scene_import.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The reference uses an independent random sequence: seed + this offset.
constexpr uint64_t kReferenceSeedOffset = 0x5eed0001;
constexpr int kEqualErrorMaxSpp = 64;  // E* = RMSE of point sampling at this spp

std::vector<tex::FilterMode> allFilters() {
  std::vector<tex::FilterMode> modes;
  for (const tex::FilterModeInfo& m : tex::allFilterModes()) modes.push_back(m.mode);
  return modes;
}

struct Options {
  std::string scenePath;
  int spp = 4;
  int referenceSpp = 1024;
  bool json = false;
  bool quiet = false;
  bool equalError = true;
  std::string outDir;     // empty = compare-filters-<scene stem>
  std::string sheetPath;  // empty = <outDir>/contact-sheet.png
  double cutoff = 0.25;   // cycles per pixel
  std::vector<tex::FilterMode> filters = allFilters();
  std::optional<int> threads, maxDepth, width, height;
  std::optional<uint64_t> seed;
  std::optional<std::string> maxMemory;  // --max-memory, as given
};

void printUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: tessera compare-filters SCENE.json [options]\n"
      "  Renders SCENE.json once per texture filter at low spp and compares every render with a\n"
      "  point-sampled high-spp reference (cached in the output directory). A .gltf or .glb\n"
      "  file is rendered in the scene `tessera render MODEL.glb` puts around it.\n"
      "  --spp N              samples per pixel of each filter's render (default 4)\n"
      "  --reference-spp M    samples per pixel of the reference (default 1024)\n"
      "  --out DIR            reference cache, results.json and contact-sheet.png\n"
      "                       (default compare-filters-<scene name>)\n"
      "  --json               print the results as JSON on stdout instead of a table\n"
      "  --sheet FILE         write the contact sheet PNG here instead of DIR/contact-sheet.png\n"
      "  --filters A,B,...    filters to compare, comma-separated (default: all of them):\n"
      "%s"
      "  --cutoff F           high-frequency cut-off in cycles per pixel, in (0, 0.5) (default "
      "0.25)\n"
      "  --no-equal-error     skip the time-to-equal-error sweep (1..64 spp)\n"
      "  --resolution WxH     image size (overrides the scene)\n"
      "  --seed S             random seed (the reference uses S + %llu)\n"
      "  --max-depth N        maximum bounces per path\n"
      "  --threads N          worker threads (0 = all cores; never changes the images)\n"
      "  --max-memory SIZE    memory limit: bytes, K/M/G/T (1K = 1024) or a %% of physical\n"
      "                       memory; default: $%s, else 75%% of physical memory (or of\n"
      "                       ulimit -v if lower)\n"
      "  -q, --quiet          no progress lines on stderr\n",
      tex::filterModeHelp("    ", false).c_str(),
      static_cast<unsigned long long>(kReferenceSeedOffset), kMaxMemoryVariable);
}

std::vector<tex::FilterMode> parseFilterList(const std::string& list) {
  std::vector<tex::FilterMode> modes;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    tex::FilterMode m;
    if (!tex::parseFilterMode(name, m))
      throw InputError("--filters: unknown filter '" + excerptForMessage(name) + "'");
    if (std::find(modes.begin(), modes.end(), m) == modes.end()) modes.push_back(m);
  }
  if (modes.empty()) throw InputError("--filters: expected at least one filter");
  return modes;
}

double parseCutoff(const std::string& v) {
  char* end = nullptr;
  const double c = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(c > 0.0 && c < 0.5)) {
    throw InputError("--cutoff: expected a frequency in (0, 0.5) cycles per pixel, got '" +
                     excerptForMessage(v) + "'");
  }
  return c;
}

void parseResolution(const std::string& v, Options& o) {
  const auto x = v.find('x');
  if (x == std::string::npos)
    throw InputError("--resolution: expected WxH, got '" + excerptForMessage(v) + "'");
  o.width = static_cast<int>(parseIntegerOption("--resolution", v.substr(0, x), 1, 8192));
  o.height = static_cast<int>(parseIntegerOption("--resolution", v.substr(x + 1), 1, 8192));
}

Options parseOptions(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--spp") {
      o.spp = static_cast<int>(parseIntegerOption(a, value(), 1, 1 << 16));
    } else if (a == "--reference-spp") {
      o.referenceSpp = static_cast<int>(parseIntegerOption(a, value(), 1, 1 << 20));
    } else if (a == "--out") {
      o.outDir = value();
    } else if (a == "--sheet") {
      o.sheetPath = value();
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--filters") {
      o.filters = parseFilterList(value());
    } else if (a == "--cutoff") {
      o.cutoff = parseCutoff(value());
    } else if (a == "--no-equal-error") {
      o.equalError = false;
    } else if (a == "--resolution") {
      parseResolution(value(), o);
    } else if (a == "--seed") {
      o.seed = static_cast<uint64_t>(parseIntegerOption(a, value(), 0, 1ll << 53));
    } else if (a == "--max-depth") {
      o.maxDepth = static_cast<int>(parseIntegerOption(a, value(), 1, 1024));
    } else if (a == "--threads") {
      o.threads = static_cast<int>(parseIntegerOption(a, value(), 0, 4096));
    } else if (a == "--max-memory") {
      o.maxMemory = value();
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option '" + excerptForMessage(a) +
                       "' (see tessera compare-filters --help)");
    } else if (o.scenePath.empty()) {
      o.scenePath = a;
    } else {
      throw InputError("more than one scene given: '" + excerptForMessage(o.scenePath) + "' and '" +
                       excerptForMessage(a) + "'");
    }
  }
  if (o.scenePath.empty()) throw InputError("compare-filters: expected a scene file (see --help)");
  return o;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Context {
  Options options;
  SceneDesc desc;  // with the command-line overrides applied
  std::string sceneText;
  std::string outDir;
  uint64_t seed = 0;
};

void progressLine(const Context& ctx, const char* format, auto... args) {
  if (ctx.options.quiet) return;
  std::fprintf(stderr, "compare-filters: ");
  std::fprintf(stderr, format, args...);
  std::fprintf(stderr, "\n");
}

// The films the comparison holds at once against the memory limit, before anything is built:
// the reference, one per filter (with its error plane), the one being rendered and, for the
// equal-error sweep, point sampling at 64 spp; plus the contact sheet's two score planes.
void requireComparisonMemory(const Options& o, const SceneDesc& desc) {
  const int w = desc.camera.width, h = desc.camera.height;
  const uint64_t filters = o.filters.size();
  const uint64_t films = 2 + filters + (o.equalError ? 1 : 0);
  const uint64_t planes = multiplyBytes(multiplyBytes(static_cast<uint64_t>(w), h),
                                        multiplyBytes(sizeof(float), filters + 2));
  requireMemory(addBytes(multiplyBytes(filmBytes(w, h), films), planes),
                desc.fileName + ": " + (o.width ? "--resolution" : "camera.resolution") +
                    ": comparing " + std::to_string(filters) + " filters at " + std::to_string(w) +
                    " x " + std::to_string(h) + " pixels (" + std::to_string(films) +
                    " films of the beauty and " + std::to_string(kAovs.size()) + " AOVs at once)");
}

Context makeContext(const Options& o) {
  std::error_code missing;  // an unusable name (ENAMETOOLONG, ...) is not found: exit 2
  if (!fs::exists(o.scenePath, missing))
    throw InputError(excerptForMessage(o.scenePath) + ": scene file not found");
  Context ctx;
  ctx.options = o;
  ctx.sceneText = readFile(o.scenePath);
  ctx.desc = isGltfPath(o.scenePath) ? gltfViewerScene(o.scenePath) : parseSceneFile(o.scenePath);
  if (o.threads) ctx.desc.render.threads = *o.threads;
  if (o.maxDepth) ctx.desc.render.maxDepth = *o.maxDepth;
  // The library's filters are compared: every texture loaded, none streamed (texture_cache.h).
  ctx.desc.render.textureCacheBytes = 0;
  if (o.width) {
    ctx.desc.camera.width = *o.width;
    ctx.desc.camera.height = *o.height;
  }
  requireComparisonMemory(o, ctx.desc);
  ctx.seed = o.seed ? *o.seed : ctx.desc.render.seed;
  ctx.outDir =
      o.outDir.empty() ? "compare-filters-" + fs::path(o.scenePath).stem().string() : o.outDir;
  const fs::path sheetDir = fs::path(o.sheetPath).parent_path();
  if (!o.sheetPath.empty() && !sheetDir.empty() && !fs::is_directory(sheetDir)) {
    throw InputError(o.sheetPath + ": --sheet directory does not exist");
  }
  std::error_code ec;
  if (fs::exists(ctx.outDir) && !fs::is_directory(ctx.outDir)) {
    throw InputError(ctx.outDir + ": --out exists and is not a directory");
  }
  fs::create_directories(ctx.outDir, ec);
  if (ec) throw InputError(ctx.outDir + ": cannot create the output directory: " + ec.message());
  return ctx;
}

struct RenderResult {
  Film film;
  double seconds = 0.0;
};

// Renders with every texture (and mesh-file texture) forced to `mode`.
RenderResult renderWith(const Context& ctx, tex::FilterMode mode, int spp, uint64_t seed,
                        const ProgressCallback& progress = {}) {
  SceneDesc d = ctx.desc;
  for (TextureDecl& t : d.textures) t.filter = tex::filterModeName(mode);
  d.render.spp = spp;
  d.render.seed = seed;
  tex::FilterOptions filter;
  filter.mode = mode;
  Scene scene = buildScene(d, filter);
  RenderStats stats;
  RenderResult r;
  r.film = renderScene(scene, stats, progress);
  r.seconds = stats.seconds;
  return r;
}

struct Reference {
  Film film;
  std::string path;
  bool cached = false;
  double seconds = 0.0;
};

Reference loadOrRenderReference(const Context& ctx) {
  Reference ref;
  const uint64_t seed = ctx.seed + kReferenceSeedOffset;
  const std::string key =
      referenceCacheKey(ctx.sceneText, ctx.desc, ctx.options.referenceSpp, seed);
  ref.path = referenceCachePath(ctx.outDir, key);
  const int w = ctx.desc.camera.width, h = ctx.desc.camera.height;
  if (std::optional<Film> cached = readReferenceImage(ref.path, w, h)) {
    progressLine(ctx, "reusing reference %s", ref.path.c_str());
    ref.film = std::move(*cached);
    ref.cached = true;
    return ref;
  }
  progressLine(ctx, "rendering reference (point, %d spp, %dx%d)", ctx.options.referenceSpp, w, h);
  ProgressReporter progress("reference", !ctx.options.quiet);
  RenderResult r = renderWith(ctx, tex::FilterMode::Point, ctx.options.referenceSpp, seed,
                              [&](double f) { progress.update(f); });
  progress.finish();
  writeExr(ref.path, r.film, {"beauty"}, false);  // atomic: temporary file, then rename
  ref.film = std::move(r.film);
  ref.seconds = r.seconds;
  return ref;
}

struct FilterRow {
  tex::FilterMode mode;
  Film film;
  double seconds = 0.0;
  double rmse = 0.0;
  double rmseHigh = 0.0;
  Plane error;
};

std::vector<FilterRow> renderFilters(const Context& ctx, const Film& reference) {
  std::vector<FilterRow> rows;
  for (tex::FilterMode mode : ctx.options.filters) {
    RenderResult r = renderWith(ctx, mode, ctx.options.spp, ctx.seed);
    FilterRow row{mode, std::move(r.film), r.seconds};
    row.rmse = rmse(row.film, reference);
    row.rmseHigh = highFrequencyRmse(row.film, reference, ctx.options.cutoff);
    row.error = errorMagnitude(row.film, reference);
    progressLine(ctx, "%-22s %d spp  %.3f s  rmse %.5f  hf %.5f", tex::filterModeName(mode),
                 ctx.options.spp, row.seconds, row.rmse, row.rmseHigh);
    rows.push_back(std::move(row));
  }
  return rows;
}

struct EqualErrorRow {
  tex::FilterMode mode;
  std::optional<int> spp;  // nullopt: not reached within kEqualErrorMaxSpp
  double seconds = 0.0;    // render time at that spp
  double rmse = 0.0;       // at that spp (or at kEqualErrorMaxSpp if not reached)
};

struct EqualError {
  double target = 0.0;  // E*
  std::vector<EqualErrorRow> rows;
};

// For each filter, the smallest spp in {1, 2, 4, ..., 64} with RMSE <= E* (RMSE of point
// sampling at 64 spp). Stops at the first spp that reaches it.
EqualError equalErrorSweep(const Context& ctx, const Film& reference) {
  EqualError result;
  const RenderResult point64 = renderWith(ctx, tex::FilterMode::Point, kEqualErrorMaxSpp, ctx.seed);
  result.target = rmse(point64.film, reference);
  progressLine(ctx, "equal error: E* = %.5f (point, %d spp)", result.target, kEqualErrorMaxSpp);
  for (tex::FilterMode mode : ctx.options.filters) {
    EqualErrorRow row{mode};
    for (int spp = 1; spp <= kEqualErrorMaxSpp; spp *= 2) {
      const bool reuse = mode == tex::FilterMode::Point && spp == kEqualErrorMaxSpp;
      const RenderResult r = reuse ? point64 : renderWith(ctx, mode, spp, ctx.seed);
      row.rmse = rmse(r.film, reference);
      row.seconds = r.seconds;
      if (row.rmse <= result.target) {
        row.spp = spp;
        break;
      }
    }
    if (row.spp) {
      progressLine(ctx, "equal error: %-22s %d spp  %.3f s", tex::filterModeName(mode), *row.spp,
                   row.seconds);
    } else {
      progressLine(ctx, "equal error: %-22s not reached at %d spp", tex::filterModeName(mode),
                   kEqualErrorMaxSpp);
    }
    result.rows.push_back(row);
  }
  return result;
}

std::string formatNumber(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string writeSheet(const Context& ctx, const Reference& ref,
                       const std::vector<FilterRow>& rows) {
  const std::string path = ctx.options.sheetPath.empty()
                               ? (fs::path(ctx.outDir) / "contact-sheet.png").string()
                               : ctx.options.sheetPath;
  Plane score(ref.film.width, ref.film.height), worst(ref.film.width, ref.film.height);
  for (const FilterRow& r : rows) {
    for (std::size_t i = 0; i < score.values.size(); ++i) {
      score.values[i] += r.error.values[i];
      worst.values[i] = std::max(worst.values[i], r.error.values[i]);
    }
  }
  ContactSheet sheet;
  sheet.zoom = 4;
  sheet.crop = chooseCrop(score, sheet.zoom);
  sheet.errorScale = std::max(percentile(worst, 0.99), 1e-6f);
  sheet.title = fs::path(ctx.options.scenePath).filename().string() + "  " +
                std::to_string(ctx.options.spp) + " spp  heat map 0.." +
                formatNumber("%.3g", sheet.errorScale);
  sheet.rows.push_back({"reference: point " + std::to_string(ctx.options.referenceSpp) + " spp",
                        &ref.film, nullptr});
  for (const FilterRow& r : rows) {
    const std::string label = std::string(tex::filterModeName(r.mode)) + "  rmse " +
                              formatNumber("%.4f", r.rmse) + "  hf " +
                              formatNumber("%.4f", r.rmseHigh);
    sheet.rows.push_back({label, &r.film, &r.error});
  }
  writeContactSheet(path, sheet);
  return path;
}

json resultsJson(const Context& ctx, const Reference& ref, const std::vector<FilterRow>& rows,
                 const std::optional<EqualError>& eq, const std::string& sheetPath) {
  json filters = json::array();
  for (const FilterRow& r : rows) {
    filters.push_back({{"filter", tex::filterModeName(r.mode)},
                       {"seconds", r.seconds},
                       {"rmse_vs_reference", r.rmse},
                       {"rmse_high_frequency", r.rmseHigh}});
  }
  json j = {{"scene", ctx.options.scenePath},
            {"resolution", {ctx.desc.camera.width, ctx.desc.camera.height}},
            {"spp", ctx.options.spp},
            {"seed", ctx.seed},
            {"max_depth", ctx.desc.render.maxDepth},
            {"high_frequency_cutoff", ctx.options.cutoff},
            {"reference",
             {{"file", ref.path},
              {"spp", ctx.options.referenceSpp},
              {"seed", ctx.seed + kReferenceSeedOffset},
              {"cached", ref.cached},
              {"seconds", ref.seconds}}},
            {"filters", filters},
            {"contact_sheet", sheetPath}};
  if (eq) {
    json eqRows = json::array();
    for (const EqualErrorRow& r : eq->rows) {
      eqRows.push_back({{"filter", tex::filterModeName(r.mode)},
                        {"spp", r.spp ? json(*r.spp) : json(nullptr)},
                        {"seconds", r.spp ? json(r.seconds) : json(nullptr)},
                        {"rmse", r.rmse}});
    }
    j["time_to_equal_error"] = {
        {"target_rmse", eq->target},
        {"target", "point at " + std::to_string(kEqualErrorMaxSpp) + " spp"},
        {"filters", eqRows}};
  }
  return j;
}

void printTable(const json& j) {
  std::printf("%s  %dx%d  %d spp against a point-sampled reference at %d spp%s\n",
              j["scene"].get<std::string>().c_str(), j["resolution"][0].get<int>(),
              j["resolution"][1].get<int>(), j["spp"].get<int>(), j["reference"]["spp"].get<int>(),
              j["reference"]["cached"].get<bool>() ? " (cached)" : "");
  std::printf("%-22s %9s %12s %12s\n", "filter", "seconds", "rmse_vs_ref", "rmse_hf");
  for (const json& f : j["filters"]) {
    std::printf("%-22s %9.3f %12.5f %12.5f\n", f["filter"].get<std::string>().c_str(),
                f["seconds"].get<double>(), f["rmse_vs_reference"].get<double>(),
                f["rmse_high_frequency"].get<double>());
  }
  if (j.contains("time_to_equal_error")) {
    const json& eq = j["time_to_equal_error"];
    std::printf("time to equal error (E* = %.5f, %s):\n", eq["target_rmse"].get<double>(),
                eq["target"].get<std::string>().c_str());
    for (const json& f : eq["filters"]) {
      if (f["spp"].is_null()) {
        std::printf("  %-22s not reached at %d spp\n", f["filter"].get<std::string>().c_str(),
                    kEqualErrorMaxSpp);
      } else {
        std::printf("  %-22s %4d spp %9.3f s\n", f["filter"].get<std::string>().c_str(),
                    f["spp"].get<int>(), f["seconds"].get<double>());
      }
    }
  }
  std::printf("contact sheet: %s\n", j["contact_sheet"].get<std::string>().c_str());
}

void writeJsonFile(const std::string& path, const json& j) {
  writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace

int runCompareFiltersCommand(const std::vector<std::string>& args) {
  if (asksForHelp(args)) {
    printUsage(stdout);
    return 0;
  }
  const Options options = parseOptions(args);
  applyMemoryLimit(options.maxMemory);
  const Context ctx = makeContext(options);
  const Reference ref = loadOrRenderReference(ctx);
  const std::vector<FilterRow> rows = renderFilters(ctx, ref.film);
  std::optional<EqualError> eq;
  if (ctx.options.equalError) eq = equalErrorSweep(ctx, ref.film);
  const std::string sheet = writeSheet(ctx, ref, rows);
  const json j = resultsJson(ctx, ref, rows, eq, sheet);
  writeJsonFile((fs::path(ctx.outDir) / "results.json").string(), j);
  if (ctx.options.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    printTable(j);
  }
  return 0;
}

}  // namespace tessera
