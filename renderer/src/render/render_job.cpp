#include "tessera/renderer/render/render_job.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <mutex>

#include "tessera/core/error.h"
#include "tessera/core/isa.h"
#include "tessera/core/memory_budget.h"
#include "tessera/renderer/render/camera.h"
#include "tessera/renderer/render/denormals.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/light_sampler.h"
#include "tessera/renderer/render/memory_estimate.h"
#include "tessera/renderer/render/path_integrator.h"

namespace tessera {

namespace {

constexpr int kTileSize = 16;
// 0, 1, ..., the packet's paths in order.
constexpr auto kLanes = [] {
  std::array<int, PathIntegrator::kPacketSize> lanes{};
  for (int k = 0; k < PathIntegrator::kPacketSize; ++k) lanes[k] = k;
  return lanes;
}();

// CPU time of the whole process: unlike wall time it does not grow when other programs share
// the cores, which makes it the steadier figure for comparing builds on a busy machine.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Samples per pass over the image: one packet, so that a pixel's samples reach the integrator
// in the same packets however many passes there are, and an interrupted render still has the
// same number of samples in every pixel.
constexpr int kPassSamples = PathIntegrator::kPacketSize;

// Rays traced and dropped samples of some tiles, added to the render's totals at the end.
struct SampleCounts {
  uint64_t rays = 0, invalid = 0;
};

// Adds a packet's path results to a pixel's sums; a non-finite radiance is dropped and counted
// (stats.invalidSamples), but still a sample of the pixel's mean.
void addResults(PixelSums& pixel, const PathResult* results, int count, SampleCounts& counts) {
  static_assert(PathIntegrator::kPacketSize <= PacketSums::kMaxSamples);
  PacketSums packet;
  for (int k = 0; k < count; ++k) {
    const PathResult& r = results[k];
    counts.rays += r.rays;
    if (!finite(r.radiance)) {
      ++counts.invalid;
      continue;
    }
    packet.add(pixel, r.radiance, r.aovs.data());
  }
  packet.flush(pixel);
}

// The passes of a render of samples [range.first, range.end): pass p takes the part of
// [aligned + 16 p, aligned + 16 (p + 1)) inside the range, aligned = range.first rounded down to
// the 16-sample grid.
struct PassPlan {
  SampleRange range;
  int aligned = 0;
  int count = 0;

  explicit PassPlan(SampleRange r)
      : range(r),
        aligned(r.first / kPassSamples * kPassSamples),
        count((r.end - aligned + kPassSamples - 1) / kPassSamples) {}
  int first(int pass) const { return std::max(range.first, aligned + pass * kPassSamples); }
  int end(int pass) const { return std::min(range.end, aligned + (pass + 1) * kPassSamples); }
};

struct TileRenderer {
  const Scene& scene;
  const Camera& camera;
  const PathIntegrator& integrator;
  Film& film;
  int spp;
  PassPlan plan;
  int heldFirst;    // the first sample the sums hold (plan.range.first if new)
  SumPlanes* sums;  // one per pixel, kept between passes; null: one pass, none held
  const std::vector<int>* heldEnds;  // resumed: each pixel's end (FilmSums::ends); else null
  float differentialScale;
  bool needsDifferentials;  // false: no texture needs footprints, camera rays skip them

