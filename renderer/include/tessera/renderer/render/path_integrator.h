// Unidirectional path tracer: next-event estimation at every non-specular vertex, combined
// with BSDF sampling by multiple importance sampling (Veach 1997, power heuristic, β = 2) for
// area, environment and spot-disc lights; Russian roulette after three bounces; at most
// max_depth bounces per path (pbrt-v4 convention). Light paths then have up to max_depth + 1
// segments, as in the Embree tutorial's path tracer with --max-path-length max_depth.
// Texture lookups get footprints from ray differentials (render/differentials.h).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "tessera/materials/bsdf.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/camera.h"
#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/light_sampler.h"
#include "tessera/renderer/render/ray.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/render/surface_hit.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

struct PathResult {
  glm::vec3 radiance{0.0f};
  std::array<float, kAovFloats> aovs{};  // the first hit's AOVs, each at its render/aov.h offset
  uint32_t rays = 0;                     // intersection + shadow + AO rays traced

  float* aov(Aov a) { return aovs.data() + aovInfo(a).offset; }
  const float* aov(Aov a) const { return aovs.data() + aovInfo(a).offset; }
  void setAov(Aov a, float v) { aovs[aovInfo(a).offset] = v; }
  void setAov(Aov a, const glm::vec3& v) {
    for (int c = 0; c < 3; ++c) aovs[aovInfo(a).offset + c] = v[c];
  }
};

// A path between vertices: the ray to trace next and what the estimator carries along.
struct PathState {
  Ray ray;
  RayDifferential rd;
  glm::vec3 beta{1.0f};      // throughput
  float bsdfPdf = 0.0f;      // pdf of the BSDF sample that produced `ray`
  bool specular = true;      // camera ray or delta bounce: emission counts fully
  bool followRay = false;    // differentials still follow the path (only delta bounces so far)
  glm::vec3 previous{0.0f};  // the vertex `ray` leaves from
  int depth = 0;             // index of the vertex `ray` will hit (0 = first hit)

  PathState() = default;
  PathState(const Ray& r, const RayDifferential& d)
      : ray(r), rd(d), followRay(d.valid), previous(r.origin) {}
};

// What a path's first hit reports in its AOVs (PathIntegrator::recordFirstHit): a view of the
// vertex's ShadedSurface, or the few values a constant Lambert vertex has without assembling one.
struct FirstHitSurface {
  glm::vec3 albedo{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // final shading normal (world, viewer's side)
  const float* masks = nullptr;        // mat::kMaxLayers values, or null: the base layer only
  float ambientOcclusion = 1.0f;
  float cavity = 0.0f;
  float decal = 0.0f;
  const ParallaxPoint* parallax = nullptr;  // a parallax-mapped surface's offset point, or null

  static FirstHitSurface of(const ShadedSurface& s) {
    return {mat::albedoOf(s.bsdf),
            s.normal,
            s.masks.data(),
            s.ambientOcclusion,
            s.cavity,
            s.decal,
            &s.parallax};
  }
};

// Next-event estimation at one vertex: `contribution` counts if `ray` is unoccluded (or
// without a test when shadows are off).
struct ShadowQuery {
  Ray ray;
  glm::vec3 contribution{0.0f};
  bool test = false;
};

struct IntegratorSettings {
  int maxDepth = 8;
  bool shadows = true;  // false: look-development mode, shadow rays always unoccluded
  float differentialScale = 1.0f;
  // Vertices on constant Lambert materials take scatterLambert (the same estimator and the same
  // result, with less work); false sends every vertex through the general scatter, which tests
  // use to check that the two agree.
  bool lambertVertices = true;
  // Such vertices of a packet's round are shaded side by side, vectorised (render/lambert_lanes.h:
  // again the same result); false keeps them one by one in scatterLambert (tests compare the two).
  bool lambertLanes = true;
  // Shading normals bent towards a valid reflection, and the diffuse lobe's shadowing term where
  // the shading normal left the smooth one (RenderSettings::bendNormals, ::bumpShadowing).
  bool bendNormals = true;
  bool bumpShadowing = true;
};

struct LambertLanes;  // render/lambert_lanes.h (private to the renderer's sources)
struct PacketRound;   // path_packet.cpp: tracePacket's paths and their current round

class PathIntegrator {
 public:
  PathIntegrator(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights,
                 const Camera& camera, const IntegratorSettings& settings);

  PathResult trace(Ray ray, RayDifferential rd, PathSampler& sampler) const;

