// Step 2 of the tessellation (subdivision.cpp): the triangle budget the edge rates are scaled
// to, and the vertices and memory of the output, all counted from Bfr's tessellation patterns
// before a single point is evaluated.
#include <opensubdiv/bfr/surfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "subdivision_detail.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"

namespace tessera::subdivision_detail {
namespace {

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;

// Triangles and interior points the current rates produce.
Inventory countPatterns(const Bfr::SurfaceFactory& factory, const Far::TopologyLevel& level,
                        const std::vector<int>& edgeRates) {
  Inventory inv;
  std::vector<int> rates;
  for (int f = 0; f < level.GetNumFaces(); ++f) {
    if (!factory.FaceHasLimitSurface(f)) continue;
    faceRates(level, f, edgeRates, rates);
    const Bfr::Tessellation pattern = makePattern(factory.GetFaceParameterization(f), rates);
    inv.triangles += size_t(pattern.GetNumFacets());
    inv.interiorPoints += size_t(pattern.GetNumInteriorCoords());
  }
  return inv;
}

}  // namespace

void faceRates(const Far::TopologyLevel& level, int face, const std::vector<int>& edgeRates,
               std::vector<int>& rates) {
  const auto fe = level.GetFaceEdges(face);
  rates.resize(size_t(fe.size()));
  for (int i = 0; i < fe.size(); ++i) rates[size_t(i)] = edgeRates[size_t(fe[i])];
}

Bfr::Tessellation makePattern(const Bfr::Parameterization& param, const std::vector<int>& rates) {
  return Bfr::Tessellation(param, int(rates.size()), rates.data(),
                           Bfr::Tessellation::Options().SetFacetSize(3));
}

Inventory applyBudget(const Bfr::SurfaceFactory& factory, const Far::TopologyLevel& level,
                      size_t budget, std::vector<int>& edgeRates, bool& limited,
                      const std::string& what) {
  Inventory inv = countPatterns(factory, level, edgeRates);
  for (int iteration = 0; inv.triangles > budget; ++iteration) {
    const bool allOne =
        std::all_of(edgeRates.begin(), edgeRates.end(), [](int r) { return r == 1; });
    if (allOne || iteration == 32) {
      throw InputError(what + ".subdivision: the triangle budget (" + std::to_string(budget) +
                       ") is too small for this control mesh (" + std::to_string(inv.triangles) +
                       " triangles at the lowest rate)");
    }
    const double s = std::sqrt(double(budget) / double(inv.triangles)) * 0.98;
    for (int& r : edgeRates) r = std::max(1, int(double(r) * s));
    limited = true;
    inv = countPatterns(factory, level, edgeRates);
  }
  return inv;
}

uint64_t tessellationBytes(size_t vertices, size_t triangles) {
  constexpr uint64_t kBytesPerVertex = 2 * (12 + 12 + 8 + 12);
  constexpr uint64_t kBytesPerTriangle = 12 + 4;
  return addBytes(multiplyBytes(vertices, kBytesPerVertex),
                  multiplyBytes(triangles, kBytesPerTriangle));
}

size_t countSeamCopies(const Bfr::SurfaceFactory& factory, const Far::TopologyLevel& level,
                       const std::vector<int>& edgeRates) {
  if (level.GetNumFVarChannels() == 0) return 0;
  size_t copies = 0;
  std::unordered_map<uint64_t, char> cornerValues;
  std::vector<uint8_t> vertexSeen(size_t(level.GetNumVertices()), 0);
  std::vector<std::pair<int, int>> edgeValues(size_t(level.GetNumEdges()), {-1, -1});
  for (int f = 0; f < level.GetNumFaces(); ++f) {
    if (!factory.FaceHasLimitSurface(f)) continue;
    const auto fv = level.GetFaceVertices(f);
    const auto fe = level.GetFaceEdges(f);
    const auto fvv = level.GetFaceFVarValues(f, 0);
    for (int i = 0; i < fv.size(); ++i) {
      const bool newPair =
          cornerValues.try_emplace((uint64_t(uint32_t(fv[i])) << 32) | uint32_t(fvv[i]), 0).second;
      if (newPair && vertexSeen[size_t(fv[i])]) ++copies;
      vertexSeen[size_t(fv[i])] = 1;
      const int e = fe[i];
      std::pair<int, int> ends{fvv[i], fvv[(i + 1) % fv.size()]};
      if (level.GetEdgeVertices(e)[0] != fv[i]) std::swap(ends.first, ends.second);
      if (edgeValues[size_t(e)].first < 0) {
        edgeValues[size_t(e)] = ends;
      } else if (edgeValues[size_t(e)] != ends) {
        copies += size_t(edgeRates[size_t(e)] - 1);
      }
    }
  }
  return copies;
}

}  // namespace tessera::subdivision_detail