  // Adds samples [first, end) of frame pixel (x, y) to its sums, in packets of coherent camera
  // rays on the 16-sample grid. The random numbers are keyed by the pixel's index in the whole
  // frame, so a pixel of a region render is the same pixel of a render of the whole frame.
  TESSERA_ISA_CLONES void addSamples(int x, int y, int first, int end, PixelSums& pixel,
                                     SampleCounts& counts) const {
    const uint64_t pixelIndex = static_cast<uint64_t>(y) * film.frameWidth + x;
    constexpr int kPacket = PathIntegrator::kPacketSize;
    std::array<Ray, kPacket> cameraRays;
    std::array<RayDifferential, kPacket> rds;
    std::array<PathSampler, kPacket> samplers;
    std::array<PathResult, kPacket> results;
    for (int packet = first; packet < end;) {
      const int count = std::min(end, (packet / kPacket + 1) * kPacket) - packet;
      for (int k = 0; k < count; ++k) {
        samplers[k] = PathSampler(scene.render.sampler, scene.render.seed, pixelIndex,
                                  static_cast<uint32_t>(packet + k), static_cast<uint32_t>(spp));
      }
      // The camera vertex's pairs for the whole packet: offset 0 the pixel jitter, 1 the lens.
      PathSampler::computeAhead(samplers.data(), kLanes.data(), count,
                                AheadRequests{0, camera.usesLens() ? 0b11u : 0b01u});
      for (int k = 0; k < count; ++k) {
        const glm::vec2 jitter = samplers[k].uniform2();
        glm::vec2 lens(0.5f);
        if (camera.usesLens()) {
          lens = samplers[k].uniform2();
        } else {
          samplers[k].skip2();
        }
        const glm::vec2 raster = glm::vec2(x, y) + jitter;
        rds[k] = RayDifferential{};
        cameraRays[k] = needsDifferentials ? camera.generateRayDifferential(
                                                 raster, lens, differentialScale, rds[k])
                                           : camera.generateRay(raster, lens);
      }
      integrator.tracePacket(cameraRays.data(), rds.data(), samplers.data(), count, results.data());
      addResults(pixel, results.data(), count, counts);
      packet += count;
    }
  }

  // Where pixel i's samples continue from in a pass starting at `first`: later for a pixel a
  // resumed state holds more samples of.
  int startOf(std::size_t i, int first) const {
    return heldEnds ? std::max(first, (*heldEnds)[i]) : first;
  }

  // One pass over one tile of the film (tiles are laid over the film, i.e. the rendered
  // rectangle, from its top-left pixel). Before a pass adds its samples, the film gets the means
  // of the samples held so far: the film then holds whole passes in every pixel whenever the
  // render stops between two tiles. (With sums the final means are stored once all passes are
  // done: storeTile.)
  void renderTilePass(int tile, int tilesX, int pass, SampleCounts& counts) const {
    const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
    const int x1 = std::min(x0 + kTileSize, film.width), y1 = std::min(y0 + kTileSize, film.height);
    const int first = plan.first(pass), end = plan.end(pass);
    const int frameX = film.dataWindow.x0, frameY = film.dataWindow.y0;  // film (0, 0)
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = film.index(x, y);
        if (!sums) {
          PixelSums pixel;
          addSamples(frameX + x, frameY + y, first, end, pixel, counts);
          pixel.store(film, i, end - first);
          continue;
        }
        PixelSums& pixel = (*sums)[i];
        const int from = startOf(i, first);
        if (from > heldFirst) pixel.store(film, i, from - heldFirst);
        if (from < end) addSamples(frameX + x, frameY + y, from, end, pixel, counts);
      }
    }
  }

  // The means of the samples the sums of each pixel of a tile hold: up to `heldEnd` (later
  // where a resumed state holds more).
  void storeTile(int tile, int tilesX, int heldEnd) const {
    const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
    const int x1 = std::min(x0 + kTileSize, film.width), y1 = std::min(y0 + kTileSize, film.height);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = film.index(x, y);
        const int samples = startOf(i, heldEnd) - heldFirst;
        if (samples > 0) (*sums)[i].store(film, i, samples);
      }
    }
  }
};

