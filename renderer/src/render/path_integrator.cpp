#include "tessera/renderer/render/path_integrator.h"

#include <algorithm>
#include <cmath>

#include "tessera/core/isa.h"
#include "tessera/materials/microfacet.h"
#include "tessera/materials/normal_mapping.h"

namespace tessera {

namespace {

float powerHeuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};  // the shading normal in a shading frame

float maxComponent(const glm::vec3& v) {
  return std::max({v.x, v.y, v.z});
}

// The shading normal n bent towards a valid reflection of wo (mat::bendTowardsValidReflection)
// on the viewer's side: the frames of transmissive materials keep the outward orientation, so
// their normals are turned to the viewer for the bend and back.
// A normal equal to the geometric one (flat shading) always reflects above the surface.
glm::vec3 viewerSideBent(const glm::vec3& n, const glm::vec3& ng, const glm::vec3& wo) {
  if (n == ng) return n;
  if (glm::dot(ng, wo) >= 0.0f) return mat::bendTowardsValidReflection(n, ng, wo);
  return -mat::bendTowardsValidReflection(-n, -ng, wo);
}

// The smooth normal ns in a shading frame whose normal differs from it, on the frame normal's
// side (Bsdf::smoothNormal); unchanged (+z) when the two are the same vector.
void setSmoothNormal(mat::Bsdf& bsdf, const Frame& frame, const glm::vec3& ns) {
  if (ns == frame.n) return;
  bsdf.smoothNormal = frame.toLocal(glm::dot(ns, frame.n) >= 0.0f ? ns : -ns);
}

// Ambient-occlusion rays for materials go through Embree, counted with the path's rays.
class EmbreeQuery : public mat::SceneQuery {
 public:
  EmbreeQuery(const EmbreeScene& embree, uint32_t& rays) : embree_(embree), rays_(rays) {}
  bool occluded(const glm::vec3& origin, const glm::vec3& dir, float maxDistance) const override {
    ++rays_;
    return embree_.occluded(origin, dir, maxDistance);
  }

