// Texture-space rasterisation for baking: which triangle of a mesh covers each texel centre of
// an N x N map in UV space, at which barycentrics, and the padding (dilation) that extends the
// covered texels past the borders of the UV islands.
//
// Conventions: texel (x, y) has its centre at uv = ((x + 0.5) / N, (y + 0.5) / N); v = 0 is the
// first row (the texturing convention). A texel is covered when its centre lies inside a
// triangle; centres on an edge follow the top-left rule (as GPU rasterisers do), evaluated in
// exact integer arithmetic on UVs snapped to 1/256 of a texel, so that the texels along an edge
// two triangles share are covered by exactly one of them, and a centre on a vertex shared by a
// fan by exactly one triangle of the fan.
//
// Thread-safety: pure functions. Allocation: UvCoverage holds one int and one vec2 per texel
// (resolution^2 x 12 bytes), padding one int per texel.
// Degenerate input: triangles of zero UV area cover nothing; triangles with a UV coordinate
// outside [-64, 64] are skipped (counted in skippedTriangles); UVs outside [0, 1] are clipped
// to the map (no wrapping).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace tessera::bake {

// The largest map side a bake accepts (the fixed-point edge functions stay within 64 bits).
inline constexpr int kMaxBakeResolution = 16384;

// Calls covered(x, y, b1, b2) for every texel centre of an N x N map inside the UV triangle
// (uv0, uv1, uv2) under the top-left rule; (b1, b2) are the barycentric weights of corners 1
// and 2 at the texel centre. Returns false (and calls nothing) if the triangle was skipped for
// far-out UVs.
bool rasterizeUvTriangle(const glm::vec2& uv0, const glm::vec2& uv1, const glm::vec2& uv2,
                         int resolution,
                         const std::function<void(int x, int y, float b1, float b2)>& covered);

// Per texel: the covering triangle (-1: none) and its barycentrics (corners 1 and 2).
struct UvCoverage {
  int resolution = 0;
  std::vector<int> triangle;
  std::vector<glm::vec2> barycentrics;
  std::uint64_t coveredTexels = 0;
  // Texels whose centre a second triangle also covers (overlapping UVs); the first triangle,
  // in index order, keeps the texel.
  std::uint64_t overlappingTexels = 0;
  std::uint64_t skippedTriangles = 0;  // UVs outside [-64, 64]
};

// Rasterises every triangle of (uvs, triangles) into an N x N coverage map.
UvCoverage rasterizeUvs(const std::vector<glm::vec2>& uvs, const std::vector<glm::uvec3>& triangles,
                        int resolution);

// Padding: for each texel, the covered texel whose value it takes. Covered texels map to
// themselves; an uncovered texel at Chebyshev (8-neighbour) distance k <= rings from the covered
// set maps to the nearest (Euclidean) covered source among its neighbours of ring k - 1; all
// others map to -1. Exactly `rings` rings are filled.
std::vector<int> paddingSources(const UvCoverage& coverage, int rings);

}  // namespace tessera::bake
