// `tessera merge`: checks that partial renders belong to one render and cover it exactly once,
// adds their exact sums and writes the final image (merge_command.h).
#include "tessera/cli/merge_command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>

#include "tessera/cli/cli_args.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/io/partial_exr.h"

namespace tessera {

namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  std::string output;
  bool preview = false;
  bool quiet = false;
  float exposure = 0.0f;
};

MergeOptions parseMergeOptions(const std::vector<std::string>& args) {
  MergeOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "-o" || a == "--output") {
      o.output = value();
    } else if (a == "--preview") {
      o.preview = true;
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (a == "--exposure") {
      const std::string v = value();
      char* end = nullptr;
      o.exposure = std::strtof(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(o.exposure) ||
          std::abs(o.exposure) > 30.0f)
        throw InputError("--exposure: expected a number of stops in -30..30, got '" +
                         excerptForMessage(v) + "'");
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option '" + excerptForMessage(a) + "' (see tessera merge --help)");
    } else {
      o.parts.push_back(a);
    }
  }
  if (o.parts.empty()) throw InputError("merge: no partial renders given");
  if (o.output.empty()) throw InputError("merge: no output given (-o OUT.exr)");
  return o;
}

std::string rangeText(const SampleRange& r) {
  return std::to_string(r.first) + ":" + std::to_string(r.end);
}

// Throws unless every part belongs to the render of the first one.
void checkSameRender(const std::vector<std::string>& names, const std::vector<PartialInfo>& info) {
  const PartialInfo& a = info[0];
  for (std::size_t k = 1; k < info.size(); ++k) {
    const PartialInfo& b = info[k];
    std::string what;
    if (b.sceneHash != a.sceneHash) {
      what = "scene (hash " + a.sceneHash + " vs " + b.sceneHash + ")";
    } else if (b.settings != a.settings) {
      what = "render settings (" + a.settings + " vs " + b.settings + ")";
    } else if (b.version != a.version) {
      what = "Tessera version (" + a.version + " vs " + b.version + ")";
    } else if (b.spp != a.spp || b.seed != a.seed || b.frameWidth != a.frameWidth ||
               b.frameHeight != a.frameHeight || b.aovs != a.aovs || b.half != a.half) {
      what = "frame, spp, seed or output layers";
    }
    if (!what.empty())
      throw InputError(excerptForMessage(names[0]) + " and " + excerptForMessage(names[k]) +
                       " are not parts of the same render: their " + what + " differ");
  }
}

// Throws unless the parts' regions and sample ranges cover every sample of every pixel exactly
// once: visiting the parts in order of their first sample, each pixel's ranges must continue
// where the previous one ended (an earlier end is a gap, a later one an overlap). A pixel's
// range ends where its own count says (an interrupted part's can be uneven).
void checkCoverage(const std::vector<std::string>& names, const std::vector<PartialInfo>& info) {
  const int w = info[0].frameWidth, h = info[0].frameHeight, spp = info[0].spp;
  std::vector<int> next(static_cast<std::size_t>(w) * h, 0), owner(next.size(), -1);
  std::vector<std::size_t> order(info.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return info[a].held.first < info[b].held.first;
  });
  auto where = [](int x, int y) {
    return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
  };
  for (const std::size_t k : order) {
    const PartialInfo& p = info[k];
    const std::vector<uint32_t> counts = readPartialCounts(names[k]);
    for (int y = p.region.y0; y < p.region.y1; ++y) {
      for (int x = p.region.x0; x < p.region.x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const uint32_t count =
            counts[static_cast<std::size_t>(y - p.region.y0) * p.region.width() + x - p.region.x0];
        if (count == 0) continue;  // nothing of this pixel in the part (interrupted early)
        const SampleRange held{p.held.first, p.held.first + static_cast<int>(count)};
        const std::string before = owner[i] < 0 ? "no part before it" : names[owner[i]];
        if (next[i] > p.held.first)
          throw InputError("parts " + excerptForMessage(before) + " and " +
                           excerptForMessage(names[k]) + " overlap: both hold samples of " +
                           where(x, y) + " (" + excerptForMessage(names[k]) + ": samples " +
                           rangeText(held) + ", the other up to " + std::to_string(next[i]) + ")");
        if (next[i] < p.held.first)
          throw InputError("gap: samples " + rangeText({next[i], p.held.first}) + " of " +
                           where(x, y) + " are in no part (" + excerptForMessage(names[k]) +
                           " starts at " + std::to_string(p.held.first) + ", after " +
                           excerptForMessage(before) + ")");
        next[i] = held.end;
        owner[i] = static_cast<int>(k);
      }
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (next[i] != spp)
        throw InputError(
            "gap: samples " + rangeText({next[i], spp}) + " of " + where(x, y) + " are in no part" +
            (owner[i] < 0
                 ? std::string(" (no part covers the pixel)")
                 : " (the last part covering it is " + excerptForMessage(names[owner[i]]) + ")"));
    }
  }
}

