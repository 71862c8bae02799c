// Polygonal control meshes for subdivision surfaces: positions, faces of any size (>= 3),
// face-varying UVs, per-vertex colours, edge creases, corner sharpness and holes.
// The subdivision module (geometry/subdivision.h) turns them into limit-surface triangles.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

// A semi-sharp or infinitely sharp edge (sharpness >= 10 behaves as infinitely sharp).
struct EdgeCrease {
  uint32_t v0 = 0, v1 = 0;
  float sharpness = 0.0f;
};

// A semi-sharp or infinitely sharp vertex.
struct CornerSharpness {
  uint32_t vertex = 0;
  float sharpness = 0.0f;
};

// Faces are stored flat: face f has faceVertexCounts[f] vertices, listed counter-clockwise
// (seen from the front) in faceVertexIndices starting at the running offset. Optional data is
// either empty or complete:
//  - uvs + uvIndices: face-varying texture coordinates, one uvIndices entry per face-vertex
//    (same layout as faceVertexIndices), texturing convention (v = 0 at the image top);
//  - colors: one linear RGB colour per vertex (interpolated like positions);
//  - faceMaterial: one entry per face, index into the caller's material list or -1.
struct ControlMesh {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> faceVertexCounts;
  std::vector<uint32_t> faceVertexIndices;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> uvIndices;
  std::vector<glm::vec3> colors;
  std::vector<int32_t> faceMaterial;
  std::vector<EdgeCrease> creases;
  std::vector<CornerSharpness> corners;
  std::vector<uint32_t> holes;  // indices of faces that are not rendered (OpenSubdiv holes)

  size_t faceCount() const { return faceVertexCounts.size(); }
  bool hasUvs() const { return !uvIndices.empty(); }
};

// Checks everything OpenSubdiv and the tessellator rely on and throws InputError (prefixed by
// `what`, e.g. "shapes[2]") naming the first problem: empty mesh, non-finite positions or UVs,
// faces with fewer than 3 vertices, out-of-range indices, a vertex repeated within a face,
// attribute arrays of the wrong size, edges shared by more than two faces (non-manifold) or
// by two faces with the same direction (inconsistent winding), bad crease/corner/hole entries.
// Non-manifold vertices (two fans meeting at one vertex) are accepted: OpenSubdiv treats them
// as infinitely sharp corners.
void validateControlMesh(const ControlMesh& mesh, const std::string& what);

// Applies an affine object-to-world matrix to the positions (creases, UVs are unchanged).
void transformControlMesh(ControlMesh& mesh, const glm::mat4& objectToWorld);

// Built-in control meshes, in object space, counter-clockwise seen from outside.

// The unit cube [-0.5, 0.5]^3 as 8 shared vertices and 6 quads. UVs: one cell of a 3 x 2 atlas
// per face (2 % gutter), so the UVs have seams along every edge.
ControlMesh makeControlCube();

// A cube-sphere: every cube face split into n x n quads and projected onto the unit sphere
// (n >= 1). Catmull-Clark makes it round. UVs: each cube face maps to one cell of a 3 x 2
// atlas (with a 2 % gutter), so the UVs have seams along the cube edges.
ControlMesh makeControlCubeSphere(int n);

// A flat grid of n x n quads on the unit square in the XZ plane ([-0.5, 0.5]^2, normal +Y),
// u = x + 0.5, v = z + 0.5. The tessellator's boundary rule (sharp boundary edges and corners)
// keeps the limit surface on the square's outline.
ControlMesh makeControlPlane(int n);

// Reads an OBJ file keeping its polygons (no triangulation): positions, face-varying UVs
// (flipped to v = 0 at the top, like the triangle loader), vertex colours when every vertex
// has them. Materials of the .mtl file are not imported; the shape's material applies.
// Throws InputError for unreadable or unparsable files and validates the result.
ControlMesh loadControlMeshObj(const std::string& path);

}  // namespace tessera
