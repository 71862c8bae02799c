#include "tessera/renderer/render/shading.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>
#include <vector>

#include "tessera/materials/layering.h"
#include "tessera/materials/normal_mapping.h"
#include "tessera/renderer/render/mapped_lookup.h"
#include "tessera/texturing/map_codec.h"

namespace tessera {

namespace {

glm::vec4 lookup(const Scene& scene, int texture, const tex::Footprint& fp) {
  const SceneTexture& t = scene.textures[texture];
  const tex::Rgba c = tex::sample(*t.image, fp, t.filter);
  return {c.r, c.g, c.b, c.a};
}

// A layer's BSDF from its input values alone: what it is before textures, the vertex-colour
// tint and the clamp of the base colour (which shadeSurface and shadeConstant apply).
mat::Bsdf inputValues(const SurfaceInputs& s) {
  mat::Bsdf b;
  b.baseColor = s.baseColor.value;
  b.roughness = s.roughness.value;
  b.metallic = s.metallic.value;
  b.specular = s.specular.value;
  b.transmission = s.transmission;
  b.ior = s.ior;
  b.specularTint = s.specularTint.value;
  b.transmissionTint = s.transmissionTint;
  b.thinWalled = s.thinWalled;
  b.clearcoat = s.clearcoat.value;
  b.clearcoatRoughness = s.clearcoatRoughness.value;
  return b;
}

class SurfaceShader {
 public:
  explicit SurfaceShader(const ShadingContext& ctx)
      : ctx_(ctx), tri_(hitTriangle(ctx.scene, ctx.hit)), base_(ctx.normal) {
    footprintsAt(ctx.hit.uv, ctx.hit.uv1, ctx.differentials, footprint_, footprint1_);
    footprint_.random = footprint1_.random = ctx.textureRandom;
    mapping_.position = ctx.hit.position;
    mapping_.normal = ctx.normal;
    if (ctx.differentials) {
      mapping_.dpdx = ctx.differentials->dpdx;
      mapping_.dpdy = ctx.differentials->dpdy;
    }
    mapping_.worldToObject = &ctx.scene.shapes[ctx.hit.shape].worldToObject;
    mapping_.random = ctx.textureRandom;
  }

  // The Variety map's per-cell offset and rotation of every UV-set-0 lookup.
  void varyLookups(const VarietyInput& v, std::uint32_t seed) {
    varyFootprint(v, seed, footprint_);
  }

  ShadedSurface shade(const Material& m) {
    if (m.decals.empty()) return shadeMaterial(m);
    ShadedSurface out = shadeMaterial(m);
    applyDecals(m, out);
    return out;
  }

 private:
  ShadedSurface shadeMaterial(const Material& m) {
    ShadedSurface out;
    if (m.kind == MaterialKind::Emissive) {
      out.bsdf = mat::makeDiffuse(glm::vec3(0.0f));
      out.normal = ctx_.normal;
      out.smoothNormal = ctx_.normal;
      out.masks[0] = 1.0f;
      return out;
    }
    if (m.parallax.layered) {
      layeredParallax(m, out);
    } else if (m.parallax.field) {
      parallax(m, out);
    }
    out.smoothNormal = base_;
    if (m.layers.size() == 1) {  // a single surface: nothing to blend
      out.bsdf = parameters(m.layers[0], true);
      out.bsdf.energyCompensation = m.energyCompensation;
      out.normal = shadingNormal(m.layers[0]);
      if (glm::dot(out.normal, ctx_.geometricNormal) <= 0.0f)
        out.normal = ctx_.normal;  // maps never flip
      out.masks[0] = 1.0f;
      return out;
    }
    const bool layered = m.kind == MaterialKind::Layered;
    std::array<mat::MaterialLayer, mat::kMaxLayers> layers;
    const int n = static_cast<int>(m.layers.size());
    const MaskHit maskHit = this->maskHit();
    MaskReadings& readings = readings_;
    for (int i = 0; i < n; ++i) {
      // mat::blendLayers wants the top layer first; the scene lists them bottom to top.
      mat::MaterialLayer& l = layers[n - 1 - i];
      l.bsdf = parameters(m.layers[i], !layered);
      l.bsdf.energyCompensation = m.energyCompensation;
      l.normal = shadingNormal(m.layers[i]);
      // With per-layer parallax the texture masks read the offset point and the geometric ones
      // their values at the hit, as the traced blend did.
      l.mask = i == 0               ? 1.0f
               : m.parallax.layered ? heights_->mask(i, footprint_, footprint1_, readings)
                                    : maskValue(m.layers[i].mask, maskHit, readings);
      out.masks[i] = l.mask;
    }
    out.ambientOcclusion = readings.ambientOcclusion;
    out.cavity = readings.cavity;
    const mat::BlendedSurface blended =
        mat::blendLayers({layers.data(), static_cast<std::size_t>(n)}, base_);
    out.bsdf = blended.bsdf;
    out.normal = blended.normal;
    if (glm::dot(out.normal, ctx_.geometricNormal) <= 0.0f)
      out.normal = ctx_.normal;  // maps never flip
    return out;
  }

