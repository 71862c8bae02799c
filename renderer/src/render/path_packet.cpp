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
  const mat::Bsdf& bsdf = *constantBsdfs_[hit.material];
  const glm::vec3 albedo = glm::clamp(bsdf.baseColor * hit.vertexColor, 0.0f, 1.0f);
  if (path.depth == 0) {
    FirstHitSurface first;
    first.albedo = albedo;  // mat::albedoOf of shadeConstant's BSDF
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

[[gnu::always_inline]] inline int PathIntegrator::prepareLambertLanes(const RoundView& round,
                                                                      LambertLanes& lanes,
                                                                      int8_t* laneOf) const {
  const int depth = round.depth;
  lanes.shadows = settings_.shadows;
  lanes.scatters = depth != lastTracedDepth_;
  lanes.roulette = depth + 1 > 3;
  int count = 0;
  for (int j = 0; j < round.count; ++j) {
    laneOf[j] = -1;
    const SurfaceHit& hit = round.surfaces[j];
    if (!round.found[j] || !lambertMaterials_[hit.material]) continue;
    const PathState& path = round.paths[round.live[j]];
    const glm::vec3 wo = -path.ray.direction;
    const LambertNormal n = lambertNormal(hit, wo, settings_.bendNormals);
    // A bent normal with bump shadowing keeps to scatterLambert (its extra terms are not here).
    if (settings_.bumpShadowing && n.bent && n.normal != n.smooth) continue;
    const int k = count++;
    laneOf[j] = static_cast<int8_t>(k);
    const glm::vec3 albedo =
        glm::clamp(constantBsdfs_[hit.material]->baseColor * hit.vertexColor, 0.0f, 1.0f);
    auto put = [k](const glm::vec3& v, float* x, float* y, float* z) {
      x[k] = v.x;
      y[k] = v.y;
      z[k] = v.z;
    };
    put(path.ray.direction, lanes.dirX, lanes.dirY, lanes.dirZ);
    put(hit.position, lanes.pX, lanes.pY, lanes.pZ);
    put(hit.geometricNormal, lanes.ngX, lanes.ngY, lanes.ngZ);
    put(n.normal, lanes.nX, lanes.nY, lanes.nZ);
    put(albedo, lanes.albedoR, lanes.albedoG, lanes.albedoB);
    put(path.beta, lanes.betaR, lanes.betaG, lanes.betaB);
    const LightSample& ls = round.lightSamples[j];
    lanes.lightFound[k] = round.lightFound[j];
    lanes.lightDelta[k] = ls.delta;
    put(ls.direction, lanes.lX, lanes.lY, lanes.lZ);
    put(ls.radiance, lanes.lR, lanes.lG, lanes.lB);
    lanes.lDistance[k] = ls.distance;
    lanes.lPdf[k] = ls.pdf;
    // The vertex's requests in scatterLambert's order: the BSDF lobe (skipped: one lobe) and
    // direction, then Russian roulette (drawn here even for a path that ends before it: no
    // later request of that path is made, so no number moves).
    PathSampler& sampler = round.samplers[round.live[j]];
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
    first.albedo = {lanes.albedoR[k], lanes.albedoG[k], lanes.albedoB[k]};
    first.normal = {lanes.nX[k], lanes.nY[k], lanes.nZ[k]};
    recordFirstHit(hit, first, path.ray, nullptr, result);
  }
  if (!lanes.more[k]) return false;
  path.beta = {lanes.newBetaR[k], lanes.newBetaG[k], lanes.newBetaB[k]};
  path.specular = false;
  path.bsdfPdf = lanes.bsdfPdf[k];
  path.followRay = false;
  path.previous = hit.position;
  path.ray.origin = {lanes.oX[k], lanes.oY[k], lanes.oZ[k]};
  path.ray.direction = {lanes.wiX[k], lanes.wiY[k], lanes.wiZ[k]};
  path.ray.tMax = std::numeric_limits<float>::infinity();
  ++path.depth;
  return true;
}

TESSERA_ISA_CLONES void PathIntegrator::tracePacket(const Ray* rays, const RayDifferential* rds,
                                                    PathSampler* samplers, int count,
                                                    PathResult* results) const {
  std::array<PathState, kPacketSize> paths;
  std::array<int, kPacketSize> live;         // indices of the paths still going, in order
  std::array<int, kPacketSize> vertexLanes;  // those of them at a vertex this round
  for (int i = 0; i < count; ++i) {
    startPath(paths[i], rays[i], rds[i]);
    results[i] = PathResult{};
    live[i] = i;
  }
  RayPacket segments, shadowRays;
  std::array<RayHit, kPacketSize> hits;
  std::array<SurfaceHit, kPacketSize> surfaces;
  std::array<LightSample, kPacketSize> lightSamples;
  std::array<bool, kPacketSize> lightFound;
  std::array<bool, kPacketSize> found, blocked;
  std::array<int, kPacketSize> shadowOwner;
  std::array<glm::vec3, kPacketSize> shadowContribution;
  // Zeroed once: lanes past a round's count are computed from values nobody reads.
  LambertLanes lambert{};
  std::array<int8_t, kPacketSize> laneOf;
  // One round per path vertex: the next segment of every live path as one Embree packet, the
  // vertices (hit reconstruction and light sample for all of them first, then each vertex
  // shaded on its own), then the vertices' shadow rays as one packet (both packets compacted to
  // the live paths). The camera rays of the first round are coherent (one pixel) and go with
  // Embree's coherent flag; later rounds, and all shadow rays, leave from scattered points in
  // scattered directions and go as incoherent packets (Embree's coherent mode is slower on
  // them), which Embree still traces faster than single rays.
  int liveCount = count;
  for (bool coherent = true; liveCount > 0; coherent = false) {
    for (int j = 0; j < liveCount; ++j) segments.set(j, paths[live[j]].ray);
    embree_.intersectPacket(segments, liveCount, coherent, hits.data(), found.data());
    int shadowCount = 0, next = 0;
    // Hit reconstruction and the next-event light sample of all vertices first: independent
    // short loop iterations, whose dependent loads and square roots the CPU overlaps across
    // vertices; the other steps of scatter are not staged this way (their state is large and
    // they are long). The light sample takes the vertex's first two requests (selection and
    // point), drawn only where a choice needs them.
    // Spot discs are not in the Embree scene: each segment is tested against them here, in a
    // loop of its own so that scenes without any keep the staged loop below as it is.
    if (lights_.hasSpotDisks()) {
      for (int j = 0; j < liveCount; ++j) {
        const float tMax = found[j] ? hits[j].t : std::numeric_limits<float>::infinity();
        addSpotDiskEmission(paths[live[j]], tMax, results[live[j]]);
      }
    }
    // The vertex's random numbers for all its paths at once (render/sampler.h).
    int vertexCount = 0;
    for (int j = 0; j < liveCount; ++j) {
      if (!found[j]) continue;
      samplers[live[j]].beginVertex(paths[live[j]].depth);
      vertexLanes[vertexCount++] = live[j];
    }
    if (vertexCount > 0) {
      const int depth = paths[vertexLanes[0]].depth;
      PathSampler::computeAhead(
          samplers, vertexLanes.data(), vertexCount,
          aheadRequests_[std::min<std::size_t>(depth, aheadRequests_.size() - 1)]);
    }
    for (int j = 0; j < liveCount; ++j) {
      // An escaped path has no vertex and no light sample (scatter reads neither).
      lightFound[j] = false;
      if (!found[j]) continue;
      surfaces[j] = makeSurfaceHit(scene_, hits[j]);
      lightFound[j] = lights_.sample(surfaces[j].position, samplers[live[j]], lightSamples[j]);
    }
    // Constant-Lambert vertices side by side (render/lambert_lanes.h), except at max_depth,
    // where a vertex only adds emission and AOVs.
    int lambertCount = 0;
    if (settings_.lambertLanes && vertexCount > 0 &&
        paths[vertexLanes[0]].depth != settings_.maxDepth) {
      const RoundView round{paths[vertexLanes[0]].depth,
                            liveCount,
                            paths.data(),
                            live.data(),
                            found.data(),
                            surfaces.data(),
                            lightSamples.data(),
                            lightFound.data(),
                            samplers};
      lambertCount = prepareLambertLanes(round, lambert, laneOf.data());
      if (lambertCount > 0) shadeLambertLanes(lambert);
    }
    for (int j = 0; j < liveCount; ++j) {
      const int i = live[j];
      ++results[i].rays;
      if (lambertCount > 0 && laneOf[j] >= 0) {
        const int k = laneOf[j];
        if (finishLambertLane(paths[i], surfaces[j], lambert, k, results[i])) live[next++] = i;
        const glm::vec3 contribution{lambert.cR[k], lambert.cG[k], lambert.cB[k]};
        if (lambert.shadowTest[k]) {
          shadowRays.set(shadowCount, {lambert.sOX[k], lambert.sOY[k], lambert.sOZ[k]},
                         {lambert.sDX[k], lambert.sDY[k], lambert.sDZ[k]}, lambert.sTMax[k]);
          shadowOwner[shadowCount] = i;
          shadowContribution[shadowCount++] = contribution;
        } else {
          results[i].radiance += contribution;
        }
        continue;
      }
      ShadowQuery shadow;
      const LightSample* light = lightFound[j] ? &lightSamples[j] : nullptr;
      const bool more =
          found[j] && lambertMaterials_[surfaces[j].material]
              ? scatterLambert(paths[i], surfaces[j], light, samplers[i], results[i], shadow)
              : scatter(paths[i], found[j], surfaces[j], light, samplers[i], results[i], shadow);
      if (shadow.test) {
        shadowRays.set(shadowCount, shadow.ray);
        shadowOwner[shadowCount] = i;
        shadowContribution[shadowCount++] = shadow.contribution;
      } else {
        results[i].radiance += shadow.contribution;
      }
      if (more) live[next++] = i;
    }
    liveCount = next;
    embree_.occludedPacket(shadowRays, shadowCount, /*coherent=*/false, blocked.data());
    for (int k = 0; k < shadowCount; ++k) {
      PathResult& r = results[shadowOwner[k]];
      ++r.rays;
      if (!blocked[k]) r.radiance += shadowContribution[k];
    }
  }
}

}  // namespace tessera
