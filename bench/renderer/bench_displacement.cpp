// bench_displacement [--json] [--threads N]: a 10 086-face cube-sphere, Catmull-Clark, two
// displacement layers (bricks + stones, 512^2, EWA weight-map filtering), ~2 M triangles.
// Reports tessellate+displace throughput (single thread), the BVH build time, and memory per
// triangle: our arrays (exact capacities) + Embree's own allocations (device memory monitor),
// for two BVH set-ups: the renderer's (copied buffers, build quality high) and a lean one
// (shared buffers, build quality medium). Peak RSS growth (getrusage) is reported as a check.
#include <embree3/rtcore.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "tessera/geometry/subdivision.h"
#include "tessera/renderer/render/embree_scene.h"

namespace {

using namespace tessera;
using Clock = std::chrono::steady_clock;

std::atomic<int64_t> gEmbreeBytes{0}, gEmbreePeak{0};

bool monitorMemory(void*, ssize_t bytes, bool) {
  const int64_t now = gEmbreeBytes += bytes;
  int64_t peak = gEmbreePeak.load();
  while (now > peak && !gEmbreePeak.compare_exchange_weak(peak, now)) {
  }
  return true;
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

long maxRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

template <class T>
size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

size_t meshBytes(const TriangleMesh& m) {
  return bytesOf(m.positions) + bytesOf(m.normals) + bytesOf(m.uvs) + bytesOf(m.colors) +
         bytesOf(m.triangles) + bytesOf(m.triangleMaterial);
}

struct BvhResult {
  double buildSeconds = 0.0;
  int64_t embreePeakBytes = 0;   // during the build
  int64_t embreeFinalBytes = 0;  // after it (what stays allocated while rendering)
};

// Builds a one-geometry Embree scene; `shared` = use the mesh arrays in place.
BvhResult buildBvh(const TriangleMesh& mesh, bool shared, RTCBuildQuality quality,
                   RTCSceneFlags flags, int threads) {
  const std::string config = "threads=" + std::to_string(threads);
  RTCDevice device = rtcNewDevice(config.c_str());
  gEmbreeBytes = 0;
  gEmbreePeak = 0;
  rtcSetDeviceMemoryMonitorFunction(device, monitorMemory, nullptr);
  const auto t0 = Clock::now();
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, quality);
  rtcSetSceneFlags(scene, flags);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (shared) {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh.positions.data(), 0, sizeof(glm::vec3), mesh.positions.size());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh.triangles.data(), 0, sizeof(glm::uvec3), mesh.triangles.size());
  } else {
    void* v = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                      sizeof(glm::vec3), mesh.positions.size());
    std::memcpy(v, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    void* t = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                      sizeof(glm::uvec3), mesh.triangles.size());
    std::memcpy(t, mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  BvhResult r;
  r.buildSeconds = seconds(t0, Clock::now());
  r.embreePeakBytes = gEmbreePeak.load();
  r.embreeFinalBytes = gEmbreeBytes.load();
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return r;
}