  // The material's decals (scene/decal.h), each over the surface so far as a top layer of
  // its coverage (alpha x edge and angle fades), blended as layers are (mat::blendLayers).
  [[gnu::noinline]] void applyDecals(const Material& m, ShadedSurface& out) const {
    float uncovered = 1.0f;
    for (int k : m.decals) {
      const Decal& d = ctx_.scene.decals[k];
      float c = decalCoverage(d, ctx_.hit.position, ctx_.hit.shadingNormal);
      if (c <= 0.0f) continue;
      c *= scalar(d.alpha);
      if (c <= 0.0f) continue;
      std::array<mat::MaterialLayer, 2> layers;  // top first
      layers[0].bsdf = parameters(d.surface, false);
      layers[0].bsdf.energyCompensation = m.energyCompensation;
      layers[0].normal = shadingNormal(d.surface);
      layers[0].mask = c;
      layers[1].bsdf = out.bsdf;
      layers[1].normal = out.normal;
      const mat::BlendedSurface blended = mat::blendLayers(layers, base_);
      out.bsdf = blended.bsdf;
      out.normal = blended.normal;
      uncovered *= 1.0f - c;
    }
    if (glm::dot(out.normal, ctx_.geometricNormal) <= 0.0f) out.normal = ctx_.normal;
    out.decal = 1.0f - uncovered;
  }

  // Parallax occlusion mapping: the view ray traced through the height field moves the
  // footprints of both UV sets to the offset point (their derivatives carried along unchanged),
  // so that every lookup of the material reads there, and the height field's normal becomes the
  // base of every layer's normal and bump maps.
  void parallax(const Material& m, ShadedSurface& out) {
    const ParallaxInput& p = m.parallax;
    const TextureRef& r = p.texture;
    if (!tri_.hasUvs(r.uvSet)) return;
    ParallaxResult result;
    if (!traceParallax(p, parallaxFrame(p), parallaxUv(r), ctx_.wo, result)) return;
    moveTo(m, result, out);
  }

  // Per-layer parallax: the blend of the layers' heights by their over weights. The geometric
  // masks are evaluated here once, at the hit (their AO rays draw their random numbers now).
  // Out of line: it keeps shade() as small as it is for every other material.
  [[gnu::noinline]] void layeredParallax(const Material& m, ShadedSurface& out) {
    LayerHeights& heights = heights_.emplace();
    heights.material = &m;
    heights.scene = &ctx_.scene;
    heights.set0 = footprint_;
    heights.set1 = footprint1_;
    heights.fileOcclusion = fileOcclusion();
    heights.cacheGeometricMasks(maskHit(), readings_);
    const TextureRef& r = m.parallax.texture;
    if (!tri_.hasUvs(r.uvSet)) return;
    const glm::vec2 uv = parallaxUv(r);
    heights.origin = glm::dvec2(uv);
    heights.map = offsetMap(m);
    ParallaxResult result;
    if (!traceLayeredParallax(m.parallax, heights, parallaxFrame(m.parallax), uv, ctx_.wo, result))
      return;
    moveTo(m, result, out);
  }