// Renders the tiles pass after pass (all tiles of a pass in parallel) until every pass is done
// or control.cancel is set; returns the number of passes complete in every pixel of the film.
// `ends`: where each pixel's samples end when that is not the same everywhere (cleared if it is).
int renderPasses(tbb::task_arena& arena, const TileRenderer& tiles, const RenderControl& control,
                 SampleCounts& totals, std::vector<int>* ends) {
  const Film& film = tiles.film;
  const int tilesX = (film.width + kTileSize - 1) / kTileSize;
  const int tilesY = (film.height + kTileSize - 1) / kTileSize;
  const int tileCount = tilesX * tilesY;
  const int passes = tiles.plan.count;
  const double totalTiles = static_cast<double>(tileCount) * passes;
  auto cancelled = [&] {
    return control.cancel && control.cancel->load(std::memory_order_relaxed);
  };
  std::vector<char> started(static_cast<std::size_t>(tileCount));
  std::atomic<uint64_t> rays{0}, invalid{0};
  std::mutex progressMutex;
  int pass = 0;
  for (; pass < passes; ++pass) {
    std::fill(started.begin(), started.end(), 0);
    std::atomic<int> done{0};
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, tileCount, 1), [&](const tbb::blocked_range<int>& r) {
            for (int t = r.begin(); t != r.end(); ++t) {
              if (cancelled()) return;
              started[t] = 1;
              SampleCounts counts;
              tiles.renderTilePass(t, tilesX, pass, counts);
              rays.fetch_add(counts.rays, std::memory_order_relaxed);
              invalid.fetch_add(counts.invalid, std::memory_order_relaxed);
              const int finished = done.fetch_add(1) + 1;
              if (control.progress) {
                std::lock_guard<std::mutex> lock(progressMutex);
                control.progress((pass * static_cast<double>(tileCount) + finished) / totalTiles);
              }
            }
          });
    });
    if (done.load() < tileCount) break;  // cancelled: this pass is incomplete
  }
  totals.rays = rays.load();
  totals.invalid = invalid.load();
  const int heldEnd = pass == passes ? tiles.plan.range.end : tiles.plan.first(pass);
  const int held = heldEnd - tiles.heldFirst;
  if (pass == passes) {
    if (tiles.sums) {
      arena.execute([&] {
        tbb::parallel_for(0, tileCount, [&](int t) { tiles.storeTile(t, tilesX, heldEnd); });
      });
    }
    if (ends) ends->clear();
    return pass;
  }
  // Interrupted during `pass`: the tiles that started it finished it, so their pixels' sums hold
  // its samples too, which `ends` records (the film gets the means before it, whole passes).
  if (ends) {
    std::vector<int> now(film.beauty.size());
    for (int y = 0; y < film.height; ++y) {
      for (int x = 0; x < film.width; ++x) {
        const std::size_t i = film.index(x, y);
        const bool done = started[(y / kTileSize) * tilesX + x / kTileSize] != 0;
        now[i] = tiles.startOf(i, done ? tiles.plan.end(pass) : heldEnd);
      }
    }
    *ends = std::move(now);
  }
  // Tiles that started the pass stored the means held before it in the film; the others get
  // them now (a black film if nothing is held).
  if (held == 0 && !tiles.heldEnds) {
    std::fill(tiles.film.beauty.begin(), tiles.film.beauty.end(), glm::vec3(0.0f));
    std::fill(tiles.film.aovs.begin(), tiles.film.aovs.end(), 0.0f);
    return pass;
  }
  for (int t = 0; t < tileCount; ++t) {
    if (!started[t]) tiles.storeTile(t, tilesX, heldEnd);
  }
  return pass;
}

}  // namespace

std::uint64_t filmMemoryBytes(int width, int height, int spp) {
  // The film itself, plus the sums a render of several passes keeps between them.
  const std::uint64_t pixels =
      multiplyBytes(static_cast<std::uint64_t>(std::max(width, 0)), std::max(height, 0));
  const std::uint64_t sums = spp > kPassSamples ? multiplyBytes(pixels, sizeof(PixelSums)) : 0;
  return addBytes(filmBytes(width, height), sums);
}

Film renderScene(const Scene& scene, RenderStats& stats, const ProgressCallback& progress) {
  RenderControl control;
  control.progress = progress;
  return renderScene(scene, stats, control);
}