  // Up to kPacketSize paths traced side by side, vertex by vertex, so that every round of
  // segments and of shadow rays goes to Embree as one packet; best when the camera rays are
  // coherent (the samples of one pixel). Each result is the one trace() gives for the same ray
  // and sampler, up to rounding in Embree's packet kernels.
  static constexpr int kPacketSize = EmbreeScene::kPacketSize;
  void tracePacket(const Ray* rays, const RayDifferential* rds, PathSampler* samplers, int count,
                   PathResult* results) const;

 private:
  // One path vertex: emission found there, shading, next-event estimation (left in `shadow`),
  // BSDF sampling and Russian roulette. Returns whether the path goes on along path.ray.
  bool scatter(PathState& path, bool found, const SurfaceHit& hit, const LightSample* light,
               PathSampler& sampler, PathResult& result, ShadowQuery& shadow) const;
  // scatter() for a vertex whose material is a constant Lambert BSDF (lambertMaterials_).
  bool scatterLambert(PathState& path, const SurfaceHit& hit, const LightSample* light,
                      PathSampler& sampler, PathResult& result, ShadowQuery& shadow) const;
  // tracePacket's steps for one round of its paths (path_packet.cpp): hit reconstruction,
  // random numbers and light samples of the round's vertices; then their shading, each vertex
  // leaving its shadow ray in the round's batch (shadeRound returns their count).
  void beginRound(PacketRound& round) const;
  int shadeRound(PacketRound& round) const;
  // The round's vertices that scatterLambert would shade and that the vectorised vertex
  // (lambert_lanes.h) covers, as the round's lanes (round.laneOf[j]: path j's lane or -1).
  // Draws their random numbers. Returns the lane count.
  int prepareLambertLanes(PacketRound& round) const;
  // The rest of scatterLambert for lane k once shadeLambertLanes has run: emission, first-hit
  // AOVs and the path's next segment (the caller takes the lane's shadow ray). Returns whether
  // the path goes on.
  bool finishLambertLane(PathState& path, const SurfaceHit& hit, const LambertLanes& lanes, int k,
                         PathResult& result) const;
  // Emission of an area light the path hit, MIS-weighted against light sampling; its texture
  // read at the parallax offset point when `parallax` (may be null) has one.
  void addEmission(const PathState& path, const SurfaceHit& hit, const glm::vec3& wo,
                   const ParallaxPoint* parallax, PathResult& result) const;
  // Emission of a spot disc (a spot light with a radius) the path's segment meets before tMax
  // (its surface hit, or infinity), MIS-weighted against light sampling: the discs are not in
  // the Embree scene, so every segment is tested against them when the scene has any.
  void addSpotDiskEmission(const PathState& path, float tMax, PathResult& result) const;
  ShadedSurface shade(const Material& material, const SurfaceHit& hit, const glm::vec3& nsFacing,
                      const glm::vec3& ng, const SurfaceDifferentials* sd, PathSampler& sampler,
                      uint32_t& rays, const glm::vec3& wo) const;
  bool surfaceDifferentials(const Ray& ray, const RayDifferential& rd, bool followRay,
                            const SurfaceHit& hit, SurfaceDifferentials& sd) const;
  void directLight(const SurfaceHit& hit, const mat::Bsdf& bsdf, const Frame& frame,
                   const glm::vec3& woLocal, const LightSample& ls, ShadowQuery& shadow) const;
  void recordFirstHit(const SurfaceHit& hit, const FirstHitSurface& s, const Ray& ray,
                      const SurfaceDifferentials* sd, PathResult& result) const;

  const Scene& scene_;
  const EmbreeScene& embree_;
  const LightSampler& lights_;
  const Camera& camera_;
  IntegratorSettings settings_;
  // Per material: its BSDF when it is the same at every hit (render/shading.h, constantBsdf).
  std::vector<std::optional<mat::Bsdf>> constantBsdfs_;
  // Per material: its constant BSDF is one Lambert lobe (and scatterLambert may shade it).
  std::vector<char> lambertMaterials_;
  // Per material: a texture it reads has a stochastic filter (ewa-stochastic), so shading it
  // draws the vertex's two texture random numbers from the path's sampler first.
  std::vector<char> stochasticMaterials_;
  // The vertex at max_depth adds only the emission it lands on; a scene where no segment can
  // meet emission (LightSampler::emissionOnRays) does not trace the segment to it.
  int lastTracedDepth_ = 0;
  // Per depth: the requests of a vertex there that PathSampler::computeAhead computes for the
  // packet (those every path at that depth makes, or may make).
  std::vector<AheadRequests> aheadRequests_;
};

}  // namespace tessera
