// Control-mesh topology for OpenSubdiv and per-edge tessellation rates.
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "subdivision_detail.h"
#include "tessera/core/error.h"

namespace tessera::subdivision_detail {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// OpenSubdiv reports topology errors through a process-wide callback: collect them per thread
// so createRefiner can put them into its InputError.
thread_local std::string tFarErrors;

void collectFarError(Far::ErrorType, const char* message) {
  if (!tFarErrors.empty()) tFarErrors += "; ";
  tFarErrors += message ? message : "unknown error";
}

Sdc::SchemeType schemeType(SubdivisionDesc::Scheme scheme) {
  switch (scheme) {
    case SubdivisionDesc::Scheme::Loop:
      return Sdc::SCHEME_LOOP;
    case SubdivisionDesc::Scheme::Bilinear:
      return Sdc::SCHEME_BILINEAR;
    case SubdivisionDesc::Scheme::CatmullClark:
      break;
  }
  return Sdc::SCHEME_CATMARK;
}

// Distance from `eye` to the closest point of segment [a, b].
float segmentDistance(const glm::vec3& eye, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(eye - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(eye - (a + t * ab));
}

}  // namespace

std::unique_ptr<Far::TopologyRefiner> createRefiner(const ControlMesh& mesh,
                                                    SubdivisionDesc::Scheme scheme,
                                                    const std::string& what) {
  static std::once_flag once;
  std::call_once(once, [] { Far::SetErrorCallback(collectFarError); });

  // Step 1: describe the topology; unsigned indices are read as OpenSubdiv's int Index.
  Far::TopologyDescriptor d;
  d.numVertices = int(mesh.positions.size());
  d.numFaces = int(mesh.faceVertexCounts.size());
  d.numVertsPerFace = reinterpret_cast<const int*>(mesh.faceVertexCounts.data());
  d.vertIndicesPerFace = reinterpret_cast<const Far::Index*>(mesh.faceVertexIndices.data());
  std::vector<Far::Index> creasePairs, cornerVerts;
  std::vector<float> creaseWeights, cornerWeights;
  for (const EdgeCrease& c : mesh.creases) {
    creasePairs.push_back(Far::Index(c.v0));
    creasePairs.push_back(Far::Index(c.v1));
    creaseWeights.push_back(c.sharpness);
  }
  for (const CornerSharpness& c : mesh.corners) {
    cornerVerts.push_back(Far::Index(c.vertex));
    cornerWeights.push_back(c.sharpness);
  }
  d.numCreases = int(creaseWeights.size());
  d.creaseVertexIndexPairs = creasePairs.data();
  d.creaseWeights = creaseWeights.data();
  d.numCorners = int(cornerWeights.size());
  d.cornerVertexIndices = cornerVerts.data();
  d.cornerWeights = cornerWeights.data();
  d.numHoles = int(mesh.holes.size());
  d.holeIndices = reinterpret_cast<const Far::Index*>(mesh.holes.data());
  Far::TopologyDescriptor::FVarChannel uvChannel;
  if (mesh.hasUvs()) {
    uvChannel.numValues = int(mesh.uvs.size());
    uvChannel.valueIndices = reinterpret_cast<const Far::Index*>(mesh.uvIndices.data());
    d.numFVarChannels = 1;
    d.fvarChannels = &uvChannel;
  }

  // Step 2: scheme options and refiner construction.
  Sdc::Options options;
  options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  options.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_BOUNDARIES);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  tFarErrors.clear();
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(d, Factory::Options(schemeType(scheme), options)));
  if (!refiner) {
    throw InputError(what + ": OpenSubdiv rejected the control mesh: " +
                     (tFarErrors.empty() ? std::string("invalid topology") : tFarErrors));
  }
  return refiner;
}

std::vector<int> computeEdgeRates(const Far::TopologyLevel& level, const ControlMesh& mesh,
                                  const glm::mat4& objectToWorld, const SubdivisionDesc& desc,
                                  const CameraProjection* camera) {
  const int edges = level.GetNumEdges();
  if (!desc.adaptive) return std::vector<int>(size_t(edges), 1 << desc.level);
  // Adaptive: pixels per world unit at distance d is k / d (face-on projection).
  const float k =
      float(camera->imageHeight) / (2.0f * std::tan(glm::radians(camera->fovYDegrees) * 0.5f));
  const int maxRate = 1 << desc.maxLevel;
  std::vector<int> rates(static_cast<size_t>(edges));
  for (int e = 0; e < edges; ++e) {
    const auto ev = level.GetEdgeVertices(e);
    const glm::vec3 a = glm::vec3(objectToWorld * glm::vec4(mesh.positions[size_t(ev[0])], 1.0f));
    const glm::vec3 b = glm::vec3(objectToWorld * glm::vec4(mesh.positions[size_t(ev[1])], 1.0f));
    const float length = glm::length(b - a);
    const float d = std::max(segmentDistance(camera->position, a, b), 1e-6f * length + 1e-30f);
    const double pixels = double(length) * k / d;
    const double r = std::ceil(pixels / double(desc.maxEdgePixels));
    rates[size_t(e)] = int(std::clamp(r, 1.0, double(maxRate)));
  }
  return rates;
}

}  // namespace tessera::subdivision_detail
