// Tessellation of subdivision limit surfaces with displacement (see subdivision.h).
//
// Algorithm:
//  1. validate the control mesh and options; build OpenSubdiv's topology (Far);
//  2. one rate per control edge (uniform or adaptive), scaled down to meet the triangle budget
//     (subdivision_topology.cpp, subdivision_budget.cpp);
//  3. per face: Bfr limit surfaces (vertex, face-varying UV, colour) and a Bfr tessellation
//     pattern from the face's edge rates; corner and edge points are evaluated by the first
//     face that reaches them and shared by the others (copies with other UVs at UV seams);
//     every evaluated point is displaced along its limit normal;
//  4. to world space; normals from the displaced triangles (area weighted), shared across seams.
#include "tessera/geometry/subdivision.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/tessellation.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "subdivision_detail.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"

namespace tessera {
namespace {

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;
using Surface = Bfr::Surface<float>;
constexpr uint32_t kNone = ~0u;
constexpr uint32_t kMaxSubdividedFaceVertices = 256;
using subdivision_detail::faceRates;
using subdivision_detail::Inventory;
using subdivision_detail::makePattern;

// Step 1: option checks that do not need the topology.
void validateOptions(const ControlMesh& mesh, const SubdivisionDesc& desc,
                     std::span<const DisplacementLayer> layers, const CameraProjection* camera,
                     const std::string& what) {
  validateControlMesh(mesh, what);
  validateDisplacementLayers(layers, what + ".displacement");
  if (desc.level < 0 || desc.level > 12) {
    throw InputError(what + ".subdivision.level: must be 0..12, got " + std::to_string(desc.level));
  }
  if (desc.adaptive) {
    if (desc.maxLevel < 0 || desc.maxLevel > 12) {
      throw InputError(what + ".subdivision.max_level: must be 0..12, got " +
                       std::to_string(desc.maxLevel));
    }
    if (!(desc.maxEdgePixels > 0.0f) || !std::isfinite(desc.maxEdgePixels)) {
      throw InputError(what + ".subdivision.max_edge_pixels: must be a positive number");
    }
    if (!camera || camera->imageHeight < 1 || !(camera->fovYDegrees > 0.0f)) {
      throw InputError(what + ".subdivision: an adaptive rate needs a camera");
    }
  }
  if (desc.triangleBudget < 1) throw InputError(what + ".subdivision: triangle budget is zero");
  if (!layers.empty() && !mesh.hasUvs()) {
    throw InputError(what + ".displacement: the control mesh has no texture coordinates");
  }
  // OpenSubdiv's limit surface of an n-sided face costs time and memory growing faster than
  // n^2 (a 2000-sided face takes minutes and gigabytes): control faces are bounded.
  for (size_t f = 0; f < mesh.faceVertexCounts.size(); ++f) {
    if (mesh.faceVertexCounts[f] > kMaxSubdividedFaceVertices) {
      throw InputError(what + ".subdivision: control face " + std::to_string(f) + " has " +
                       std::to_string(mesh.faceVertexCounts[f]) + " vertices; subdivided faces " +
                       "may have at most " + std::to_string(kMaxSubdividedFaceVertices) +
                       " (split it into smaller polygons)");
    }
  }
  if (desc.scheme == SubdivisionDesc::Scheme::Loop) {
    for (size_t f = 0; f < mesh.faceVertexCounts.size(); ++f) {
      if (mesh.faceVertexCounts[f] != 3) {
        throw InputError(what + ".subdivision.scheme: loop needs triangles, face " +
                         std::to_string(f) + " has " + std::to_string(mesh.faceVertexCounts[f]) +
                         " vertices (use catmull-clark)");
      }
    }
  }
}

// Step 3: the per-face state and the shared-point bookkeeping of the whole mesh.
class Tessellator {
 public:
  Tessellator(const ControlMesh& mesh, const Far::TopologyLevel& level,
              const Bfr::SurfaceFactory& factory, const std::vector<int>& edgeRates,
              std::span<const DisplacementLayer> layers, TriangleMesh& out)
      : mesh_(mesh),
        level_(level),
        factory_(factory),
        edgeRates_(edgeRates),
        layers_(layers),
        out_(out),
        hasUv_(mesh.hasUvs()),
        hasColor_(!mesh.colors.empty()),
        corners_(mesh.positions.size()),
        edges_(size_t(level.GetNumEdges())) {}

