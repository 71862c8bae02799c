// PathIntegrator's packet loop (tracePacket) and its constant-Lambert vertex, one path at a time
// (scatterLambert) or a round's paths at once (prepareLambertLanes, shadeLambertLanes in
// lambert_lanes.cpp, finishLambertLane) with the same result bit for bit. The lanes' glue is in
// this file so that it inlines into the packet loop (and its AVX2 clone).
#include <algorithm>
#include <cmath>
#include <limits>

#include "lambert_lanes.h"
#include "path_vertex.h"
#include "tessera/core/isa.h"
#include "tessera/materials/normal_mapping.h"
#include "tessera/renderer/render/path_integrator.h"

namespace tessera {

using path_vertex::kUp;
using path_vertex::leaveVertex;
using path_vertex::maxComponent;
using path_vertex::powerHeuristic;
using path_vertex::shadowRay;

namespace {

// The shading normal of a Lambert vertex seen along wo: two-sided (never transmissive), so
// flipped towards the viewer (`smooth`), then bent towards a valid reflection where it is not
// the geometric normal (flat shading never needs the bend).
struct LambertNormal {
  glm::vec3 smooth, normal;
  bool bent = false;  // the bend was applied (it may still have left the normal as it was)
};
inline LambertNormal lambertNormal(const SurfaceHit& hit, const glm::vec3& wo, bool bendNormals) {
  const bool front = glm::dot(hit.geometricNormal, wo) >= 0.0f;
  LambertNormal n;
  n.smooth = hit.shadingNormal * (front ? 1.0f : -1.0f);
  n.normal = n.smooth;
  n.bent = bendNormals && hit.shadingNormal != hit.geometricNormal;
  if (n.bent) {
    n.normal = mat::bendTowardsValidReflection(
        n.smooth, front ? hit.geometricNormal : -hit.geometricNormal, wo);
  }
  return n;
}

// The albedo of a constant Lambert BSDF at a hit: its base colour times the vertex colour,
// within [0, 1] (mat::albedoOf of shadeConstant's BSDF).
inline glm::vec3 lambertAlbedo(const mat::Bsdf& bsdf, const SurfaceHit& hit) {
  return glm::clamp(bsdf.baseColor * hit.vertexColor, 0.0f, 1.0f);
}

// A round's next-event shadow rays as one Embree packet, each with the path it belongs to and
// the contribution it adds if unoccluded. (The count is the caller's: a local the compiler
// keeps in a register across the calls that shade vertices.)
struct ShadowBatch {
  RayPacket rays;
  std::array<int, PathIntegrator::kPacketSize> owner;
  std::array<glm::vec3, PathIntegrator::kPacketSize> contribution;

