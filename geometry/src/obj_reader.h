// Internal: running tinyobjloader on a file, shared by the triangle loader (obj_loader.cpp) and
// the polygonal control-mesh reader (control_mesh_obj.cpp).
#pragma once

#include <tiny_obj_loader.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tessera::geometry_detail {

// A face of 256 corners or more: tinyobjloader keeps a face's corner count in a byte, so its
// count comes from the line scan.
struct LargeFace {
  size_t ordinal =
      0;  // among the file's faces of three corners or more (those tinyobjloader keeps)
  size_t corners = 0;
  size_t line = 0;
};

// What tinyobjloader read from an OBJ file (polygons kept as they are: its own triangulation is
// quadratic in a face's size), with every face's true corner count.
struct ObjData {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::vector<std::vector<uint32_t>> faceCorners;  // per shape, per face: its corner count
  std::vector<LargeFace> largeFaces;               // in file order
  // The line of face `ordinal` (counted over all shapes) if it is a large face, else 0.
  size_t largeFaceLine(size_t ordinal) const;
};

// Parses `path` (vertex colours only when every vertex has them). Throws InputError naming the
// file with tinyobjloader's message on failure, and — when `materialsRequired` — naming the
// file, line and path of an `mtllib` line none of whose files can be read. Warnings (a missing
// material library when not required among them) go to `warnings` or, when null, to stderr.
void parseObjFile(const std::string& path, bool materialsRequired, ObjData& data,
                  std::vector<std::string>* warnings);

// Line facts of an OBJ file, gathered while its numbers are checked.
struct ObjLineFacts {
  // Each `mtllib` line: its number and the file names on it.
  std::vector<std::pair<size_t, std::vector<std::string>>> materialLibraries;
  std::vector<LargeFace> largeFaces;  // `f` lines with 256 corners or more
};

// Throws InputError naming the file and line when a coordinate of a v/vn/vt/vp line is not a
// finite number (tinyobjloader would read it as 0); else returns the line facts above.
// parseObjFile calls it first.
ObjLineFacts scanObjLines(const std::string& path);

}  // namespace tessera::geometry_detail