 private:
  const EmbreeScene& embree_;
  uint32_t& rays_;
};

// Shadow ray of a next-event sample, shortened at the light end by a relative epsilon. Towards a
// point on an emissive surface the ray is aimed from the offset origin, which may lie nearer the
// emitter than the hit point by more than that epsilon: measured from the hit point, the segment
// would reach the emitter's own surface and count the light as occluded by itself. Always
// inline: once per path vertex.
[[gnu::always_inline]] inline Ray shadowRay(const SurfaceHit& hit, const LightSample& ls) {
  Ray r;
  r.origin = offsetRayOrigin(hit.position, hit.geometricNormal, ls.direction);
  r.direction = ls.direction;
  r.tMax = std::isinf(ls.distance) ? ls.distance : ls.distance * (1.0f - 1e-4f);
  if (!ls.delta && !std::isinf(ls.distance)) {
    const glm::vec3 d = hit.position + ls.distance * ls.direction - r.origin;
    const float length = glm::length(d);
    r.direction = d / length;
    r.tMax = length * (1.0f - 1e-4f);
  }
  return r;
}

// The end of every scattering vertex: the path leaves `hit` along the unit direction wi, one
// bounce deeper, through Russian roulette after three bounces (survival probability from the
// throughput). Returns whether it goes on.
inline bool leaveVertex(PathState& path, const SurfaceHit& hit, const glm::vec3& wi,
                        PathSampler& sampler) {
  path.previous = hit.position;
  path.ray.origin = offsetRayOrigin(hit.position, hit.geometricNormal, wi);
  path.ray.direction = wi;
  path.ray.tMax = std::numeric_limits<float>::infinity();
  ++path.depth;
  if (path.depth > 3) {
    const float q = std::min(0.95f, maxComponent(path.beta));
    sampler.seek(VertexDimension::Roulette);
    if (q <= 0.0f || sampler.uniform() >= q) return false;
    path.beta *= 1.0f / q;
  }
  return maxComponent(path.beta) > 0.0f;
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

PathIntegrator::PathIntegrator(const Scene& scene, const EmbreeScene& embree,
                               const LightSampler& lights, const Camera& camera,
                               const IntegratorSettings& settings)
    : scene_(scene),
      embree_(embree),
      lights_(lights),
      camera_(camera),
      settings_(settings),
      lastTracedDepth_(lights.emissionOnRays() ? settings.maxDepth : settings.maxDepth - 1) {
  for (const Material& m : scene.materials) {
    mat::Bsdf b;
    const bool constant = constantBsdf(m, b);
    constantBsdfs_.push_back(constant ? std::optional<mat::Bsdf>(b) : std::nullopt);
    lambertMaterials_.push_back(settings.lambertVertices && constant && mat::isLambertOnly(b) &&
                                !m.transmissive);
    bool stochastic = false;
    forEachTexture(m, [&](const TextureRef& r) {
      if (r.index >= 0)
        stochastic =
            stochastic || tex::filterModeInfo(scene.textures[r.index].filter.mode).stochastic;
    });
    stochasticMaterials_.push_back(stochastic);
  }
  // The requests vertices make (light sample, BSDF lobe and direction, Russian roulette after
  // depth 3; none past the last depth that scatters).
  const bool lobes = std::any_of(lambertMaterials_.begin(), lambertMaterials_.end(),
                                 [](char lambert) { return !lambert; });
  using D = VertexDimension;
  AheadRequests lightSample;
  if (lights.drawsSelection()) lightSample.numbers |= AheadRequests::bit(D::Light);
  if (lights.drawsPoints()) lightSample.pairs |= AheadRequests::bit(D::Light, 1);
  for (int depth = 0; depth <= std::max(settings.maxDepth, 0); ++depth) {
    AheadRequests r = lightSample;
    if (depth < settings.maxDepth && depth != lastTracedDepth_) {
      if (lobes) r.numbers |= AheadRequests::bit(D::Bsdf);
      r.pairs |= AheadRequests::bit(D::Bsdf, 1);
      if (depth >= 3) r.numbers |= AheadRequests::bit(D::Roulette);
    }
    aheadRequests_.push_back(r);
  }
}

bool PathIntegrator::surfaceDifferentials(const Ray& ray, const RayDifferential& rd, bool followRay,
                                          const SurfaceHit& hit, SurfaceDifferentials& sd) const {
  glm::vec3 dpdx, dpdy;
  // Step 1 of render/differentials.h: the ray's own differentials while the path is specular,
  // otherwise pbrt-v4's camera approximation.
  const bool ok = followRay
                      ? transferToSurface(ray, rd, hit.position, hit.geometricNormal, dpdx, dpdy)
                      : camera_.approximateDpDxy(hit.position, hit.geometricNormal,
                                                 settings_.differentialScale, dpdx, dpdy);
  if (!ok) return false;
  const HitTriangle tri = hitTriangle(scene_, hit);
  const glm::vec3 n =
      tri.hasNormals() ? tri.interpolatedNormal(hit.barycentrics) : hit.shadingNormal;
  sd = attributeDifferentials(tri, dpdx, dpdy, n);
  return true;
}

void PathIntegrator::directLight(const SurfaceHit& hit, const mat::Bsdf& bsdf, const Frame& frame,
                                 const glm::vec3& woLocal, const LightSample& ls,
                                 ShadowQuery& shadow) const {
  // Next-event estimation: one light chosen by power, one point/direction on it. The shadow
  // ray is left to the caller (one by one, or as a packet), which keeps `contribution` only
  // when the segment is unoccluded.
  const glm::vec3 wiLocal = frame.toLocal(ls.direction);
  const glm::vec3 f = mat::evalBsdf(bsdf, woLocal, wiLocal);
  if (maxComponent(f) <= 0.0f) return;
  const float cosTheta = std::abs(wiLocal.z);
  const float weight =
      ls.delta ? 1.0f : powerHeuristic(ls.pdf, mat::pdfBsdf(bsdf, woLocal, wiLocal));
  shadow.contribution = f * ls.radiance * (cosTheta * weight / ls.pdf);
  shadow.test = settings_.shadows;
  if (shadow.test) shadow.ray = shadowRay(hit, ls);
}

PathResult PathIntegrator::trace(Ray ray, RayDifferential rd, PathSampler& sampler) const {
  PathResult result;
  tracePacket(&ray, &rd, &sampler, 1, &result);
  return result;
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
    for (int j = 0; j < liveCount; ++j) {
      const int i = live[j];
      ++results[i].rays;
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

ShadedSurface PathIntegrator::shade(const Material& material, const SurfaceHit& hit,
                                    const glm::vec3& nsFacing, const glm::vec3& ng,
                                    const SurfaceDifferentials* sd, PathSampler& sampler,
                                    uint32_t& rays, const glm::vec3& wo) const {
  if (const auto& constant = constantBsdfs_[hit.material])
    return shadeConstant(*constant, hit.vertexColor, nsFacing);
  EmbreeQuery query(embree_, rays);
  // Stochastic texture filters: one pair of random numbers per vertex, shared by all its
  // lookups (so maps of the same layout read the same texel), drawn only for materials that
  // need them: other materials keep their random sequence.
  tex::LookupRandom random;
  sampler.seek(VertexDimension::Shading);
  if (stochasticMaterials_[hit.material]) {
    random.u0 = sampler.uniform();
    random.u1 = sampler.uniform();
    random.present = true;
  }
  const ShadingContext ctx{scene_, hit, nsFacing, ng, sd, &query, &sampler, random, wo};
  return shadeSurface(material, ctx);
}

bool PathIntegrator::scatter(PathState& path, bool found, const SurfaceHit& hit,
                             const LightSample* light, PathSampler& sampler, PathResult& result,
                             ShadowQuery& shadow) const {
  Ray& ray = path.ray;
  if (!found) {
    // Escaped: environment emission, MIS-weighted against environment sampling.
    if (const EnvironmentLight* env = lights_.environment()) {
      const float w = path.specular
                          ? 1.0f
                          : powerHeuristic(path.bsdfPdf, lights_.pdfEnvironment(ray.direction));
      result.radiance += path.beta * env->radiance(ray.direction) * w;
    }
    return false;
  }
  const glm::vec3 wo = -ray.direction;
  const Material& material = scene_.materials[hit.material];
  // Two-sided shading: flip both normals towards the viewer -- except for transmissive
  // materials, whose frame keeps the outward orientation so that wo.z < 0 means "inside".
  const bool front = glm::dot(hit.geometricNormal, wo) >= 0.0f;
  const bool flip = !front && !material.transmissive;
  const glm::vec3 ng = flip ? -hit.geometricNormal : hit.geometricNormal;
  const glm::vec3 nsFacing = flip ? -hit.shadingNormal : hit.shadingNormal;
  // Footprint for texture lookups (and dn/dx for specular transfer) from ray differentials.
  SurfaceDifferentials sd;
  bool haveDifferentials =
      material.usesTextures && surfaceDifferentials(ray, path.rd, path.followRay, hit, sd);
  ShadedSurface shaded =
      shade(material, hit, nsFacing, ng, haveDifferentials ? &sd : nullptr, sampler, result.rays,
            material.parallax.active() ? wo : glm::vec3(0.0f));
  // After shading, which finds a parallax-mapped surface's offset point, where its emission
  // texture is read (the sum is the same either side of shading: it adds nothing to radiance).
  if (hit.emitter >= 0) addEmission(path, hit, wo, &shaded.parallax, result);
  if (settings_.bendNormals) shaded.normal = viewerSideBent(shaded.normal, ng, wo);
  const Frame frame = Frame::fromNormal(shaded.normal);
  if (settings_.bumpShadowing) setSmoothNormal(shaded.bsdf, frame, shaded.smoothNormal);
  const glm::vec3 woLocal = frame.toLocal(wo);
  if (path.depth == 0) {
    recordFirstHit(hit, FirstHitSurface::of(shaded), ray, haveDifferentials ? &sd : nullptr,
                   result);
  }
  // pbrt-v4 convention: max_depth bounces. Emission at vertex max_depth + 1 still counts (above),
  // so NEE at vertex max_depth and its MIS partner (the BSDF hit) are always paired.
  if (path.depth == settings_.maxDepth || material.kind == MaterialKind::Emissive) return false;
  if (!mat::isPurelySpecular(shaded.bsdf)) {
    if (light) directLight(hit, shaded.bsdf, frame, woLocal, *light, shadow);
    // A parallax-mapped surface shadows itself: its height field, towards the light.
    if (shadow.test && parallaxShadowed(shaded.parallax, light->direction)) {
      shadow.test = false;
      shadow.contribution = glm::vec3(0.0f);
    }
    shadow.contribution *= path.beta;
  }
  // Continue the path by sampling the BSDF (unless the segment would end where nothing counts).
  if (path.depth == lastTracedDepth_) return false;
  mat::BsdfSample bs;
  sampler.seek(VertexDimension::Bsdf);
  const float uLobe = sampler.uniform();
  if (!mat::sampleBsdf(shaded.bsdf, woLocal, uLobe, sampler.uniform2(), bs) || bs.pdf <= 0.0f)
    return false;
  path.beta *= bs.weight;
  path.specular = bs.delta;
  path.bsdfPdf = bs.pdf;
  const glm::vec3 wi = frame.toWorld(bs.wi);  // unit: orthonormal frame, unit bs.wi
  // A BSDF direction into a parallax-mapped surface's own height field would hit the field
  // itself, which has no geometry to continue from: the path ends there (no sky through it;
  // the light its walls would reflect is lost).
  if (parallaxShadowed(shaded.parallax, wi)) return false;
  // Differentials through a perfectly specular bounce (Igehy 1999); any other lobe hands the
  // footprint over to the camera approximation for the rest of the path.
  if (bs.delta && path.followRay && !haveDifferentials)
    haveDifferentials = surfaceDifferentials(ray, path.rd, true, hit, sd);
  if (bs.delta && path.followRay && haveDifferentials) {
    const glm::vec3 facing = woLocal.z >= 0.0f ? shaded.normal : -shaded.normal;
    if (bs.wi.z * woLocal.z > 0.0f) {
      path.rd = reflectDifferential(ray.direction, facing, sd, path.rd);
    } else {
      // A thin-walled sheet does not bend the ray (the same medium on both sides).
      const float eta = shaded.bsdf.thinWalled ? 1.0f
                        : front                ? 1.0f / shaded.bsdf.ior
                                               : shaded.bsdf.ior;
      path.rd = refractDifferential(ray.direction, facing, eta, wi, sd, path.rd);
    }
  } else {
    path.followRay = false;
  }
  return leaveVertex(path, hit, wi, sampler);
}

void PathIntegrator::addEmission(const PathState& path, const SurfaceHit& hit, const glm::vec3& wo,
                                 const ParallaxPoint* parallax, PathResult& result) const {
  // A parallax-mapped emitter's texture is read at the offset point (light samples, which have
  // no view ray through the field, read the sampled point).
  const glm::vec2 b = parallax && parallax->input ? hit.barycentrics + parallax->barycentricOffset
                                                  : hit.barycentrics;
  const glm::vec3 le = lights_.areaRadiance(hit.emitter, hit.geometricNormal, wo, b);
  const float w =
      path.specular
          ? 1.0f
          : powerHeuristic(path.bsdfPdf, lights_.pdfArea(hit.emitter, path.previous, hit.position,
                                                         hit.geometricNormal));
  result.radiance += path.beta * le * w;
}

void PathIntegrator::addSpotDiskEmission(const PathState& path, float tMax,
                                         PathResult& result) const {
  glm::vec3 le(0.0f);
  float lightPdf = 0.0f;
  if (!lights_.hitSpotDisk(path.ray.origin, path.ray.direction, tMax, le, lightPdf)) return;
  const float w = path.specular ? 1.0f : powerHeuristic(path.bsdfPdf, lightPdf);
  result.radiance += path.beta * le * w;
}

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
  // Two-sided shading (never transmissive): the shading normal flipped towards the viewer.
  const bool front = glm::dot(hit.geometricNormal, wo) >= 0.0f;
  const glm::vec3 smooth = hit.shadingNormal * (front ? 1.0f : -1.0f);
  glm::vec3 normal = smooth;
  // Flat shading (the shading normal is the geometric one) never needs the bend.
  if (settings_.bendNormals && hit.shadingNormal != hit.geometricNormal) {
    normal = mat::bendTowardsValidReflection(
        smooth, front ? hit.geometricNormal : -hit.geometricNormal, wo);
  }
  // A bent normal gives the lobe the shadowing term of the general path (Bsdf::smoothNormal), in
  // the same local frame (built here only for a bent normal: rare, off the common path).
  const bool shadowed = settings_.bumpShadowing && normal != smooth;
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

}  // namespace tessera
