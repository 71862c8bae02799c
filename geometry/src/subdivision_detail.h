// Internals of the subdivision module shared by its sources; not a public interface.
#pragma once

#include <opensubdiv/bfr/surfaceFactory.h>
#include <opensubdiv/bfr/tessellation.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/geometry/control_mesh.h"
#include "tessera/geometry/subdivision.h"

namespace tessera::subdivision_detail {

// Builds OpenSubdiv's topology for `mesh` (already validated): creases, corners and holes,
// one face-varying channel (0) for the UVs when present. Boundary rule: sharp boundary edges
// and corners (VTX_BOUNDARY_EDGE_AND_CORNER); UVs interpolated linearly along UV boundaries
// and seams (FVAR_LINEAR_BOUNDARIES). Throws InputError with OpenSubdiv's message on failure.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> createRefiner(const ControlMesh& mesh,
                                                                SubdivisionDesc::Scheme scheme,
                                                                const std::string& what);

// Segments per base-level edge (indexed like the refiner's level-0 edges): 2^level, or the
// adaptive rate from the edge's projected length (see CameraProjection).
std::vector<int> computeEdgeRates(const OpenSubdiv::Far::TopologyLevel& level,
                                  const ControlMesh& mesh, const glm::mat4& objectToWorld,
                                  const SubdivisionDesc& desc, const CameraProjection* camera);

// Rates of one face's edges, in face-edge order (`rates` is resized to the face's edge count).
void faceRates(const OpenSubdiv::Far::TopologyLevel& level, int face,
               const std::vector<int>& edgeRates, std::vector<int>& rates);

// The tessellation pattern of a face with these edge rates, in triangles.
OpenSubdiv::Bfr::Tessellation makePattern(const OpenSubdiv::Bfr::Parameterization& param,
                                          const std::vector<int>& rates);

// What the tessellation at the current rates holds: its triangles and the points inside faces.
struct Inventory {
  size_t triangles = 0, interiorPoints = 0;
};

// Scales the edge rates down (never below 1) until the tessellation has at most `budget`
// triangles; `limited` is set when it had to. Throws InputError (prefixed with `what`) when
// even rate 1 everywhere is over the budget.
Inventory applyBudget(const OpenSubdiv::Bfr::SurfaceFactory& factory,
                      const OpenSubdiv::Far::TopologyLevel& level, size_t budget,
                      std::vector<int>& edgeRates, bool& limited, const std::string& what);

// The memory the output and its construction take, known exactly before any of it is
// allocated: per vertex position, normal, UV and colour, and as much again while normals are
// rebuilt and boundary points shared; per triangle its indices and material.
uint64_t tessellationBytes(size_t vertices, size_t triangles);

// Extra vertices the UV seams will need (a copy per further UV value at a point), so the
// output can be reserved exactly and never reallocates (no 2x memory peak).
size_t countSeamCopies(const OpenSubdiv::Bfr::SurfaceFactory& factory,
                       const OpenSubdiv::Far::TopologyLevel& level,
                       const std::vector<int>& edgeRates);

}  // namespace tessera::subdivision_detail
