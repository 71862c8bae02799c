// Subdivision surfaces with displacement: a polygonal ControlMesh is refined with
// OpenSubdiv 3.5 (Far topology + Bfr limit surfaces and tessellation patterns), optionally
// displaced along the limit normal by up to five height-map layers, and returned as one
// watertight, indexed TriangleMesh in world space.
//
// Tessellation rate: every control edge gets one rate (number of segments), either uniform
// (2^level) or adaptive from its projected length in the camera; the rate is computed once per
// edge and the points on an edge are evaluated once and shared by both faces, so the output is
// crack-free by construction (bit-identical shared vertices), with or without displacement.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "tessera/geometry/control_mesh.h"
#include "tessera/geometry/displacement.h"
#include "tessera/geometry/mesh.h"

namespace tessera {

struct SubdivisionDesc {
  enum class Scheme { CatmullClark, Loop, Bilinear };
  Scheme scheme = Scheme::CatmullClark;
  // Uniform: every control edge is cut into 2^level segments (level 0..12); a quad then gives
  // 2 * 4^level triangles, the same vertices as OpenSubdiv's uniform refinement to that level.
  int level = 0;
  // Adaptive (needs a camera): each control edge is cut into ceil(length in pixels /
  // maxEdgePixels) segments, at most 2^maxLevel (maxLevel 0..12).
  bool adaptive = false;
  float maxEdgePixels = 1.0f;
  int maxLevel = 8;
  // Upper bound on the triangles of this mesh: rates are scaled down until it holds.
  size_t triangleBudget = 20'000'000;
};

// Scene-file names: "catmull-clark", "loop", "bilinear".
bool parseSubdivisionScheme(std::string_view name, SubdivisionDesc::Scheme& scheme);
const char* subdivisionSchemeName(SubdivisionDesc::Scheme scheme);

// What the adaptive rate needs of the camera: its position, vertical field of view and image
// height. An edge at distance d (its closest point to the eye) of world length L is taken to
// cover L * imageHeight / (2 tan(fovY / 2) d) pixels: its projected length when seen
// face-on, an upper bound for every orientation, so edges outside the view frustum (visible in
// reflections and shadows) are diced by distance too.
struct CameraProjection {
  glm::vec3 position{0.0f};
  float fovYDegrees = 40.0f;
  int imageHeight = 480;
};

struct TessellationStats {
  size_t controlFaces = 0;
  size_t triangles = 0;
  size_t vertices = 0;
  size_t seamVertices = 0;  // extra vertices for UV seams (same position, other UV)
  int minEdgeRate = 0, maxEdgeRate = 0;
  bool budgetLimited = false;  // rates were scaled down to meet triangleBudget
};

// Tessellates `mesh` (object space) with `desc`, displaces it by `layers` (summed, along the
// limit normal, heights in object units) and transforms the result by `objectToWorld`.
// Output: positions, normals (limit normals, or recomputed from the displaced triangles when
// displaced), UVs when the mesh has them, colours when it has them, triangleMaterial from
// mesh.faceMaterial (else -1). Holes produce no triangles. The arrays are allocated once at
// their final size; positions keeps capacity for one more element, so an Embree geometry may
// share it (rtcSetSharedGeometryBuffer reads 16 bytes at the last vertex).
// Throws InputError prefixed with `what` (e.g. "shapes[3]") for invalid topology (see
// validateControlMesh), a control face of more than 256 vertices, a tessellation that would
// exceed the memory limit (requireMemory, before it is allocated), invalid options, Loop on
// non-triangles, more than 5 layers, displacement
// without UVs, or an adaptive rate without a camera.
TriangleMesh tessellate(const ControlMesh& mesh, const glm::mat4& objectToWorld,
                        const SubdivisionDesc& desc, std::span<const DisplacementLayer> layers,
                        const CameraProjection* camera, const std::string& what = "mesh",
                        TessellationStats* stats = nullptr);

}  // namespace tessera
