// Renders a Scene into a Film: image tiles in parallel on oneTBB, every pixel's samples
// accumulated in a fixed order by one task, so the result is independent of thread count.
// The image is rendered in passes of 16 samples per pixel (one integrator packet) over all
// tiles; a render stopped through RenderControl::cancel keeps the passes complete so far.
// With render.region set only that rectangle of the frame is rendered (the film holds it,
// Film::dataWindow), each of its pixels bit-identical to the same pixel of the whole frame;
// progress and RenderStats count its pixels only. RenderControl::samples renders a range of
// each pixel's samples; the sums are exact (pixel_sums.h), so split or resumed renders add up to
// the same image bit for bit.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "tessera/renderer/render/film.h"
#include "tessera/renderer/render/pixel_sums.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

struct RenderStats {
  double seconds = 0.0;       // rendering only (after the BVH build)
  double buildSeconds = 0.0;  // the light sampler and the Embree BVH
  // Set by the caller, not by renderScene: reading the scene and buildScene (meshes,
  // textures), and the part of it spent loading images (Scene::textureLoadSeconds).
  double loadSeconds = 0.0;
  double textureLoadSeconds = 0.0;
  double cpuSeconds = 0.0;  // process CPU time while rendering (all threads)
  uint64_t paths = 0;
  uint64_t rays = 0;
  uint64_t invalidSamples = 0;  // NaN/Inf path results, dropped
  int spp = 0;                  // samples per pixel in the film: sppRequested unless interrupted
  int sppRequested = 0;         // the scene's render.spp
  bool interrupted = false;     // cancelled before every sample was taken (spp < sppRequested)
  int threads = 0;
  // Geometry (countTriangles): triangles stored, placements of instanced meshes, triangles in
  // those instances, and triangles as rendered (world-space shapes' plus instanced).
  uint64_t uniqueTriangles = 0;
  uint64_t instances = 0;
  uint64_t instancedTriangles = 0;
  uint64_t triangles = 0;
};

// Samples [first, end) of each pixel, by sample index (the random streams are keyed by it).
struct SampleRange {
  int first = 0;
  int end = 0;
  int count() const { return end - first; }
  bool operator==(const SampleRange&) const = default;
};

// The exact sums of a film's pixels (render/pixel_sums.h, in Film::index order) and the samples
// every one of them holds.
struct FilmSums {
  SumPlanes pixels;
  SampleRange held;
  // Empty: every pixel holds exactly `held`. Otherwise each pixel's samples end here (>=
  // held.end): a render cancelled in a pass leaves the tiles that started it one pass ahead.
  std::vector<int> ends;
};

// Called from worker threads, serialised, with the fraction of work done (0..1].
using ProgressCallback = std::function<void(double fraction)>;

// How a caller follows and stops a render.
struct RenderControl {
  ProgressCallback progress;
  // Called once on the calling thread when the scene is prepared (BVH built), just before the
  // first sample.
  std::function<void()> started;
  // Polled before each tile of each pass, from worker threads: once it is true the render
  // stops after the tiles in progress, and the film holds the means of the passes complete in
  // every pixel (RenderStats::spp of them, a multiple of 16; 0 and a black film if the first
  // pass was not complete). May be set from a signal handler (it is lock-free).
  const std::atomic<bool>* cancel = nullptr;
  // The samples to take of every pixel; end 0 means the scene's render.spp. Passes stay on the
  // 16-sample grid of sample indices (a range 10..40 takes 10..16, 16..32, 32..40), so a pass
  // boundary of a split render is one of the whole render's.
  SampleRange samples;
  // When set, the render keeps its exact sums here (allocated if empty). Sums given on entry
  // (a resumed render: the same rectangle, held.end == samples.first) are added to, and the film
  // gets the means of everything held. On return `held` says which samples the sums hold: all
  // of them unless cancelled (then whole passes, and `ends` the pixels one pass further on).
  FilmSums* sums = nullptr;
};

// Memory of a render's film in bytes, including the exact per-pixel sums (pixel_sums.h) that a
// render of more than one pass (spp > 16) keeps between passes (saturating, see
// core/memory_budget.h).
std::uint64_t filmMemoryBytes(int width, int height, int spp);

Film renderScene(const Scene& scene, RenderStats& stats, const ProgressCallback& progress = {});
Film renderScene(const Scene& scene, RenderStats& stats, const RenderControl& control);

}  // namespace tessera