Film renderScene(const Scene& scene, RenderStats& stats, const RenderControl& control) {
  // The rendered rectangle, and the film against the memory limit before the BVH is built
  // (the command line checks both earlier, right after parsing; this covers library callers).
  const PixelRect rect = renderedRect(scene.camera, scene.render);
  if (scene.render.region) {
    checkRegionInFrame(rect, scene.camera.width, scene.camera.height,
                       scene.fileName + ": render.region", "camera.resolution");
  }
  requireMemory(filmMemoryBytes(rect.width(), rect.height(), scene.render.spp),
                scene.fileName + ": " +
                    (scene.render.region ? "render.region" : "camera.resolution") + ": the film (" +
                    std::to_string(rect.width()) + " x " + std::to_string(rect.height()) +
                    ", the beauty and " + std::to_string(kAovs.size()) + " AOVs)");
  const int threads = scene.render.threads > 0
                          ? scene.render.threads
                          : static_cast<int>(tbb::this_task_arena::max_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(threads);
  DenormalsOff denormals(arena);

  const auto t0 = std::chrono::steady_clock::now();
  LightSampler lights(scene);
  std::unique_ptr<EmbreeScene> embree;
  arena.execute([&] { embree = std::make_unique<EmbreeScene>(scene, threads); });
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu1 = processCpuSeconds();

  const Camera camera(scene.camera);
  IntegratorSettings settings;
  settings.maxDepth = scene.render.maxDepth;
  settings.shadows = scene.render.shadows;
  settings.bendNormals = scene.render.bendNormals;
  settings.bumpShadowing = scene.render.bumpShadowing;
  settings.differentialScale = differentialScale(scene.render.spp);
  const PathIntegrator integrator(scene, *embree, lights, camera, settings);
  Film film(rect, scene.camera.width, scene.camera.height);
  const int spp = scene.render.spp;
  const SampleRange range{control.samples.first,
                          control.samples.end > 0 ? control.samples.end : spp};
  const bool resumed = control.sums && !control.sums->pixels.empty();
  if (range.first < 0 || range.end > spp || range.count() < (resumed ? 0 : 1))
    throw InputError(scene.fileName + ": the sample range " + std::to_string(range.first) + ":" +
                     std::to_string(range.end) + " is not inside 0:" + std::to_string(spp));
  const PassPlan plan(range);
  SumPlanes localSums;
  SumPlanes* sums = nullptr;
  int heldFirst = range.first;
  const std::vector<int>* heldEnds = nullptr;
  if (control.sums) {
    sums = &control.sums->pixels;
    if (sums->empty()) {
      sums->resize(film.beauty.size());
    } else {
      if (sums->size() != film.beauty.size() || control.sums->held.end != range.first)
        throw InputError(scene.fileName + ": the sums to resume from do not fit this render");
      heldFirst = control.sums->held.first;
      if (!control.sums->ends.empty()) {
        if (control.sums->ends.size() != sums->size())
          throw InputError(scene.fileName + ": the sums to resume from do not fit this render");
        heldEnds = &control.sums->ends;
      }
    }
  } else if (plan.count > 1) {
    localSums.resize(film.beauty.size());
    sums = &localSums;
  }
  const bool needsDifferentials = std::any_of(scene.materials.begin(), scene.materials.end(),
                                              [](const Material& m) { return m.usesTextures; });
  const TileRenderer tiles{scene,
                           camera,
                           integrator,
                           film,
                           spp,
                           plan,
                           heldFirst,
                           sums,
                           heldEnds,
                           settings.differentialScale,
                           needsDifferentials};
  if (control.started) control.started();
  SampleCounts totals;
  std::vector<int> ends;  // renderPasses reads heldEnds (control.sums->ends) before setting it
  const int complete = renderPasses(arena, tiles, control, totals, control.sums ? &ends : nullptr);
  if (control.sums) control.sums->ends = std::move(ends);
  const int reached = complete == plan.count ? range.end : plan.first(complete);
  if (control.sums) control.sums->held = {heldFirst, reached};
  const auto t2 = std::chrono::steady_clock::now();
  stats.cpuSeconds = processCpuSeconds() - cpu1;
  stats.buildSeconds = std::chrono::duration<double>(t1 - t0).count();
  stats.seconds = std::chrono::duration<double>(t2 - t1).count();
  stats.paths = static_cast<uint64_t>(film.width) * film.height * (reached - range.first);
  stats.rays = totals.rays;
  stats.invalidSamples = totals.invalid;
  stats.spp = reached - heldFirst;
  stats.sppRequested = range.end - heldFirst;
  stats.interrupted = reached < range.end;
  stats.threads = threads;
  const SceneTriangleCounts counts = countTriangles(scene);
  stats.uniqueTriangles = counts.unique;
  stats.instances = counts.instances;
  stats.instancedTriangles = counts.instanced;
  stats.triangles = counts.rendered;
  return film;
}

}  // namespace tessera
