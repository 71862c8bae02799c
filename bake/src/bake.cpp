// bakeShape (bake/bake.h): coverage and padding of the shape's UVs, then each map evaluated at
// every covered texel in parallel and copied into the padding rings.
#include "tessera/bake/bake.h"

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "bake_job.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/geometry/mesh_curvature.h"
#include "tessera/renderer/render/denormals.h"

namespace tessera::bake {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void checkRequest(const BakeRequest& r) {
  if (!r.scene) throw std::invalid_argument("bakeShape: no scene");
  if (r.shape < 0 || r.shape >= static_cast<int>(r.scene->shapes.size()))
    throw InputError("bake: no shape " + std::to_string(r.shape));
  const Shape& s = r.scene->shapes[r.shape];
  if (s.mesh.uvs.empty()) throw InputError(s.jsonPath + ": the shape has no UVs to bake into");
  if (!s.instances.empty())
    throw InputError(s.jsonPath + ": an instanced mesh (placed " +
                     std::to_string(s.instances.size()) + " times) cannot be baked");
  const BakeSettings& b = r.settings;
  if (b.resolution < 1 || b.resolution > kMaxBakeResolution)
    throw InputError("bake: resolution must be in 1.." + std::to_string(kMaxBakeResolution));
  if (b.aoRays < 1 || b.aoRays > 256) throw InputError("bake: rays must be in 1..256");
  if (!(b.aoRadius > 0.0f)) throw InputError("bake: the AO radius must be > 0");
  if (b.padding < 0) throw InputError("bake: padding must be >= 0");
}

bool needsCurvature(const std::vector<BakeMapKind>& maps) {
  for (BakeMapKind k : maps)
    if (k == BakeMapKind::Cavity || k == BakeMapKind::Curvature) return true;
  return false;
}

// Evaluates the maps of one pass at the covered texels (in parallel; one TexelContext per
// texel, so the maps reading the flattened stack share its shading) and pads them.
void bakePass(const BakeJob& job, const UvCoverage& coverage, const std::vector<int>& covered,
              const std::vector<int>& padding, tbb::task_arena& arena,
              const std::vector<BakedMap*>& maps, const std::function<void(std::size_t)>& done) {
  const std::size_t n = static_cast<std::size_t>(coverage.resolution) * coverage.resolution;
  for (BakedMap* map : maps) {
    const BakeMapInfo& info = bakeMapInfo(map->kind);
    requireMemory(n * info.channels * sizeof(float),
                  "bake: the " + std::string(info.name) + " map");
    map->texels.assign(n * info.channels, 0.0f);
  }
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, covered.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t k = range.begin(); k != range.end(); ++k) {
                          const int i = covered[k];
                          RayHit h;
                          h.shape = job.shape;
                          h.triangle = coverage.triangle[i];
                          h.b1 = coverage.barycentrics[i].x;
                          h.b2 = coverage.barycentrics[i].y;
                          const TexelContext ctx{
                              job, makeSurfaceHit(job.scene, h), static_cast<std::uint64_t>(i), {}};
                          for (BakedMap* map : maps) {
                            const int channels = bakeMapInfo(map->kind).channels;
                            evaluateMap(map->kind, ctx, &map->texels[i * channels]);
                          }
                        }
                        done(range.size());
                      });
  });
  for (BakedMap* map : maps) {
    const int channels = bakeMapInfo(map->kind).channels;
    for (std::size_t j = 0; j < n; ++j) {
      const int s = padding[j];
      if (s < 0 || s == static_cast<int>(j)) continue;
      for (int c = 0; c < channels; ++c)
        map->texels[j * channels + c] = map->texels[s * channels + c];
    }
  }
}

// The passes over the texels: one for every map that reads the flattened stack, then one per
// other map; each a list of indices into `maps`.
std::vector<std::vector<std::size_t>> bakePasses(const std::vector<BakeMapKind>& maps,
                                                 const BakeJob& job) {
  std::vector<std::vector<std::size_t>> passes(1);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    if (readsFlattenedStack(maps[i], job))
      passes[0].push_back(i);
    else
      passes.push_back({i});
  }
  if (passes[0].empty()) passes.erase(passes.begin());
  return passes;
}

}  // namespace