// The whole frame's sums: every part's added at its region.
SumPlanes addParts(const std::vector<std::string>& names, const std::vector<PartialInfo>& info) {
  const int w = info[0].frameWidth, h = info[0].frameHeight;
  requireMemory(
      multiplyBytes(static_cast<std::uint64_t>(w) * h, sizeof(PixelSums)),
      "merge: the sums of the " + std::to_string(w) + " x " + std::to_string(h) + " frame");
  SumPlanes total(static_cast<std::size_t>(w) * h);
  FilmSums part;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const PartialInfo read = readPartialExr(names[k], part);
    if (read.held != info[k].held || read.region != info[k].region)
      throw InputError(excerptForMessage(names[k]) + ": changed while being merged");
    const PixelRect& r = read.region;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        total[static_cast<std::size_t>(y) * w + x].add(
            part.pixels[static_cast<std::size_t>(y - r.y0) * r.width() + (x - r.x0)]);
  }
  return total;
}

}  // namespace

void printMergeUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: tessera merge PART.exr... -o OUT.exr [options]\n"
      "  Adds partial renders (tessera render --sample-range A:B / --partial, with or without\n"
      "  --region) into the image a single `tessera render` of the scene writes, bit for bit:\n"
      "  the same layers (the scene's output.aovs), pixel type and header. The parts must be of\n"
      "  one scene (same file and input bytes), settings and Tessera version, and cover every\n"
      "  pixel's samples 0 .. spp-1 exactly once (docs/scale-out.md).\n"
      "  -o, --output FILE  the image: .exr (or .png, the sRGB preview only)\n"
      "  --preview          also write an sRGB PNG next to the EXR\n"
      "  --exposure E       preview exposure in stops\n"
      "  -q, --quiet        no summary line\n"
      "exit status: 0 written; 2 bad input: parts of different renders, a gap or an overlap\n"
      "  (named), a file that is not a partial render, a bad output path; 1 internal error\n");
}

int runMergeCommand(const std::vector<std::string>& args) {
  if (asksForHelp(args)) {
    printMergeUsage(stdout);
    return 0;
  }
  const MergeOptions o = parseMergeOptions(args);
  const std::string ext = extensionOf(o.output);
  if (ext != ".exr" && ext != ".png")
    throw InputError(excerptForMessage(o.output) + ": output must end in .exr or .png");
  const std::string preview = std::filesystem::path(o.output).replace_extension(".png").string();
  if (ext == ".png" || o.preview) checkImageOutputPath(ext == ".png" ? o.output : preview);
  if (ext == ".exr") checkOutputPath(o.output);

  std::vector<PartialInfo> info;
  for (const std::string& p : o.parts) info.push_back(readPartialInfo(p));
  checkSameRender(o.parts, info);
  checkCoverage(o.parts, info);
  const SumPlanes total = addParts(o.parts, info);

  const PartialInfo& r = info[0];
  Film film(r.frameWidth, r.frameHeight);
  for (std::size_t i = 0; i < total.size(); ++i) total[i].store(film, i, r.spp);
  if (ext == ".png") {
    writePreviewPng(o.output, film, o.exposure);
  } else {
    writeExr(o.output, film, r.aovs, r.half);
    if (o.preview) writePreviewPng(preview, film, o.exposure);
  }
  if (!o.quiet)
    std::fprintf(stderr, "merged %zu parts into %s (%dx%d, %d spp)\n", o.parts.size(),
                 o.output.c_str(), r.frameWidth, r.frameHeight, r.spp);
  return 0;
}

}  // namespace tessera
