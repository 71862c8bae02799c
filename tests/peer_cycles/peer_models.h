// The peer test's glTF models, written by the test itself: UV spheres and a floor quad with
// normals and UVs, one mesh and node per primitive, materials, samplers and embedded PNG
// images (GLB buffer views).
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gltf_files.h"

namespace tessera::test {

// One indexed triangle mesh with a material (an index into the model's materials).
struct PeerPrimitive {
  std::vector<float> positions, normals, uvs;
  std::vector<uint16_t> indices;
  int material = 0;
};

// A UV sphere: `rings` x `segments` quads, the seam duplicated so that u runs 0..1; v = 0 at
// the top (the image's top row in glTF), counter-clockwise seen from outside.
inline PeerPrimitive uvSphere(const glm::vec3& centre, float radius, int material,
                              int segments = 48, int rings = 24) {
  PeerPrimitive p;
  p.material = material;
  const float pi = 3.14159265358979f;
  for (int i = 0; i <= rings; ++i) {
    const float theta = pi * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      const glm::vec3 x = centre + radius * n;
      p.positions.insert(p.positions.end(), {x.x, x.y, x.z});
      p.normals.insert(p.normals.end(), {n.x, n.y, n.z});
      p.uvs.insert(p.uvs.end(), {static_cast<float>(j) / static_cast<float>(segments),
                                 static_cast<float>(i) / static_cast<float>(rings)});
    }
  }
  const auto at = [&](int i, int j) { return static_cast<uint16_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      p.indices.insert(p.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      p.indices.insert(p.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return p;
}

// A horizontal square of side 2 * halfSize at height y, facing +Y, UVs 0..1 (u along +X, v
// along +Z).
inline PeerPrimitive horizontalQuad(float y, float halfSize, int material) {
  PeerPrimitive p;
  p.material = material;
  const float s = halfSize;
  p.positions = {-s, y, -s, -s, y, s, s, y, s, s, y, -s};
  p.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  p.uvs = {0, 0, 0, 1, 1, 1, 1, 0};
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

// A vertical square of side 2 * halfSize centred at `centre`, facing +Z, UVs 0..1 (u along +X,
// v downwards: the image upright seen from the front), split along its top-left to bottom-right
// diagonal (Cycles 3.4 mis-weights an emission texture over the other split, docs/peer-cycles.md).
inline PeerPrimitive verticalQuad(const glm::vec3& centre, float halfSize, int material) {
  PeerPrimitive p;
  p.material = material;
  const float s = halfSize, x = centre.x, y = centre.y, z = centre.z;
  p.positions = {x - s, y - s, z, x + s, y - s, z, x + s, y + s, z, x - s, y + s, z};
  p.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  p.uvs = {0, 1, 1, 1, 1, 0, 0, 0};
  p.indices = {0, 1, 3, 1, 2, 3};
  return p;
}

// A square floor in the plane y = 0, side 2 * halfSize, facing +Y.
inline PeerPrimitive floorQuad(float halfSize, int material) {
  PeerPrimitive p;
  p.material = material;
  const float s = halfSize;
  p.positions = {-s, 0, -s, -s, 0, s, s, 0, s, s, 0, -s};
  p.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  p.uvs = {0, 0, 0, 1, 1, 1, 1, 0};
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

// A glTF model: primitives, the JSON objects of its materials and textures, and encoded
// images stored in the GLB's binary chunk; optionally camera and light nodes (each node's JSON,
// placed after the mesh nodes) with their `cameras` and `KHR_lights_punctual` lights.
struct PeerModel {
  std::vector<PeerPrimitive> primitives;
  std::vector<std::string> materials;
  std::vector<std::string> textures;
  std::vector<std::string> samplers;
  std::vector<std::vector<unsigned char>> images;
  std::vector<std::string> extensionsUsed;
  std::vector<std::string> extraNodes;
  std::vector<std::string> cameras;
  std::vector<std::string> punctualLights;

  // Writes the model as a binary glTF at `path`.
  void writeGlb(const std::string& path) const {
    ByteWriter w;
    std::vector<std::string> views, accessors, meshes, nodes;
    const auto addView = [&](size_t offset, size_t length) {
      views.push_back(R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) +
                      R"(, "byteLength": )" + std::to_string(length) + "}");
      return views.size() - 1;
    };
    const auto addAccessor = [&](size_t view, int componentType, size_t count,
                                 const std::string& type, const std::string& bounds) {
      accessors.push_back(R"({"bufferView": )" + std::to_string(view) + R"(, "componentType": )" +
                          std::to_string(componentType) + R"(, "count": )" + std::to_string(count) +
                          R"(, "type": ")" + type + "\"" + bounds + "}");
      return std::to_string(accessors.size() - 1);
    };
    for (const PeerPrimitive& p : primitives) {
      const size_t n = p.positions.size() / 3;
      const std::string pos = addAccessor(addView(w.put(p.positions), p.positions.size() * 4), 5126,
                                          n, "VEC3", bounds(p.positions));
      const std::string nrm =
          addAccessor(addView(w.put(p.normals), p.normals.size() * 4), 5126, n, "VEC3", "");
      const std::string uv =
          addAccessor(addView(w.put(p.uvs), p.uvs.size() * 4), 5126, n, "VEC2", "");
      const std::string idx = addAccessor(addView(w.put(p.indices), p.indices.size() * 2), 5123,
                                          p.indices.size(), "SCALAR", "");
      meshes.push_back(R"({"primitives": [{"attributes": {"POSITION": )" + pos + R"(, "NORMAL": )" +
                       nrm + R"(, "TEXCOORD_0": )" + uv + R"(}, "indices": )" + idx +
                       R"(, "material": )" + std::to_string(p.material) + "}]}");
      nodes.push_back(R"({"mesh": )" + std::to_string(meshes.size() - 1) + "}");
    }
    nodes.insert(nodes.end(), extraNodes.begin(), extraNodes.end());
    std::vector<std::string> images;
    for (const auto& bytes : this->images) {
      const size_t view = addView(w.put(bytes), bytes.size());
      images.push_back(R"({"bufferView": )" + std::to_string(view) +
                       R"(, "mimeType": "image/png"})");
    }
    std::string sceneNodes;
    for (size_t i = 0; i < nodes.size(); ++i) sceneNodes += (i ? "," : "") + std::to_string(i);
    std::string json = R"({"asset": {"version": "2.0", "generator": "tessera peer test"},
      "scene": 0, "scenes": [{"nodes": [)" +
                       sceneNodes + "]}], \"nodes\": [" + join(nodes) + "], \"meshes\": [" +
                       join(meshes) + "], \"materials\": [" + join(materials) + "]";
    if (!textures.empty()) json += ", \"textures\": [" + join(textures) + "]";
    if (!samplers.empty()) json += ", \"samplers\": [" + join(samplers) + "]";
    if (!images.empty()) json += ", \"images\": [" + join(images) + "]";
    if (!cameras.empty()) json += ", \"cameras\": [" + join(cameras) + "]";
    if (!punctualLights.empty()) {
      json +=
          R"(, "extensions": {"KHR_lights_punctual": {"lights": [)" + join(punctualLights) + "]}}";
    }
    if (!extensionsUsed.empty()) {
      std::vector<std::string> quoted;
      for (const std::string& e : extensionsUsed) quoted.push_back("\"" + e + "\"");
      json += ", \"extensionsUsed\": [" + join(quoted) + "]";
    }
    json += R"(, "buffers": [{"byteLength": )" + std::to_string(w.bytes.size()) +
            "}], \"bufferViews\": [" + join(views) + "], \"accessors\": [" + join(accessors) + "]}";
    writeGlbFile(path, json, w.bytes);
  }

 private:
  static std::string bounds(const std::vector<float>& xyz) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
      const glm::vec3 p(xyz[i], xyz[i + 1], xyz[i + 2]);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const auto v = [](const glm::vec3& a) {
      return "[" + std::to_string(a.x) + ", " + std::to_string(a.y) + ", " + std::to_string(a.z) +
             "]";
    };
    return R"(, "min": )" + v(lo) + R"(, "max": )" + v(hi);
  }
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
    return out;
  }
};

}  // namespace tessera::test