BakeResult bakeShape(const BakeRequest& request, const BakeProgress& progress) {
  checkRequest(request);
  const Scene& scene = *request.scene;
  const Shape& shape = scene.shapes[request.shape];
  const BakeSettings& settings = request.settings;
  BakeResult result;
  result.resolution = settings.resolution;
  result.boundsMin = result.boundsMax =
      shape.mesh.positions.empty() ? glm::vec3(0.0f) : shape.mesh.positions[0];
  for (const glm::vec3& p : shape.mesh.positions) {
    result.boundsMin = glm::min(result.boundsMin, p);
    result.boundsMax = glm::max(result.boundsMax, p);
  }
  result.cage = settings.cage > 0.0f ? settings.cage
                                     : 0.02f * glm::length(result.boundsMax - result.boundsMin);

  const int threads = settings.threads > 0
                          ? settings.threads
                          : static_cast<int>(tbb::this_task_arena::max_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(threads);
  DenormalsOff denormals(arena);

  const auto rasterStart = std::chrono::steady_clock::now();
  const UvCoverage coverage =
      rasterizeUvs(shape.mesh.uvs, shape.mesh.triangles, settings.resolution);
  const std::vector<int> padding = paddingSources(coverage, settings.padding);
  std::vector<int> covered;
  covered.reserve(coverage.coveredTexels);
  for (std::size_t i = 0; i < coverage.triangle.size(); ++i) {
    if (coverage.triangle[i] >= 0)
      covered.push_back(static_cast<int>(i));
    else if (padding[i] >= 0)
      ++result.paddedTexels;
  }
  result.coveredTexels = coverage.coveredTexels;
  result.overlappingTexels = coverage.overlappingTexels;
  result.skippedTriangles = coverage.skippedTriangles;
  result.rasterSeconds = secondsSince(rasterStart);

  std::unique_ptr<EmbreeScene> embree, highEmbree;
  arena.execute([&] {
    embree = std::make_unique<EmbreeScene>(scene, threads);
    if (request.highPoly.scene)
      highEmbree = std::make_unique<EmbreeScene>(*request.highPoly.scene, threads);
  });
  const EmbreeOcclusion query(*embree);
  std::vector<float> curvature = shape.curvature;
  if (curvature.empty() && needsCurvature(request.maps)) curvature = meanCurvature(shape.mesh);
  const BakeJob job{scene,
                    request.shape,
                    query,
                    request.highPoly.scene,
                    highEmbree.get(),
                    curvature,
                    glm::transpose(glm::mat3(request.objectToWorld)),
                    result.cage,
                    result.boundsMin,
                    result.boundsMax,
                    settings};

  std::mutex progressLock;
  std::size_t doneTexels = 0;
  const std::vector<std::vector<std::size_t>> passes = bakePasses(request.maps, job);
  const double total = static_cast<double>(covered.size() * passes.size());
  auto done = [&](std::size_t count) {
    if (!progress || total <= 0.0) return;
    const std::lock_guard<std::mutex> lock(progressLock);
    doneTexels += count;
    progress(static_cast<double>(doneTexels) / total);
  };
  for (BakeMapKind kind : request.maps) result.maps.push_back({kind, {}, 0.0, 0});
  for (std::size_t p = 0; p < passes.size(); ++p) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<BakedMap*> maps;
    for (std::size_t i : passes[p]) maps.push_back(&result.maps[i]);
    bakePass(job, coverage, covered, padding, arena, maps, done);
    const double seconds = secondsSince(t0);
    for (BakedMap* map : maps) {
      map->seconds = seconds;
      map->pass = static_cast<int>(p);
    }
  }
  return result;
}

}  // namespace tessera::bake
