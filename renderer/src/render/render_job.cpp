#include "tessera/renderer/render/render_job.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_scheduler_observer.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <mutex>

#include "tessera/core/memory_budget.h"
#include "tessera/renderer/render/camera.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/light_sampler.h"
#include "tessera/renderer/render/memory_estimate.h"
#include "tessera/renderer/render/path_integrator.h"

namespace tessera {

namespace {

constexpr int kTileSize = 16;

// CPU time of the whole process: unlike wall time it does not grow when other programs share
// the cores, which makes it the steadier figure for comparing builds on a busy machine.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Embree recommends flush-to-zero and denormals-are-zero on every thread that traces rays.
class DenormalsOff : public tbb::task_scheduler_observer {
 public:
  explicit DenormalsOff(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) {
    observe(true);
  }
  ~DenormalsOff() override { observe(false); }
  void on_scheduler_entry(bool) override {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
};

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Running sums of one pixel's samples (beauty and AOVs), in sample order.
struct PixelSums {
  glm::dvec3 beauty{0.0};
  std::array<double, kAovFloats> aovs{};  // at the offsets of render/aov.h
  uint64_t rays = 0, invalid = 0;

  void add(const PathResult& r) {
    rays += r.rays;
    if (!finite(r.radiance)) {  // dropped and counted (stats.invalidSamples)
      ++invalid;
      return;
    }
    beauty += glm::dvec3(r.radiance);
    for (int k = 0; k < kAovFloats; ++k) aovs[k] += r.aovs[k];
  }

  void store(Film& film, std::size_t i, int spp) const {
    const double inv = 1.0 / spp;
    film.beauty[i] = glm::vec3(beauty * inv);
    for (const AovInfo& a : kAovs) {
      const double* sum = aovs.data() + a.offset;
      if (a.mean == AovMean::UnitVector) {
        const glm::dvec3 v(sum[0], sum[1], sum[2]);
        const double length = glm::length(v);
        film.setVec3(a.id, i, length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f));
      } else {
        for (int c = 0; c < a.floats; ++c)
          film.plane(a.id, c)[i] = static_cast<float>(sum[c] * inv);
      }
    }
  }
};

struct TileRenderer {
  const Scene& scene;
  const Camera& camera;
  const PathIntegrator& integrator;
  Film& film;
  int spp;
  float differentialScale;
  bool needsDifferentials;  // false: no texture needs footprints, camera rays skip them
  std::atomic<uint64_t>& rays;
  std::atomic<uint64_t>& invalid;

  void renderPixel(int x, int y) const {
    PixelSums sums;
    const uint64_t pixelIndex = static_cast<uint64_t>(y) * film.width + x;
    // The pixel's samples go in packets of coherent camera rays, accumulated in sample order.
    constexpr int kPacket = PathIntegrator::kPacketSize;
    std::array<Ray, kPacket> cameraRays;
    std::array<RayDifferential, kPacket> rds;
    std::array<PathSampler, kPacket> samplers;
    std::array<PathResult, kPacket> results;
    for (int first = 0; first < spp; first += kPacket) {
      const int count = std::min(kPacket, spp - first);
      for (int k = 0; k < count; ++k) {
        samplers[k] = PathSampler(scene.render.seed, pixelIndex, static_cast<uint64_t>(first + k));
        const glm::vec2 jitter = samplers[k].uniform2();
        const glm::vec2 lens = samplers[k].uniform2();
        const glm::vec2 raster = glm::vec2(x, y) + jitter;
        rds[k] = RayDifferential{};
        cameraRays[k] = needsDifferentials ? camera.generateRayDifferential(
                                                 raster, lens, differentialScale, rds[k])
                                           : camera.generateRay(raster, lens);
      }
      integrator.tracePacket(cameraRays.data(), rds.data(), samplers.data(), count, results.data());
      for (int k = 0; k < count; ++k) sums.add(results[k]);
    }
    sums.store(film, film.index(x, y), spp);
    rays.fetch_add(sums.rays, std::memory_order_relaxed);
    invalid.fetch_add(sums.invalid, std::memory_order_relaxed);
  }

  void renderTile(int tile, int tilesX) const {
    const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
    const int x1 = std::min(x0 + kTileSize, film.width), y1 = std::min(y0 + kTileSize, film.height);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) renderPixel(x, y);
    }
  }
};

}  // namespace

Film renderScene(const Scene& scene, RenderStats& stats, const ProgressCallback& progress) {
  // The film against the memory limit before the BVH is built (the command line checks the
  // film and its output images earlier, right after parsing; this covers library callers).
  requireMemory(filmBytes(scene.camera.width, scene.camera.height),
                scene.fileName + ": camera.resolution: the film (" +
                    std::to_string(scene.camera.width) + " x " +
                    std::to_string(scene.camera.height) + ", the beauty and " +
                    std::to_string(kAovs.size()) + " AOVs)");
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
  settings.differentialScale = differentialScale(scene.render.spp);
  const PathIntegrator integrator(scene, *embree, lights, camera, settings);
  Film film(scene.camera.width, scene.camera.height);
  std::atomic<uint64_t> rays{0}, invalid{0};
  const bool needsDifferentials = std::any_of(scene.materials.begin(), scene.materials.end(),
                                              [](const Material& m) { return m.usesTextures; });
  const TileRenderer tiles{scene,
                           camera,
                           integrator,
                           film,
                           scene.render.spp,
                           settings.differentialScale,
                           needsDifferentials,
                           rays,
                           invalid};
  const int tilesX = (film.width + kTileSize - 1) / kTileSize;
  const int tilesY = (film.height + kTileSize - 1) / kTileSize;
  const int tileCount = tilesX * tilesY;
  std::atomic<int> done{0};
  std::mutex progressMutex;
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tileCount, 1),
                      [&](const tbb::blocked_range<int>& r) {
                        for (int t = r.begin(); t != r.end(); ++t) {
                          tiles.renderTile(t, tilesX);
                          const int finished = done.fetch_add(1) + 1;
                          if (progress) {
                            std::lock_guard<std::mutex> lock(progressMutex);
                            progress(static_cast<double>(finished) / tileCount);
                          }
                        }
                      });
  });
  const auto t2 = std::chrono::steady_clock::now();
  stats.cpuSeconds = processCpuSeconds() - cpu1;
  stats.buildSeconds = std::chrono::duration<double>(t1 - t0).count();
  stats.seconds = std::chrono::duration<double>(t2 - t1).count();
  stats.paths = static_cast<uint64_t>(film.width) * film.height * scene.render.spp;
  stats.rays = rays.load();
  stats.invalidSamples = invalid.load();
  stats.spp = scene.render.spp;
  stats.threads = threads;
  const SceneTriangleCounts counts = countTriangles(scene);
  stats.uniqueTriangles = counts.unique;
  stats.instances = counts.instances;
  stats.instancedTriangles = counts.instanced;
  stats.triangles = counts.rendered;
  return film;
}

}  // namespace tessera