  void run() {
    for (int f = 0; f < level_.GetNumFaces(); ++f) {
      if (factory_.FaceHasLimitSurface(f)) tessellateFace(f);
    }
  }
  // (copy, original) pairs of seam vertices: same position, other UV.
  const std::vector<std::pair<uint32_t, uint32_t>>& seamCopies() const { return copies_; }

 private:
  struct CornerRecord {
    uint32_t out = kNone, uv = kNone;
  };
  struct EdgeRecord {
    uint32_t first = kNone, uvA = kNone, uvB = kNone;  // uv values at edge vertices 0 and 1
  };

  void prepareFace(int f);
  void tessellateFace(int f);
  uint32_t cornerPoint(int f, int i, const float* uv);
  void edgePoints(int f, int i, const float* coords, std::vector<int>& boundary, int offset);
  uint32_t emitPoint(const float uv[2]);
  uint32_t emitCopy(uint32_t original, const float uv[2]);

  const ControlMesh& mesh_;
  const Far::TopologyLevel& level_;
  const Bfr::SurfaceFactory& factory_;
  const std::vector<int>& edgeRates_;
  std::span<const DisplacementLayer> layers_;
  TriangleMesh& out_;
  bool hasUv_, hasColor_;
  std::vector<CornerRecord> corners_;
  std::unordered_map<uint64_t, uint32_t> extraCorners_;  // (vertex, uv value) at UV seams
  std::vector<EdgeRecord> edges_;
  std::vector<std::pair<uint32_t, uint32_t>> copies_;
  // Current face: limit surfaces, their patch points, footprint steps, fallback normal.
  Surface posSurface_, uvSurface_;
  std::vector<float> posPatch_, uvPatch_, colorPatch_, coords_;
  std::vector<int> rates_, boundary_, facets_;
  float stepU_ = 1.0f, stepV_ = 1.0f;
  glm::vec3 faceNormal_{0.0f, 0.0f, 1.0f};
  int32_t material_ = -1;
};

void Tessellator::prepareFace(int f) {
  // Limit surfaces of the face and their local patch points.
  factory_.InitVertexSurface(f, &posSurface_);
  const Surface::PointDescriptor d3(3), d2(2);
  posPatch_.resize(size_t(posSurface_.GetNumPatchPoints()) * 3);
  posSurface_.PreparePatchPoints(&mesh_.positions[0].x, d3, posPatch_.data(), d3);
  if (hasColor_) {
    colorPatch_.resize(posPatch_.size());
    posSurface_.PreparePatchPoints(&mesh_.colors[0].x, d3, colorPatch_.data(), d3);
  }
  if (hasUv_) {
    factory_.InitFaceVaryingSurface(f, &uvSurface_, 0);
    uvPatch_.resize(size_t(uvSurface_.GetNumPatchPoints()) * 2);
    uvSurface_.PreparePatchPoints(&mesh_.uvs[0].x, d2, uvPatch_.data(), d2);
  }
  // Footprint steps: one segment of the face's tessellation in each parametric direction.
  faceRates(level_, f, edgeRates_, rates_);
  if (rates_.size() == 4) {
    stepU_ = 1.0f / float(std::max(rates_[0], rates_[2]));
    stepV_ = 1.0f / float(std::max(rates_[1], rates_[3]));
  } else {
    int sum = 0;
    for (int r : rates_) sum += r;
    stepU_ = stepV_ = float(rates_.size()) / float(sum);
  }
  // Fallback normal where the limit normal is degenerate: the control polygon's Newell normal.
  const auto fv = level_.GetFaceVertices(f);
  glm::vec3 n(0.0f);
  for (int i = 0; i < fv.size(); ++i) {
    const glm::vec3& a = mesh_.positions[size_t(fv[i])];
    const glm::vec3& b = mesh_.positions[size_t(fv[(i + 1) % fv.size()])];
    n += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const float len = glm::length(n);
  faceNormal_ = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  material_ = mesh_.faceMaterial.empty() ? -1 : mesh_.faceMaterial[size_t(f)];
}

uint32_t Tessellator::emitPoint(const float uv[2]) {
  const Surface::PointDescriptor d3(3), d2(2);
  float p[3], du[3], dv[3];
  posSurface_.Evaluate(uv, posPatch_.data(), d3, p, du, dv);
  glm::vec3 position(p[0], p[1], p[2]);
  glm::vec3 n = glm::cross(glm::vec3(du[0], du[1], du[2]), glm::vec3(dv[0], dv[1], dv[2]));
  const float len = glm::length(n);
  n = len > 0.0f && std::isfinite(len) ? n / len : faceNormal_;
  if (hasUv_) {
    float t[2], dtu[2], dtv[2];
    uvSurface_.Evaluate(uv, uvPatch_.data(), d2, t, dtu, dtv);
    out_.uvs.push_back({t[0], t[1]});
    if (!layers_.empty()) {
      // Displacement along the limit normal; footprint = one tessellation step in UV.
      const tex::Footprint fp{
          t[0], t[1], dtu[0] * stepU_, dtu[1] * stepU_, dtv[0] * stepV_, dtv[1] * stepV_};
      position += displacementHeight(layers_, fp) * n;
    }
  }
  if (hasColor_) {
    float c[3];
    posSurface_.Evaluate(uv, colorPatch_.data(), d3, c);
    out_.colors.push_back({c[0], c[1], c[2]});
  }
  out_.positions.push_back(position);
  out_.normals.push_back(n);
  return uint32_t(out_.positions.size() - 1);
}

uint32_t Tessellator::emitCopy(uint32_t original, const float uv[2]) {
  const glm::vec3 p = out_.positions[original], n = out_.normals[original];
  out_.positions.push_back(p);
  out_.normals.push_back(n);
  if (hasColor_) {
    const glm::vec3 c = out_.colors[original];
    out_.colors.push_back(c);
  }
  float t[2];
  uvSurface_.Evaluate(uv, uvPatch_.data(), Surface::PointDescriptor(2), t);
  out_.uvs.push_back({t[0], t[1]});
  const uint32_t index = uint32_t(out_.positions.size() - 1);
  copies_.emplace_back(index, original);
  return index;
}

uint32_t Tessellator::cornerPoint(int f, int i, const float* uv) {
  const uint32_t v = uint32_t(level_.GetFaceVertices(f)[i]);
  const uint32_t value = hasUv_ ? uint32_t(level_.GetFaceFVarValues(f, 0)[i]) : 0u;
  CornerRecord& rec = corners_[v];
  if (rec.out == kNone) {
    rec.out = emitPoint(uv);
    rec.uv = value;
    return rec.out;
  }
  if (rec.uv == value) return rec.out;
  // UV seam at this vertex: one copy per further UV value.
  auto [it, inserted] = extraCorners_.try_emplace((uint64_t(v) << 32) | value, kNone);
  if (inserted) it->second = emitCopy(rec.out, uv);
  return it->second;
}

void Tessellator::edgePoints(int f, int i, const float* coords, std::vector<int>& boundary,
                             int offset) {
  const auto fv = level_.GetFaceVertices(f);
  const int e = level_.GetFaceEdges(f)[i];
  const int n = edgeRates_[size_t(e)] - 1;  // points strictly inside the edge
  if (n <= 0) return;
  const bool reversed = level_.GetEdgeVertices(e)[0] != fv[i];
  uint32_t uvA = 0, uvB = 0;
  if (hasUv_) {
    const auto fvv = level_.GetFaceFVarValues(f, 0);
    uvA = uint32_t(fvv[i]);
    uvB = uint32_t(fvv[(i + 1) % fv.size()]);
    if (reversed) std::swap(uvA, uvB);
  }
  EdgeRecord& rec = edges_[size_t(e)];
  // Face-local point j (from face vertex i) is point k of the edge (from its vertex 0).
  const auto local = [&](int k) { return reversed ? n - 1 - k : k; };
  if (rec.first == kNone) {
    rec.first = uint32_t(out_.positions.size());
    rec.uvA = uvA;
    rec.uvB = uvB;
    for (int k = 0; k < n; ++k) emitPoint(coords + 2 * (offset + 1 + local(k)));
  }
  const bool shareUv = rec.uvA == uvA && rec.uvB == uvB;
  for (int k = 0; k < n; ++k) {
    const int j = local(k);
    uint32_t index = rec.first + uint32_t(k);
    if (!shareUv) index = emitCopy(index, coords + 2 * (offset + 1 + j));
    boundary[size_t(offset + 1 + j)] = int(index);
  }
}

void Tessellator::tessellateFace(int f) {
  prepareFace(f);
  const Bfr::Tessellation pattern = makePattern(posSurface_.GetParameterization(), rates_);
  coords_.resize(size_t(pattern.GetNumCoords()) * 2);
  pattern.GetCoords(coords_.data());
  // Boundary coordinates run around the face: corner i, then the points of edge i.
  const int boundaryCount = pattern.GetNumBoundaryCoords();
  boundary_.assign(size_t(boundaryCount), -1);
  int offset = 0;
  for (size_t i = 0; i < rates_.size(); ++i) {
    boundary_[size_t(offset)] = int(cornerPoint(f, int(i), coords_.data() + 2 * offset));
    edgePoints(f, int(i), coords_.data(), boundary_, offset);
    offset += rates_[i];
  }
  // Interior points belong to this face alone.
  const int interiorBase = int(out_.positions.size());
  for (int k = boundaryCount; k < pattern.GetNumCoords(); ++k) emitPoint(coords_.data() + 2 * k);
  // Facets: pattern coordinate indices -> output vertex indices.
  facets_.resize(size_t(pattern.GetNumFacets()) * 3);
  pattern.GetFacets(facets_.data());
  for (int& index : facets_) {
    index = index < boundaryCount ? boundary_[size_t(index)] : interiorBase + index - boundaryCount;
  }
  for (size_t t = 0; t < facets_.size(); t += 3) {
    out_.triangles.push_back(
        {uint32_t(facets_[t]), uint32_t(facets_[t + 1]), uint32_t(facets_[t + 2])});
    out_.triangleMaterial.push_back(material_);
  }
}

// Step 4: world space; normals from the displaced triangles or the transformed limit normals.
void finishMesh(TriangleMesh& out, const glm::mat4& objectToWorld, bool displaced,
                const std::vector<std::pair<uint32_t, uint32_t>>& copies) {
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(objectToWorld)));
  for (glm::vec3& p : out.positions) p = glm::vec3(objectToWorld * glm::vec4(p, 1.0f));
  for (glm::vec3& n : out.normals) n = normalMatrix * n;
  if (displaced) {
    // The limit normal stays only as a tie-breaker for vertices whose triangles have no area.
    for (glm::vec3& n : out.normals) n *= 1e-30f / std::max(glm::length(n), 1e-30f);
    for (const glm::uvec3& t : out.triangles) {
      const glm::vec3& a = out.positions[t.x];
      const glm::vec3 c = glm::cross(out.positions[t.y] - a, out.positions[t.z] - a);
      out.normals[t.x] += c;
      out.normals[t.y] += c;
      out.normals[t.z] += c;
    }
    // Seam copies and their originals are one surface point: pool, then share.
    for (const auto& [copy, original] : copies) out.normals[original] += out.normals[copy];
    for (const auto& [copy, original] : copies) out.normals[copy] = out.normals[original];
  }
  for (glm::vec3& n : out.normals) {
    const float len = glm::length(n);
    n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace

bool parseSubdivisionScheme(std::string_view name, SubdivisionDesc::Scheme& scheme) {
  if (name == "catmull-clark") {
    scheme = SubdivisionDesc::Scheme::CatmullClark;
  } else if (name == "loop") {
    scheme = SubdivisionDesc::Scheme::Loop;
  } else if (name == "bilinear") {
    scheme = SubdivisionDesc::Scheme::Bilinear;
  } else {
    return false;
  }
  return true;
}

const char* subdivisionSchemeName(SubdivisionDesc::Scheme scheme) {
  switch (scheme) {
    case SubdivisionDesc::Scheme::Loop:
      return "loop";
    case SubdivisionDesc::Scheme::Bilinear:
      return "bilinear";
    case SubdivisionDesc::Scheme::CatmullClark:
      break;
  }
  return "catmull-clark";
}

TriangleMesh tessellate(const ControlMesh& mesh, const glm::mat4& objectToWorld,
                        const SubdivisionDesc& desc, std::span<const DisplacementLayer> layers,
                        const CameraProjection* camera, const std::string& what,
                        TessellationStats* stats) {
  // Step 1: validation and topology.
  validateOptions(mesh, desc, layers, camera, what);
  const auto refiner = subdivision_detail::createRefiner(mesh, desc.scheme, what);
  const Far::TopologyLevel& level = refiner->GetLevel(0);

  // Step 2: edge rates within the budget; reserve the output exactly (seam copies aside).
  std::vector<int> edgeRates =
      subdivision_detail::computeEdgeRates(level, mesh, objectToWorld, desc, camera);
  // Bfr approximates the limit surface near extraordinary vertices by a patch tree of this
  // depth: as deep as the finest rate (so uniform level N reproduces OpenSubdiv's level-N limit
  // points exactly), at most 6 (irregular patches grow by 4x per level).
  const int maxRate = *std::max_element(edgeRates.begin(), edgeRates.end());
  int depth = 2;
  while ((1 << depth) < maxRate && depth < 6) ++depth;
  Bfr::RefinerSurfaceFactory<>::Options factoryOptions;
  factoryOptions.SetApproxLevelSmooth(depth);
  if (mesh.hasUvs()) factoryOptions.SetDefaultFVarID(0);
  const Bfr::RefinerSurfaceFactory<> factory(*refiner, factoryOptions);
  bool limited = false;
  const Inventory inv = subdivision_detail::applyBudget(factory, level, desc.triangleBudget,
                                                        edgeRates, limited, what);
  size_t vertices = mesh.positions.size() + inv.interiorPoints;
  for (int r : edgeRates) vertices += size_t(r - 1);
  vertices += subdivision_detail::countSeamCopies(factory, level, edgeRates);
  requireMemory(subdivision_detail::tessellationBytes(vertices, inv.triangles),
                what + ".subdivision: the tessellation (" + std::to_string(inv.triangles) +
                    " triangles, " + std::to_string(vertices) + " vertices)");
  TriangleMesh out;
  // One spare position: Embree may then share the buffer (it reads 16 bytes per vertex).
  out.positions.reserve(vertices + 1);
  out.normals.reserve(vertices);
  if (mesh.hasUvs()) out.uvs.reserve(vertices);
  if (!mesh.colors.empty()) out.colors.reserve(vertices);
  out.triangles.reserve(inv.triangles);
  out.triangleMaterial.reserve(inv.triangles);

  // Step 3: per-face tessellation with shared boundary points.
  Tessellator tessellator(mesh, level, factory, edgeRates, layers, out);
  tessellator.run();

  // Step 4: world space and normals.
  finishMesh(out, objectToWorld, !layers.empty(), tessellator.seamCopies());
  if (stats) {
    stats->controlFaces = mesh.faceCount();
    stats->triangles = out.triangles.size();
    stats->vertices = out.positions.size();
    stats->seamVertices = tessellator.seamCopies().size();
    const auto [lo, hi] = std::minmax_element(edgeRates.begin(), edgeRates.end());
    stats->minEdgeRate = edgeRates.empty() ? 0 : *lo;
    stats->maxEdgeRate = edgeRates.empty() ? 0 : *hi;
    stats->budgetLimited = limited;
  }
  return out;
}

}  // namespace tessera