  ParallaxFrame parallaxFrame(const ParallaxInput& p) const {
    ParallaxFrame frame;
    surfaceTangents(p.texture, frame.dpdu, frame.dpdv);
    frame.normal = ctx_.normal;
    frame.depth = p.depth;
    return frame;
  }

  glm::vec2 parallaxUv(const TextureRef& r) const {
    const tex::Footprint at = r.footprint(footprint_, footprint1_);
    return {at.u, at.v};
  }

  // Carries offsets of the parallax texture's UVs to both UV sets and the barycentrics: both
  // sets are affine in the barycentrics, so an offset of one maps through the hit triangle to
  // the other (none from or to a degenerate UV triangle, nor to a set the mesh lacks). The
  // barycentrics are mapped only where something reads them: the other UV set, or the emission
  // texture of an emitting material.
  ParallaxOffsetMap offsetMap(const Material& m) const {
    const TextureRef& r = m.parallax.texture;
    ParallaxOffsetMap map;
    map.uvSet = r.uvSet;
    map.transformed = !r.transform.identity;
    if (map.transformed) map.untransform = glm::inverse(r.transform.linear);
    const auto edges = [&](int set) {
      const glm::vec2 uv0 = tri_.uv(set, 0);
      return glm::mat2(tri_.uv(set, 1) - uv0, tri_.uv(set, 2) - uv0);  // columns: d uv / d b
    };
    const auto usable = [](const glm::mat2& e) { return std::abs(glm::determinant(e)) > 1e-20f; };
    const int otherSet = 1 - r.uvSet;
    if (!tri_.hasUvs(otherSet) && !(m.isEmissive() && m.emissionTexture.present())) return map;
    const glm::mat2 own = edges(r.uvSet);
    map.barycentric = usable(own);
    if (!map.barycentric) return map;
    map.toBarycentrics = glm::inverse(own);
    if (tri_.hasUvs(otherSet)) {
      map.toOther = edges(otherSet);
      map.other = usable(map.toOther);
    }
    return map;
  }

  // The offset point becomes the hit of every lookup, its normal the base of the maps.
  void moveTo(const Material& m, const ParallaxResult& result, ShadedSurface& out) {
    const tex::Footprint before0 = footprint_, before1 = footprint1_;
    glm::vec2 barycentrics;
    offsetMap(m).apply(result.offset, footprint_, footprint1_, barycentrics);
    base_ = result.normal;
    out.parallax = result.point;
    out.parallax.barycentricOffset = barycentrics;
    out.parallax.uvOffsets = {glm::vec2(footprint_.u - before0.u, footprint_.v - before0.v),
                              glm::vec2(footprint1_.u - before1.u, footprint1_.v - before1.v)};
  }

  // The texture's filtered value at its UV set's footprint, transformed, or of its projection.
  glm::vec4 texel(const TextureRef& r) const {
    if (r.mapping.projected()) return lookupProjected(ctx_.scene, r, mapping_);
    return lookup(ctx_.scene, r.index, r.footprint(footprint_, footprint1_));
  }

  float scalar(const ScalarInput& s) const {
    if (s.texture.index < 0) return s.value;
    float t = texel(s.texture)[s.channel];
    if (s.invert) t = 1.0f - t;
    return std::clamp(s.value * t, 0.0f, 1.0f);
  }

  mat::Bsdf parameters(const SurfaceInputs& s, bool vertexColourTints) const {
    mat::Bsdf b = inputValues(s);
    glm::vec3 color = b.baseColor;
    if (s.baseColor.texture.index >= 0) color *= glm::vec3(texel(s.baseColor.texture));
    if (vertexColourTints) color *= ctx_.hit.vertexColor;  // glTF: COLOR_0 multiplies base colour
    b.baseColor = glm::clamp(color, glm::vec3(0.0f), glm::vec3(1.0f));
    b.roughness = scalar(s.roughness);
    b.metallic = scalar(s.metallic);
    b.specular = scalar(s.specular);
    if (s.specularTint.texture.index >= 0 || s.transmissionTexture.index >= 0 ||
        s.clearcoat.texture.index >= 0 || s.clearcoatRoughness.texture.index >= 0) {
      dielectricExtras(s, b);
    }
    return b;
  }

