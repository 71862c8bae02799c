// Internal: running tinyobjloader on a file, shared by the triangle loader (obj_loader.cpp) and
// the polygonal control-mesh reader (control_mesh_obj.cpp).
#pragma once

#include <tiny_obj_loader.h>

#include <string>
#include <vector>

namespace tessera::geometry_detail {

// Parses `path` (triangulated or with polygons kept; vertex colours only when every vertex has
// them). Throws InputError naming the file with tinyobjloader's message on failure; warnings go
// to `warnings` or, when null, to stderr.
void parseObjFile(const std::string& path, bool triangulate, tinyobj::ObjReader& reader,
                  std::vector<std::string>* warnings);

// Throws InputError naming the file and line when a coordinate of a v/vn/vt/vp line is not a
// finite number (tinyobjloader would read it as 0). parseObjFile calls it first.
void checkObjNumbers(const std::string& path);

}  // namespace tessera::geometry_detail