std::shared_ptr<const tex::Texture> texture(const std::vector<float>& h, int size) {
  return tex::Texture::fromPixels(size, size, 1, h.data(), tex::TextureDesc{});
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) json = true;
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
  }
  // Inputs: 6 * 41^2 = 10 086 control quads; rate 11 per edge -> 242 triangles per quad.
  const ControlMesh control = makeControlCubeSphere(41);
  const int size = 512;
  const DisplacementLayer layers[2] = {
      {texture(makeBrickHeightMap(size, 16), size), 0, 0.02f, 0.5f, {}},
      {texture(makeStoneHeightMap(size, 12, 3u), size), 0, 0.01f, 0.5f, {}}};
  tex::prepareFilter(layers[0].filter);
  SubdivisionDesc desc;
  desc.level = 4;                   // 16 segments per edge ...
  desc.triangleBudget = 2'600'000;  // ... scaled down to 11 by the budget: 2.44 M triangles

  // Tessellate + displace (single thread), with the RSS growth it causes.
  const long rss0 = maxRssKb();
  const auto t0 = Clock::now();
  TessellationStats stats;
  const TriangleMesh mesh =
      tessellate(control, glm::mat4(1.0f), desc, layers, nullptr, "bench", &stats);
  const double tessSeconds = seconds(t0, Clock::now());
  const long rss1 = maxRssKb();
  const double tris = double(mesh.triangles.size());
  const size_t arrays = meshBytes(mesh);

  // The lean build first: max RSS only grows, so rss2 - rss0 is the lean set-up's real peak.
  const BvhResult lean =
      buildBvh(mesh, true, RTC_BUILD_QUALITY_MEDIUM, RTC_SCENE_FLAG_COMPACT, threads);
  const long rss2 = maxRssKb();
  // What EmbreeScene does for a scene of this size (renderer/render/embree_scene.cpp): shared
  // buffers, robust traversal, and above kLargeSceneTriangles a compact medium-quality BVH.
  const bool large = mesh.triangles.size() > kLargeSceneTriangles;
  const BvhResult renderer = buildBvh(
      mesh, true, large ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH,
      large ? RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT) : RTC_SCENE_FLAG_ROBUST,
      threads);
  const double rendererBpt = (double(arrays) + double(renderer.embreePeakBytes)) / tris;
  const double leanBpt = (double(arrays) + double(lean.embreePeakBytes)) / tris;
  const double rendererFinal = double(renderer.embreeFinalBytes) / tris;
  const double leanFinal = double(lean.embreeFinalBytes) / tris;
  if (json) {
    std::printf(
        "{\"control_faces\": %zu, \"triangles\": %zu, \"vertices\": %zu, \"edge_rate\": %d,\n"
        " \"tessellate_seconds\": %.4f, \"triangles_per_second\": %.0f, \"threads\": 1,\n"
        " \"mesh_bytes_per_triangle\": %.2f,\n"
        " \"bvh_renderer\": {\"build_seconds\": %.4f, \"embree_bytes_per_triangle\": %.2f,"
        " \"total_bytes_per_triangle\": %.2f, \"embree_final_bytes_per_triangle\": %.2f,"
        " \"threads\": %d},\n"
        " \"bvh_lean\": {\"build_seconds\": %.4f, \"embree_bytes_per_triangle\": %.2f,"
        " \"total_bytes_per_triangle\": %.2f, \"embree_final_bytes_per_triangle\": %.2f,"
        " \"threads\": %d},\n"
        " \"rss_growth_tessellate_bytes_per_triangle\": %.2f,"
        " \"rss_growth_with_lean_bvh_bytes_per_triangle\": %.2f}\n",
        stats.controlFaces, mesh.triangles.size(), mesh.positions.size(), stats.maxEdgeRate,
        tessSeconds, tris / tessSeconds, double(arrays) / tris, renderer.buildSeconds,
        double(renderer.embreePeakBytes) / tris, rendererBpt, rendererFinal, threads,
        lean.buildSeconds, double(lean.embreePeakBytes) / tris, leanBpt, leanFinal, threads,
        double(rss1 - rss0) * 1024.0 / tris, double(rss2 - rss0) * 1024.0 / tris);
  } else {
    std::printf("control faces %zu -> %zu triangles, %zu vertices (edge rate %d)\n",
                stats.controlFaces, mesh.triangles.size(), mesh.positions.size(),
                stats.maxEdgeRate);
    std::printf("tessellate+displace: %.3f s = %.2f M triangles/s (1 thread)\n", tessSeconds,
                tris / tessSeconds * 1e-6);
    std::printf("mesh arrays: %.1f bytes/triangle\n", double(arrays) / tris);
    std::printf(
        "BVH as the renderer builds it (copy, high, %d threads): %.3f s, Embree %.1f B/tri,"
        " total %.1f B/tri; after the build Embree keeps %.1f B/tri\n",
        threads, renderer.buildSeconds, double(renderer.embreePeakBytes) / tris, rendererBpt,
        rendererFinal);
    std::printf(
        "BVH lean (shared buffers, compact, medium, %d threads): %.3f s, Embree %.1f B/tri,"
        " total %.1f B/tri; after the build Embree keeps %.1f B/tri\n",
        threads, lean.buildSeconds, double(lean.embreePeakBytes) / tris, leanBpt, leanFinal);
    std::printf("peak RSS growth: tessellation %.1f B/tri, tessellation + lean BVH %.1f B/tri\n",
                double(rss1 - rss0) * 1024.0 / tris, double(rss2 - rss0) * 1024.0 / tris);
  }
  return 0;
}