  // The textured inputs of the specular tint, transmission and clear coat.
  void dielectricExtras(const SurfaceInputs& s, mat::Bsdf& b) const {
    if (s.specularTint.texture.index >= 0)
      b.specularTint *= glm::vec3(texel(s.specularTint.texture));
    if (s.transmissionTexture.index >= 0) {
      const float t = texel(s.transmissionTexture).r;
      b.transmission = std::clamp(b.transmission * t, 0.0f, 1.0f);
    }
    b.clearcoat = scalar(s.clearcoat);
    b.clearcoatRoughness = scalar(s.clearcoatRoughness);
  }

  // dp/du and dp/dv of the hit triangle in texture `r`'s (transformed) UVs (zero for
  // degenerate UVs).
  void surfaceTangents(const TextureRef& r, glm::vec3& dpdu, glm::vec3& dpdv) const {
    dpdu = dpdv = glm::vec3(0.0f);
    if (!tri_.hasUvs(r.uvSet)) return;
    const glm::vec3 p0 = tri_.position(0);
    const glm::vec3 e1 = tri_.position(1) - p0;
    const glm::vec3 e2 = tri_.position(2) - p0;
    const glm::vec2 uv0 = r.transform.apply(tri_.uv(r.uvSet, 0));
    const glm::vec2 t1 = r.transform.apply(tri_.uv(r.uvSet, 1)) - uv0,
                    t2 = r.transform.apply(tri_.uv(r.uvSet, 2)) - uv0;
    const float det = t1.x * t2.y - t1.y * t2.x;
    if (!(std::abs(det) > 1e-20f)) return;
    dpdu = (t2.y * e1 - t1.y * e2) / det;
    dpdv = (t1.x * e2 - t2.x * e1) / det;
  }

  mat::TangentFrame tangentFrame(const glm::vec3& n, const TextureRef& r) const {
    return normalMapFrame(tri_, ctx_.hit, n, r);
  }

  // A normal map's filtered texel as a unit tangent-space normal: RGB, or a normal-xy file's
  // X, Y (grey and alpha of its two-channel texture) with Z reconstructed by its codec.
  glm::vec3 tangentNormal(const TextureRef& r, const glm::vec4& c,
                          mat::NormalMapConvention convention) const {
    if (ctx_.scene.textures[r.index].encoding != tex::MapCodec::NormalXy)
      return mat::decodeNormalMap(glm::vec3(c), convention);
    const tex::TangentNormal t = tex::decodeNormalXy(c.x, c.w);
    return {t.x, convention == mat::NormalMapConvention::DirectX ? -t.y : t.y, t.z};
  }

  glm::vec3 shadingNormal(const SurfaceInputs& s) const {
    if (s.normalMap.texture.index < 0 && s.bump.texture.index < 0) return base_;
    glm::vec3 n = base_;
    const TextureRef& normalMap = s.normalMap.texture;
    if (normalMap.index >= 0 && normalMap.mapping.projected()) {
      n = projectedNormalMap(s.normalMap);
    } else if (normalMap.index >= 0 && tri_.hasUvs(normalMap.uvSet)) {
      const glm::vec4 c = texel(normalMap);
      const glm::vec3 nt = mat::scaleNormalStrength(
          tangentNormal(normalMap, c, convention(s.normalMap)), s.normalMap.strength);
      const mat::TangentFrame frame = tangentFrame(n, normalMap);
      n = mat::perturbNormal(n, frame.tangent, frame.bitangentSign, nt);
    }
    if (s.bump.texture.index >= 0 && s.bump.texture.mapping.projected()) {
      n = projectedBump(s.bump, n);
    } else if (s.bump.texture.index >= 0 && tri_.hasUvs(s.bump.texture.uvSet)) {
      n = bumped(s.bump, n);
    }
    const bool finite = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
    return finite && glm::dot(n, n) > 0.0f ? glm::normalize(n) : base_;
  }

