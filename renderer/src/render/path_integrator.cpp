#include "tessera/renderer/render/path_integrator.h"

#include <algorithm>
#include <cmath>

#include "path_vertex.h"

#include "tessera/core/isa.h"
#include "tessera/materials/microfacet.h"
#include "tessera/materials/normal_mapping.h"

namespace tessera {

using path_vertex::leaveVertex;
using path_vertex::maxComponent;
using path_vertex::powerHeuristic;
using path_vertex::shadowRay;

namespace {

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

}  // namespace tessera
