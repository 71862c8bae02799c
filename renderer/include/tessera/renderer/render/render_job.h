// Renders a Scene into a Film: image tiles in parallel on oneTBB, every pixel's samples
// accumulated in a fixed order by one task, so the result is independent of thread count.
#pragma once

#include <cstdint>
#include <functional>

#include "tessera/renderer/render/film.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

struct RenderStats {
  double seconds = 0.0;  // rendering only (after the BVH build)
  double buildSeconds = 0.0;
  double cpuSeconds = 0.0;  // process CPU time while rendering (all threads)
  uint64_t paths = 0;
  uint64_t rays = 0;
  uint64_t invalidSamples = 0;  // NaN/Inf path results, dropped
  int spp = 0;
  int threads = 0;
  // Geometry (countTriangles): triangles stored, placements of instanced meshes, triangles in
  // those instances, and triangles as rendered (world-space shapes' plus instanced).
  uint64_t uniqueTriangles = 0;
  uint64_t instances = 0;
  uint64_t instancedTriangles = 0;
  uint64_t triangles = 0;
};

// Called from worker threads, serialised, with the fraction of work done (0..1].
using ProgressCallback = std::function<void(double fraction)>;

Film renderScene(const Scene& scene, RenderStats& stats, const ProgressCallback& progress = {});

}  // namespace tessera