  static mat::NormalMapConvention convention(const NormalMapInput& m) {
    return m.directX ? mat::NormalMapConvention::DirectX : mat::NormalMapConvention::OpenGL;
  }

  // A projected normal map: each lookup's tangent-space normal reoriented by the whiteout blend
  // (Golus 2017) in the mapping space, blended by the lookups' weights, back to world space.
  glm::vec3 projectedNormalMap(const NormalMapInput& m) const {
    const ProjectedLookups lookups = projectLookups(m.texture, mapping_);
    glm::vec3 sum(0.0f);
    for (int i = 0; i < lookups.count; ++i) {
      const ProjectedLookup& l = lookups.lookup[i];
      const glm::vec3 nt = mat::scaleNormalStrength(
          tangentNormal(m.texture, lookup(ctx_.scene, m.texture.index, l.footprint), convention(m)),
          m.strength);
      sum += l.weight * whiteoutNormal(l, lookups.normal, nt);
    }
    return normalToWorld(lookups, sum, base_);
  }

  // A projected bump map: each lookup's bumped normal (below, with the projection's steps per
  // unit of u and v taken to world space), blended by the lookups' weights.
  glm::vec3 projectedBump(const BumpInput& b, const glm::vec3& n) const {
    const ProjectedLookups lookups = projectLookups(b.texture, mapping_);
    const glm::mat3 toWorld = glm::inverse(lookups.toMapping);
    glm::vec3 sum(0.0f);
    for (int i = 0; i < lookups.count; ++i) {
      const ProjectedLookup& l = lookups.lookup[i];
      sum += l.weight * bumpedAt(b, l.footprint, toWorld * l.dqdu, toWorld * l.dqdv, n);
    }
    return sum;
  }

  // Bump mapping: height differences over about half the footprint (pbrt-v4's choice of
  // du = (|du/dx| + |du/dy|) / 2, or a small constant when the footprint is zero).
  glm::vec3 bumped(const BumpInput& b, const glm::vec3& n) const {
    glm::vec3 dpdu, dpdv;
    surfaceTangents(b.texture, dpdu, dpdv);
    return bumpedAt(b, b.texture.footprint(footprint_, footprint1_), dpdu, dpdv, n);
  }

  glm::vec3 bumpedAt(const BumpInput& b, const tex::Footprint& fp, const glm::vec3& dpdu,
                     const glm::vec3& dpdv, const glm::vec3& n) const {
    const tex::Texture& image = *ctx_.scene.textures[b.texture.index].image;
    float du = 0.5f * (std::abs(fp.dudx) + std::abs(fp.dudy));
    float dv = 0.5f * (std::abs(fp.dvdx) + std::abs(fp.dvdy));
    du = std::max(du, 0.5f / image.width());
    dv = std::max(dv, 0.5f / image.height());
    tex::Footprint shifted = fp;
    const float h0 = lookup(ctx_.scene, b.texture.index, fp)[b.channel];
    shifted.u = fp.u + du;
    const float hu = lookup(ctx_.scene, b.texture.index, shifted)[b.channel];
    shifted.u = fp.u;
    shifted.v = fp.v + dv;
    const float hv = lookup(ctx_.scene, b.texture.index, shifted)[b.channel];
    return mat::bumpNormal(n, dpdu, dpdv, (hu - h0) / du, (hv - h0) / dv, b.strength);
  }

  MaskHit maskHit() const {
    return {ctx_.scene,        footprint_,
            footprint1_,       ctx_.hit.vertexColor,
            ctx_.hit.position, ctx_.geometricNormal,
            ctx_.normal,       &ctx_.scene.shapes[ctx_.hit.shape].curvature,
            tri_.corners,      ctx_.hit.barycentrics,
            ctx_.query,        ctx_.sampler,
            fileOcclusion(),   &mapping_};
  }

