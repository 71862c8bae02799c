// sample(): footprint sanitising (the degenerate-footprint rules) and dispatch to the filters.
// Each FilterMode's implementation is chosen here; its weight-map kind comes from its row in
// kFilterModeTable (filter_modes.h).
#include <algorithm>
#include <cmath>

#include "ewa_filter.h"
#include "ewa_stochastic.h"
#include "interpolating_filters.h"
#include "streamed_texture.h"
#include "tessera/texturing/weight_map.h"

namespace tessera::tex {
namespace {

// Options clamped to what keeps the cost bounded and the weights meaningful.
FilterOptions sanitisedOptions(const FilterOptions& o) {
  FilterOptions s = o;
  s.maxAnisotropy = o.maxAnisotropy >= 1.0f ? std::min(o.maxAnisotropy, 64.0f) : 1.0f;
  s.gaussianAlpha = o.gaussianAlpha > 0.0f && std::isfinite(o.gaussianAlpha)
                        ? std::clamp(o.gaussianAlpha, 1e-3f, 100.0f)
                        : 2.0f;
  s.weightMapResolution = std::clamp(o.weightMapResolution, 8, 4096);
  s.weightMapResolution += s.weightMapResolution & 1;  // the quarter map needs an even size
  return s;
}

// The cached Gaussian weight map of a weight-map mode (its kind from the mode's table row);
// null for the other modes, for values outside the enum and when the cache is full (all three
// then get exact EWA).
const WeightMap* gaussianMapFor(FilterMode mode, const FilterOptions& sanitised) {
  if (static_cast<std::size_t>(mode) >= allFilterModes().size()) return nullptr;
  const FilterModeInfo& info = filterModeInfo(mode);
  if (!info.gaussianWeightMap) return nullptr;
  return cachedGaussianWeightMap(info.weightMapKind, sanitised.weightMapResolution,
                                 sanitised.gaussianAlpha);
}

Rgba finiteRgba(const detail::Rgba4& c) {
  Rgba r = c.toRgba();
  // Only reachable if texel sums overflow float; a NaN never leaves sample().
  if (!std::isfinite(r.r)) r.r = 0.0f;
  if (!std::isfinite(r.g)) r.g = 0.0f;
  if (!std::isfinite(r.b)) r.b = 0.0f;
  if (!std::isfinite(r.a)) r.a = 0.0f;
  return r;
}

// What the derivatives of a footprint with a finite centre say: NaN (unknown footprint) wins
// over infinite (wider than the texture).
struct DerivativeFlags {
  bool nan = false, infinite = false;
};
DerivativeFlags derivativeFlags(const Footprint& fp) {
  DerivativeFlags f;
  for (float x : {fp.dudx, fp.dvdx, fp.dudy, fp.dvdy})
    f.nan |= std::isnan(x), f.infinite |= std::isinf(x);
  return f;
}

// `customMap` non-null: EWA with that map whatever options.mode says.
Rgba filter(const Texture& texture, const Footprint& fp, const FilterOptions& rawOptions,
            const WeightMap* customMap) {
  const Texture::Impl& tex = texture.impl();
  const detail::Rgba4 mean = detail::Rgba4::load(tex.mean);
  // Degenerate centre: the mean colour.
  if (!std::isfinite(fp.u) || !std::isfinite(fp.v)) return finiteRgba(mean);
  // A streamed texture is filtered by the module (texture_cache.h), whatever the mode, under the
  // same degenerate rules: infinite -> the mean, NaN -> a point footprint.
  if (tex.streamed) [[unlikely]] {
    const DerivativeFlags f = derivativeFlags(fp);
    if (f.infinite && !f.nan) return finiteRgba(mean);
    return finiteRgba(detail::sampleStreamed(tex, fp, /*pointFootprint=*/f.nan));
  }
  const float u = detail::canonicalCoordinate(fp.u, tex.desc.wrapU);
  const float v = detail::canonicalCoordinate(fp.v, tex.desc.wrapV);
  const FilterMode mode = customMap ? FilterMode::EwaWeightMap : rawOptions.mode;
  if (mode == FilterMode::Point) return finiteRgba(detail::pointSample(tex, u, v));
  const DerivativeFlags f = derivativeFlags(fp);
  // Unknown footprint (NaN derivatives) and the bilinear mode: bilinear on level 0.
  if (mode == FilterMode::Bilinear || f.nan)
    return finiteRgba(detail::bilinearAtLevel(tex, 0, u, v));
  // Infinite footprint: the mean colour.
  if (f.infinite) return finiteRgba(mean);
  if (mode == FilterMode::Trilinear) return finiteRgba(detail::trilinearSample(tex, u, v, fp));
  const FilterOptions options = sanitisedOptions(rawOptions);
  const WeightMap* map = customMap ? customMap : gaussianMapFor(mode, options);
  // Stochastic EWA with random numbers draws one texel; without them (and should the cache be
  // full) it is its expectation, the deterministic EWA of the same map.
  if (mode == FilterMode::EwaStochastic && fp.random.present && map != nullptr)
    return finiteRgba(detail::stochasticEwa(tex, u, v, fp, options, *map));
  return finiteRgba(detail::ewaFilter(tex, u, v, fp, options, map));
}

}  // namespace

Rgba sample(const Texture& texture, const Footprint& footprint, const FilterOptions& options) {
  return filter(texture, footprint, options, nullptr);
}

Rgba sample(const Texture& texture, const Footprint& footprint, const FilterOptions& options,
            const WeightMap& weightMap) {
  return filter(texture, footprint, options, weightMap.width() > 0 ? &weightMap : nullptr);
}

void prepareFilter(const FilterOptions& rawOptions) {
  const FilterOptions options = sanitisedOptions(rawOptions);
  gaussianMapFor(options.mode, options);
}

}  // namespace tessera::tex
