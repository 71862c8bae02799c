// The bake map kinds' evaluators (one per row of kBakeMaps, bake/bake_maps.h): each reuses
// what the renderer does at a hit — the "ao", "cavity" and "curvature" mask sources, the
// material's shading (shadeSurface, every mask and layer), the normal-map tangent frame.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "bake_job.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/normal_mapping.h"
#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/scene/layer_mask.h"

namespace tessera::bake {

bool parseBakeMap(std::string_view name, BakeMapKind& out) {
  for (const BakeMapInfo& m : kBakeMaps) {
    if (m.name == name) {
      out = m.kind;
      return true;
    }
  }
  return false;
}

std::string bakeMapNames() {
  std::string names;
  for (const BakeMapInfo& m : kBakeMaps) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

namespace {

// The texel's random numbers: independent streams per (seed, texel, purpose), whatever thread
// or order evaluates it — one for the AO map's rays, one for the material's AO masks.
enum class Stream : std::uint64_t { AoMap = 0, Shading = 1 };
PathSampler texelSampler(const TexelContext& c, Stream stream) {
  return PathSampler(c.job.settings.seed, c.texel, static_cast<std::uint64_t>(stream));
}

// What a layer mask reads at the texel's hit, seen from the front (the side its normal faces).
MaskHit maskHit(const TexelContext& c, PathSampler* sampler) {
  tex::Footprint f0, f1;
  footprintsAt(c.hit.uv, c.hit.uv1, nullptr, f0, f1);
  const Shape& shape = c.job.scene.shapes[c.hit.shape];
  return {c.job.scene,
          f0,
          f1,
          c.hit.vertexColor,
          c.hit.position,
          c.hit.geometricNormal,
          c.hit.shadingNormal,
          &c.job.curvature,
          shape.mesh.triangles[c.hit.triangle],
          c.hit.barycentrics,
          &c.job.query,
          sampler,
          nullptr};
}

// The material at the hit, shaded as the renderer shades a first hit seen from the front (no
// footprint: the finest texture level; no parallax).
ShadedSurface shade(const Scene& scene, const SurfaceHit& hit, const glm::vec3& normal,
                    const glm::vec3& geometricNormal, const mat::SceneQuery* query,
                    PathSampler* sampler) {
  const ShadingContext sc{scene, hit, normal, geometricNormal, nullptr, query, sampler};
  return shadeSurface(scene.materials[hit.material], sc);
}

const ShadedSurface& shadeTexel(const TexelContext& c) {
  if (!c.shaded) {
    PathSampler sampler = texelSampler(c, Stream::Shading);
    c.shaded = shade(c.job.scene, c.hit, c.hit.shadingNormal, c.hit.geometricNormal, &c.job.query,
                     &sampler);
  }
  return *c.shaded;
}

// World normal n in the tangent frame normal maps are decoded in at the texel's hit (the
// inverse of mat::perturbNormal), encoded as an OpenGL normal-map texel.
void encodeTangentNormal(const TexelContext& c, const glm::vec3& n, float* out) {
  const glm::vec3 base = c.hit.shadingNormal;
  const mat::TangentFrame f =
      normalMapFrame(hitTriangle(c.job.scene, c.hit), c.hit, base, TextureRef{});
  const glm::vec3 t = glm::normalize(f.tangent - base * glm::dot(base, f.tangent));
  const glm::vec3 b = f.bitangentSign * glm::cross(base, t);
  const glm::vec3 nt = glm::normalize(glm::vec3(glm::dot(n, t), glm::dot(n, b), glm::dot(n, base)));
  const glm::vec3 rgb = mat::encodeNormalMap(nt, mat::NormalMapConvention::OpenGL);
  for (int k = 0; k < 3; ++k) out[k] = rgb[k];
}

void put3(const glm::vec3& v, float* out) {
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}

// The high-poly surface along the texel's normal: the first hit of a ray from cage above the
// low-poly point down to cage below it. offset: the hit's height above the low-poly point.
bool highPolyHit(const TexelContext& c, SurfaceHit& hit, float& offset) {
  if (!c.job.highScene) return false;
  const glm::vec3 n = c.hit.shadingNormal;
  Ray ray;
  ray.origin = c.hit.position + c.job.cage * n;
  ray.direction = -n;
  ray.tMax = 2.0f * c.job.cage;
  RayHit h;
  if (!c.job.highEmbree->intersect(ray, h)) return false;
  hit = makeSurfaceHit(*c.job.highScene, h);
  offset = c.job.cage - h.t;
  return true;
}

void evalAo(const TexelContext& c, float* out) {
  AmbientOcclusionMask ao;
  ao.radius = c.job.settings.aoRadius;
  ao.rays = c.job.settings.aoRays;
  PathSampler sampler = texelSampler(c, Stream::AoMap);
  MaskReadings readings;
  out[0] = ao.evaluate(maskHit(c, &sampler), readings);
}

void evalCavity(const TexelContext& c, float* out) {
  MaskReadings readings;
  out[0] = CavityMask{c.job.settings.curvatureScale}.evaluate(maskHit(c, nullptr), readings);
}

void evalCurvature(const TexelContext& c, float* out) {
  MaskReadings readings;
  out[0] = CurvatureMask{c.job.settings.curvatureScale}.evaluate(maskHit(c, nullptr), readings);
}

void evalAlbedo(const TexelContext& c, float* out) {
  put3(mat::albedoOf(shadeTexel(c).bsdf), out);
}

void evalRoughness(const TexelContext& c, float* out) {
  out[0] = shadeTexel(c).bsdf.roughness;
}

void evalMetallic(const TexelContext& c, float* out) {
  out[0] = shadeTexel(c).bsdf.metallic;
}

// With a high-poly source: the final shading normal of its material at the high-poly hit,
// facing the low-poly normal's side (the low-poly normal where the search finds nothing).
// Without: the flattened stack's normal (its normal and bump maps, blended).
void evalNormal(const TexelContext& c, float* out) {
  glm::vec3 n = c.hit.shadingNormal;
  if (c.job.highScene) {
    SurfaceHit high;
    float offset = 0.0f;
    if (highPolyHit(c, high, offset)) {
      const float side = glm::dot(high.geometricNormal, c.hit.shadingNormal) >= 0.0f ? 1.0f : -1.0f;
      n = shade(*c.job.highScene, high, side * high.shadingNormal, side * high.geometricNormal,
                nullptr, nullptr)
              .normal;
    }
  } else {
    n = shadeTexel(c).normal;
  }
  encodeTangentNormal(c, n, out);
}

void evalHeight(const TexelContext& c, float* out) {
  SurfaceHit high;
  float offset = 0.0f;
  out[0] = 0.5f;
  if (highPolyHit(c, high, offset))
    out[0] = std::clamp(0.5f + offset / (2.0f * c.job.cage), 0.0f, 1.0f);
}

void evalPosition(const TexelContext& c, float* out) {
  const glm::vec3 extent = c.job.boundsMax - c.job.boundsMin;
  for (int k = 0; k < 3; ++k)
    out[k] = extent[k] > 0.0f ? (c.hit.position[k] - c.job.boundsMin[k]) / extent[k] : 0.5f;
}

void evalObjectNormal(const TexelContext& c, float* out) {
  const glm::vec3 n = glm::normalize(c.job.worldToObjectNormal * c.hit.shadingNormal);
  put3(0.5f * (n + 1.0f), out);
}

struct Evaluator {
  BakeMapKind kind;
  void (*evaluate)(const TexelContext&, float*);
};

// One evaluator per kind, in kBakeMaps' order (checked below).
constexpr std::array<Evaluator, kBakeMaps.size()> kEvaluators = {{
    {BakeMapKind::Ao, evalAo},
    {BakeMapKind::Cavity, evalCavity},
    {BakeMapKind::Curvature, evalCurvature},
    {BakeMapKind::Albedo, evalAlbedo},
    {BakeMapKind::Roughness, evalRoughness},
    {BakeMapKind::Metallic, evalMetallic},
    {BakeMapKind::Normal, evalNormal},
    {BakeMapKind::Height, evalHeight},
    {BakeMapKind::Position, evalPosition},
    {BakeMapKind::ObjectNormal, evalObjectNormal},
}};

constexpr bool evaluatorsInTableOrder() {
  for (std::size_t i = 0; i < kBakeMaps.size(); ++i)
    if (kEvaluators[i].kind != kBakeMaps[i].kind ||
        static_cast<std::size_t>(kBakeMaps[i].kind) != i)
      return false;
  return true;
}
static_assert(evaluatorsInTableOrder(), "kEvaluators and kBakeMaps must list the kinds in order");

}  // namespace

bool readsFlattenedStack(BakeMapKind kind, const BakeJob& job) {
  switch (kind) {
    case BakeMapKind::Albedo:
    case BakeMapKind::Roughness:
    case BakeMapKind::Metallic:
      return true;
    case BakeMapKind::Normal:
      return job.highScene == nullptr;
    default:
      return false;
  }
}

void evaluateMap(BakeMapKind kind, const TexelContext& ctx, float* out) {
  kEvaluators[static_cast<int>(kind)].evaluate(ctx, out);
}

}  // namespace tessera::bake
