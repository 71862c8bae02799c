// Writes small glTF files with cameras and KHR_lights_punctual lights for the tests: a square
// floor (material "Floor") in the XZ plane, plus the caller's nodes, cameras and lights.
// Header-only, shared by the geometry unit tests and the integration tests.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "gltf_files.h"

namespace tessera::test {

// What goes around the floor (node 0, mesh 0): JSON array bodies, without brackets.
struct GltfSceneFile {
  float halfSize = 5.0f;   // the floor spans [-halfSize, halfSize]^2 at y = 0, facing +Y
  std::string floorNode;   // more members of node 0, e.g. R"(, "translation": [1, 2, 3])"
  std::string nodes;       // further nodes, from index 1 on
  std::vector<int> roots;  // root nodes besides node 0
  std::string cameras;     // "cameras" entries
  std::string lights;      // KHR_lights_punctual "lights" entries
  std::string floorMaterial = R"({"name": "Floor", "pbrMetallicRoughness":
      {"baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0, "roughnessFactor": 1}})";

  // Writes `path` (.gltf, the buffer as a data URI); returns it.
  std::string write(const std::string& path) const {
    const float s = halfSize;
    ByteWriter w;
    w.put(std::vector<float>{-s, 0, -s, s, 0, -s, s, 0, s, -s, 0, s});
    w.put(std::vector<float>{0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0});
    w.put(std::vector<uint16_t>{0, 3, 2, 0, 2, 1});
    std::string rootList = "0";
    for (int r : roots) rootList += ", " + std::to_string(r);
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [)" + rootList +
                       R"(]}], "scene": 0,
      "nodes": [{"mesh": 0, "name": "FloorNode")" +
                       floorNode + "}" + (nodes.empty() ? "" : ", " + nodes) + R"(],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                   "material": 0}]}],
      "materials": [)" +
                       floorMaterial + "]";
    if (!cameras.empty()) json += R"(, "cameras": [)" + cameras + "]";
    if (!lights.empty()) {
      json += R"(, "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [)" +
              lights + "]}}";
    }
    json += R"(, "buffers": [{"uri": "data:application/octet-stream;base64,)" + base64(w.bytes) +
            R"(", "byteLength": )" + std::to_string(w.bytes.size()) + R"(}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [)" +
            std::to_string(-s) + ", 0, " + std::to_string(-s) + "], \"max\": [" +
            std::to_string(s) + ", 0, " + std::to_string(s) + R"(]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
    std::ofstream(path) << json;
    return path;
  }
};

}  // namespace tessera::test
