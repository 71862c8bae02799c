// Texture lookups of a rasterized fragment through tessera::tex::sample: the footprint is the
// fragment's UV and the analytic derivatives of the perspective mapping (fragment.h), so the
// filter (EWA with a weight map by default) sees the pixel's exact elliptical footprint, not
// a ray-differential estimate.
//
// Thread-safety: as tex::sample (thread-safe; the texture is immutable). Allocation: none
// (call tex::prepareFilter up front for the weight-map filters).
#pragma once

#include "tessera/raster/fragment.h"
#include "tessera/texturing/texture.h"

namespace tessera::raster {

// The footprint of the fragment for the UV pair at attributes (u, u + 1).
template <int N>
tex::Footprint footprintAt(const TriangleSetup<N>& t, const Fragment<N>& f, int u) {
  const glm::dvec2 du = attributeDerivatives(t, f, u), dv = attributeDerivatives(t, f, u + 1);
  tex::Footprint fp;
  fp.u = static_cast<float>(f.attributes[u]);
  fp.v = static_cast<float>(f.attributes[u + 1]);
  fp.dudx = static_cast<float>(du.x);
  fp.dudy = static_cast<float>(du.y);
  fp.dvdx = static_cast<float>(dv.x);
  fp.dvdy = static_cast<float>(dv.y);
  return fp;
}

template <int N>
tex::Rgba sampleAt(const tex::Texture& texture, const TriangleSetup<N>& t, const Fragment<N>& f,
                   int u, const tex::FilterOptions& options = {}) {
  return tex::sample(texture, footprintAt(t, f, u), options);
}

}  // namespace tessera::raster
