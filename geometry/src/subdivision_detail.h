// Internals of the subdivision module shared by its sources; not a public interface.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>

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

}  // namespace tessera::subdivision_detail