  // The mask's source (scene/layer_mask.h) through its operators, times its multiply chain
  // (evaluated first, so its AO rays draw their random numbers first).
  static float maskValue(const MaskInput& k, const MaskHit& hit, MaskReadings& readings) {
    const float second = k.multiply ? maskValue(*k.multiply, hit, readings) : 1.0f;
    const float raw =
        std::visit([&](const auto& source) { return source.evaluate(hit, readings); }, k.source);
    return mat::applyMaskOps(k.ops, raw, second);
  }

  // The mesh file's occlusion map of the hit triangle's material there, if the shape keeps
  // them (Shape::fileOcclusion).
  const OcclusionInput* fileOcclusion() const {
    const Shape& shape = ctx_.scene.shapes[ctx_.hit.shape];
    if (shape.fileOcclusion.empty() || tri_.mesh->triangleMaterial.empty()) return nullptr;
    const int local = tri_.mesh->triangleMaterial[ctx_.hit.triangle];
    return local >= 0 ? &shape.fileOcclusion[local] : nullptr;
  }

  const ShadingContext& ctx_;
  HitTriangle tri_;  // the hit triangle's corners in world space
  glm::vec3 base_;   // the normal the maps perturb: shading or height-field normal
  std::optional<LayerHeights> heights_;  // per-layer parallax: the layers' weights
  MaskReadings readings_;                // the masks' AO and cavity values, for the AOVs
  tex::Footprint footprint_;             // of UV set 0
  tex::Footprint footprint1_;            // of UV set 1
  MappingHit mapping_;                   // for projected mappings
};

}  // namespace

bool constantBsdf(const Material& m, mat::Bsdf& out) {
  if (m.kind == MaterialKind::Emissive || m.layers.size() != 1 || m.usesTextures ||
      m.variety.active())
    return false;
  const SurfaceInputs& s = m.layers[0];
  bool textured = false;
  forEachTexture(s,
                 [&](const TextureRef& r) { textured = textured || r.index >= 0 || r.present(); });
  if (textured) return false;
  out = inputValues(s);  // the tint and clamp happen in shadeConstant
  out.energyCompensation = m.energyCompensation;
  return true;
}

// A material with a Variety map: its lookups moved per tile cell, its surface shifted.
[[gnu::noinline]] static ShadedSurface shadeVaried(const Material& m, const ShadingContext& ctx) {
  const VarietyInput& v = m.variety;
  const std::uint32_t seed = varietySeed(v, ctx.hit.shape, ctx.hit.instance);
  SurfaceShader shader(ctx);
  if (v.movesLookups()) shader.varyLookups(v, seed);
  ShadedSurface out = shader.shade(m);
  if (v.shiftsSurface() && m.kind != MaterialKind::Emissive) {
    const glm::vec3 p = v.space == VarietyInput::Space::Uv ? glm::vec3(ctx.hit.uv, 0.0f)
                        : v.space == VarietyInput::Space::Object
                            ? glm::vec3(ctx.scene.shapes[ctx.hit.shape].worldToObject *
                                        glm::vec4(ctx.hit.position, 1.0f))
                            : ctx.hit.position;
    varySurface(v, varietyNoise(v, seed, p), out.bsdf);
  }
  return out;
}

ShadedSurface shadeSurface(const Material& material, const ShadingContext& ctx) {
  if (material.variety.active()) return shadeVaried(material, ctx);
  return SurfaceShader(ctx).shade(material);
}

glm::vec4 lookupTexture(const Scene& scene, const TextureRef& r, const tex::Footprint& set0,
                        const tex::Footprint& set1) {
  return lookup(scene, r.index, r.footprint(set0, set1));
}

float occlusionAt(const Scene& scene, const OcclusionInput& o, const tex::Footprint& set0,
                  const tex::Footprint& set1) {
  if (o.texture.index < 0) return 1.0f;
  const float t = lookupTexture(scene, o.texture, set0, set1)[o.channel];
  return 1.0f + o.strength * (t - 1.0f);
}

}  // namespace tessera