  void set(int k, int path, const glm::vec3& origin, const glm::vec3& direction, float tMax,
           const glm::vec3& c) {
    rays.set(k, origin, direction, tMax);
    owner[k] = path;
    contribution[k] = c;
  }
  // Traces rays 0 .. count - 1 and adds each unoccluded contribution to its path's result.
  void resolve(const EmbreeScene& embree, int count, PathResult* results) {
    std::array<bool, PathIntegrator::kPacketSize> blocked;
    embree.occludedPacket(rays, count, /*coherent=*/false, blocked.data());
    for (int k = 0; k < count; ++k) {
      PathResult& r = results[owner[k]];
      ++r.rays;
      if (!blocked[k]) r.radiance += contribution[k];
    }
  }
};

// The round's paths that found a surface begin their vertex there (vertexLanes: their
// indices, in order); returns how many.
inline int beginVertices(const PathState* paths, const int* live, int liveCount, const bool* found,
                         PathSampler* samplers, int* vertexLanes) {
  int vertexCount = 0;
  for (int j = 0; j < liveCount; ++j) {
    if (!found[j]) continue;
    samplers[live[j]].beginVertex(paths[live[j]].depth);
    vertexLanes[vertexCount++] = live[j];
  }
  return vertexCount;
}

// A path's state at its camera ray, set field by field: assigning a constructed PathState goes
// through a stack temporary whose overlapping copies stall store-to-load forwarding.
inline void startPath(PathState& path, const Ray& ray, const RayDifferential& rd) {
  path.ray = ray;
  path.rd = rd;
  path.beta = glm::vec3(1.0f);
  path.bsdfPdf = 0.0f;
  path.specular = true;
  path.followRay = rd.valid;
  path.previous = ray.origin;
  path.depth = 0;
}

}  // namespace

// scatter() specialised to a constant Lambert BSDF: the same estimator with the same random
// numbers and the same floating-point operations, hence the same result, without what the
// general path spends on a BSDF it has to assemble and dispatch on. A Lambert lobe depends only
// on the z components of the local directions (their cosines with the shading normal), so only
// those are formed, and the shading frame only to turn the sampled direction into world space.
TESSERA_ISA_CLONES bool PathIntegrator::scatterLambert(PathState& path, const SurfaceHit& hit,
                                                       const LightSample* light,
                                                       PathSampler& sampler, PathResult& result,
                                                       ShadowQuery& shadow) const {
  const glm::vec3 wo = -path.ray.direction;
  if (hit.emitter >= 0) addEmission(path, hit, wo, nullptr, result);
  const auto [smooth, normal, bent] = lambertNormal(hit, wo, settings_.bendNormals);
  // A bent normal gives the lobe the shadowing term of the general path (Bsdf::smoothNormal), in
  // the same local frame (built here only for a bent normal: rare, off the common path).
  const bool shadowed = settings_.bumpShadowing && bent && normal != smooth;
  const glm::vec3 smoothLocal = shadowed ? Frame::fromNormal(normal).toLocal(smooth) : kUp;
  const glm::vec3 albedo = lambertAlbedo(*constantBsdfs_[hit.material], hit);
  if (path.depth == 0) {
    FirstHitSurface first;
    first.albedo = albedo;
    first.normal = normal;
    recordFirstHit(hit, first, path.ray, nullptr, result);
  }
  if (path.depth == settings_.maxDepth) return false;
  const float cosWo = glm::dot(wo, normal);
  const bool scatters = luminance(albedo) > 0.0f;
  // Next-event estimation (directLight with f = albedo / pi and pdf = cos / pi).
  if (light) {
    const float cosWi = glm::dot(light->direction, normal);
    glm::vec3 f = cosWo > 0.0f && cosWi > 0.0f ? albedo * kInvPi : glm::vec3(0.0f);
    if (shadowed) {
      f *=
          mat::bumpShadowing(smoothLocal, kUp, Frame::fromNormal(normal).toLocal(light->direction));
    }
    if (maxComponent(f) > 0.0f) {
      const float weight = light->delta ? 1.0f : powerHeuristic(light->pdf, cosWi * kInvPi);
      shadow.contribution = f * light->radiance * (std::abs(cosWi) * weight / light->pdf);
      shadow.test = settings_.shadows;
      if (shadow.test) shadow.ray = shadowRay(hit, *light);
    }
  }
  shadow.contribution *= path.beta;
  // BSDF sampling: a cosine-lobe direction, weight f cos / pdf = albedo. One lobe: its number
  // is skipped, keeping the random sequence of the general path.
  if (path.depth == lastTracedDepth_) return false;
  sampler.seek(VertexDimension::Bsdf);
  sampler.skip();
  const glm::vec2 u = sampler.uniform2();
  if (cosWo <= 0.0f || !scatters) return false;
  const glm::vec3 wiLocal = sampleCosineHemisphere(u);
  const float pdf = wiLocal.z * kInvPi;
  if (!(pdf > 0.0f)) return false;
  path.beta *= shadowed ? albedo * mat::bumpShadowing(smoothLocal, kUp, wiLocal) : albedo;
  path.specular = false;
  path.bsdfPdf = pdf;
  path.followRay = false;
  return leaveVertex(path, hit, Frame::fromNormal(normal).toWorld(wiLocal), sampler);
}

// The paths of one tracePacket call and the state of their current round: path live[j] is
// the j-th still going; per j its segment's hit, surface and light sample.
struct PacketRound {
  static constexpr int kSize = PathIntegrator::kPacketSize;
  PathSampler* samplers = nullptr;
  PathResult* results = nullptr;
  std::array<PathState, kSize> paths;
  std::array<int, kSize> live;
  int liveCount = 0;
  std::array<int, kSize> vertexLanes;  // the live paths at a vertex this round, in order
  int vertexCount = 0;
  RayPacket segments;
  std::array<RayHit, kSize> hits;
  std::array<bool, kSize> found, lightFound;
  std::array<SurfaceHit, kSize> surfaces;
  std::array<LightSample, kSize> lightSamples;
  ShadowBatch shadows;
  // Zeroed once: lanes past a round's count are computed from values nobody reads.
  LambertLanes lambert{};
  std::array<int8_t, kSize> laneOf;  // path j's Lambert lane, or -1
};

[[gnu::always_inline]] inline int PathIntegrator::prepareLambertLanes(PacketRound& r) const {
  LambertLanes& lanes = r.lambert;
  const int depth = r.paths[r.vertexLanes[0]].depth;
  lanes.shadows = settings_.shadows;
  lanes.scatters = depth != lastTracedDepth_;
  lanes.roulette = depth + 1 > 3;
  int count = 0;
  for (int j = 0; j < r.liveCount; ++j) {
    r.laneOf[j] = -1;
    const SurfaceHit& hit = r.surfaces[j];
    if (!r.found[j] || !lambertMaterials_[hit.material]) continue;
    const PathState& path = r.paths[r.live[j]];
    const glm::vec3 wo = -path.ray.direction;
    const LambertNormal n = lambertNormal(hit, wo, settings_.bendNormals);
    // A bent normal with bump shadowing keeps to scatterLambert (its extra terms are not here).
    if (settings_.bumpShadowing && n.bent && n.normal != n.smooth) continue;
    const int k = count++;
    r.laneOf[j] = static_cast<int8_t>(k);
    storeLane(path.ray.direction, lanes.dirX, lanes.dirY, lanes.dirZ, k);
    storeLane(hit.position, lanes.pX, lanes.pY, lanes.pZ, k);
    storeLane(hit.geometricNormal, lanes.ngX, lanes.ngY, lanes.ngZ, k);
    storeLane(n.normal, lanes.nX, lanes.nY, lanes.nZ, k);
    storeLane(lambertAlbedo(*constantBsdfs_[hit.material], hit), lanes.albedoR, lanes.albedoG,
              lanes.albedoB, k);
    storeLane(path.beta, lanes.betaR, lanes.betaG, lanes.betaB, k);
    const LightSample& ls = r.lightSamples[j];
    lanes.lightFound[k] = r.lightFound[j];
    lanes.lightDelta[k] = ls.delta;
    storeLane(ls.direction, lanes.lX, lanes.lY, lanes.lZ, k);
    storeLane(ls.radiance, lanes.lR, lanes.lG, lanes.lB, k);
    lanes.lDistance[k] = ls.distance;
    lanes.lPdf[k] = ls.pdf;
    // The vertex's requests in scatterLambert's order: the BSDF lobe (skipped: one lobe) and
    // direction, then Russian roulette (drawn here even for a path that ends before it: no
    // later request of that path is made, so no number moves).
    PathSampler& sampler = r.samplers[r.live[j]];
    if (lanes.scatters) {
      sampler.seek(VertexDimension::Bsdf);
      sampler.skip();
      const glm::vec2 u = sampler.uniform2();
      lanes.u0[k] = u.x;
      lanes.u1[k] = u.y;
      if (lanes.roulette) {
        sampler.seek(VertexDimension::Roulette);
        lanes.uRoulette[k] = sampler.uniform();
      }
    }
  }
  lanes.count = count;
  return count;
}

[[gnu::always_inline]] inline bool PathIntegrator::finishLambertLane(PathState& path,
                                                                     const SurfaceHit& hit,
                                                                     const LambertLanes& lanes,
                                                                     int k,
                                                                     PathResult& result) const {
  // What scatterLambert does besides the lanes' arithmetic, in its order.
  if (hit.emitter >= 0) addEmission(path, hit, -path.ray.direction, nullptr, result);
  if (path.depth == 0) {
    FirstHitSurface first;
    first.albedo = loadLane(lanes.albedoR, lanes.albedoG, lanes.albedoB, k);
    first.normal = loadLane(lanes.nX, lanes.nY, lanes.nZ, k);
    recordFirstHit(hit, first, path.ray, nullptr, result);
  }
  if (!lanes.more[k]) return false;
  path.beta = loadLane(lanes.newBetaR, lanes.newBetaG, lanes.newBetaB, k);
  path.specular = false;
  path.bsdfPdf = lanes.bsdfPdf[k];
  path.followRay = false;
  path.previous = hit.position;
  path.ray.origin = loadLane(lanes.oX, lanes.oY, lanes.oZ, k);
  path.ray.direction = loadLane(lanes.wiX, lanes.wiY, lanes.wiZ, k);
  path.ray.tMax = std::numeric_limits<float>::infinity();
  ++path.depth;
  return true;
}

// Hit reconstruction and the next-event light sample of all the round's vertices first:
// independent short loop iterations, whose dependent loads and square roots the CPU overlaps
// across vertices; the other steps of scatter are not staged this way (their state is large and
// they are long). The light sample takes the vertex's first two requests (selection and point),
// drawn only where a choice needs them.
[[gnu::always_inline]] inline void PathIntegrator::beginRound(PacketRound& r) const {
  const int liveCount = r.liveCount;
  PathSampler* const samplers = r.samplers;
  // Spot discs are not in the Embree scene: each segment is tested against them here, in a
  // loop of its own so that scenes without any keep the staged loop below as it is.
  if (lights_.hasSpotDisks()) {
    for (int j = 0; j < liveCount; ++j) {
      const float tMax = r.found[j] ? r.hits[j].t : std::numeric_limits<float>::infinity();
      addSpotDiskEmission(r.paths[r.live[j]], tMax, r.results[r.live[j]]);
    }
  }
  // The vertex's random numbers for all its paths at once (render/sampler.h).
  r.vertexCount = beginVertices(r.paths.data(), r.live.data(), liveCount, r.found.data(), samplers,
                                r.vertexLanes.data());
  if (r.vertexCount > 0) {
    const int depth = r.paths[r.vertexLanes[0]].depth;
    PathSampler::computeAhead(
        samplers, r.vertexLanes.data(), r.vertexCount,
        aheadRequests_[std::min<std::size_t>(depth, aheadRequests_.size() - 1)]);
  }
  for (int j = 0; j < liveCount; ++j) {
    // An escaped path has no vertex and no light sample (scatter reads neither).
    r.lightFound[j] = false;
    if (!r.found[j]) continue;
    r.surfaces[j] = makeSurfaceHit(scene_, r.hits[j]);
    r.lightFound[j] =
        lights_.sample(r.surfaces[j].position, samplers[r.live[j]], r.lightSamples[j]);
  }
}

// Each vertex of the round shaded: the constant-Lambert ones side by side (render/lambert_lanes.h;
// not at max_depth, where a vertex only adds emission and AOVs), the others one by one. Each
// leaves its shadow ray in the round's batch (returns their count); the paths that go on stay
// in `live`, in order.
[[gnu::always_inline]] inline int PathIntegrator::shadeRound(PacketRound& r) const {
  // The round's counts and arrays as locals: the calls below take references into `r`, after
  // which members would be read again.
  const int liveCount = r.liveCount;
  PathSampler* const samplers = r.samplers;
  PathResult* const results = r.results;
  int lambertCount = 0;
  if (settings_.lambertLanes && r.vertexCount > 0 &&
      r.paths[r.vertexLanes[0]].depth != settings_.maxDepth) {
    lambertCount = prepareLambertLanes(r);
    if (lambertCount > 0) shadeLambertLanes(r.lambert);
  }
  const LambertLanes& lanes = r.lambert;
  int next = 0, shadowCount = 0;
  // A vertex's next-event contribution: behind its shadow ray, or added now (no ray to test).
  const auto nextEvent = [&](int i, bool test, const glm::vec3& origin, const glm::vec3& direction,
                             float tMax, const glm::vec3& contribution) {
    if (test) {
      r.shadows.set(shadowCount++, i, origin, direction, tMax, contribution);
    } else {
      results[i].radiance += contribution;
    }
  };
  for (int j = 0; j < liveCount; ++j) {
    const int i = r.live[j];
    PathResult& result = results[i];
    ++result.rays;
    if (lambertCount > 0 && r.laneOf[j] >= 0) {
      const int k = r.laneOf[j];
      if (finishLambertLane(r.paths[i], r.surfaces[j], lanes, k, result)) r.live[next++] = i;
      nextEvent(i, lanes.shadowTest[k] != 0, loadLane(lanes.sOX, lanes.sOY, lanes.sOZ, k),
                loadLane(lanes.sDX, lanes.sDY, lanes.sDZ, k), lanes.sTMax[k],
                loadLane(lanes.cR, lanes.cG, lanes.cB, k));
      continue;
    }
    ShadowQuery shadow;
    const LightSample* light = r.lightFound[j] ? &r.lightSamples[j] : nullptr;
    PathState& path = r.paths[i];
    const SurfaceHit& hit = r.surfaces[j];
    const bool more = r.found[j] && lambertMaterials_[hit.material]
                          ? scatterLambert(path, hit, light, samplers[i], result, shadow)
                          : scatter(path, r.found[j], hit, light, samplers[i], result, shadow);
    nextEvent(i, shadow.test, shadow.ray.origin, shadow.ray.direction, shadow.ray.tMax,
              shadow.contribution);
    if (more) r.live[next++] = i;
  }
  r.liveCount = next;
  return shadowCount;
}

TESSERA_ISA_CLONES void PathIntegrator::tracePacket(const Ray* rays, const RayDifferential* rds,
                                                    PathSampler* samplers, int count,
                                                    PathResult* results) const {
  PacketRound r;
  r.samplers = samplers;
  r.results = results;
  for (int i = 0; i < count; ++i) {
    startPath(r.paths[i], rays[i], rds[i]);
    results[i] = PathResult{};
    r.live[i] = i;
  }
  r.liveCount = count;
  // One round per path vertex: the next segment of every live path as one Embree packet, the
  // vertices (hit reconstruction and light sample for all of them first, then each vertex
  // shaded), then the vertices' shadow rays as one packet (both packets compacted to the live
  // paths). The camera rays of the first round are coherent (one pixel) and go with Embree's
  // coherent flag; later rounds, and all shadow rays, leave from scattered points in scattered
  // directions and go as incoherent packets (Embree's coherent mode is slower on them), which
  // Embree still traces faster than single rays.
  for (bool coherent = true; r.liveCount > 0; coherent = false) {
    for (int j = 0; j < r.liveCount; ++j) r.segments.set(j, r.paths[r.live[j]].ray);
    embree_.intersectPacket(r.segments, r.liveCount, coherent, r.hits.data(), r.found.data());
    beginRound(r);
    const int shadowCount = shadeRound(r);
    r.shadows.resolve(embree_, shadowCount, results);
  }
}

}  // namespace tessera
