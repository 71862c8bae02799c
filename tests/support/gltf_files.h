// Writes small glTF / GLB test files by hand: binary buffers, base64 data URIs, the GLB
// container, and a textured quad whose images come from external files, data URIs or GLB
// buffer views. Header-only and dependency-free, shared by the geometry unit tests and the
// integration tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tessera::test {

// Little binary buffer builder: appends arrays at 4-byte aligned offsets.
struct ByteWriter {
  std::vector<unsigned char> bytes;
  template <typename T>
  size_t put(const std::vector<T>& values) {
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    const size_t offset = bytes.size();
    bytes.resize(offset + values.size() * sizeof(T));
    std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
    return offset;
  }
  std::string str() const { return std::string(bytes.begin(), bytes.end()); }
};

// RFC 4648 base64, for data URIs.
inline std::string base64(const std::vector<unsigned char>& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t b0 = in[i];
    const uint32_t b1 = i + 1 < in.size() ? in[i + 1] : 0;
    const uint32_t b2 = i + 2 < in.size() ? in[i + 2] : 0;
    const uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += table[(triple >> 18) & 63];
    out += table[(triple >> 12) & 63];
    out += i + 1 < in.size() ? table[(triple >> 6) & 63] : '=';
    out += i + 2 < in.size() ? table[triple & 63] : '=';
  }
  return out;
}

// Replaces every "@KEY@" in `text`.
inline std::string substitute(std::string text, const std::string& key, const std::string& value) {
  const std::string marker = "@" + key + "@";
  for (size_t pos; (pos = text.find(marker)) != std::string::npos;) {
    text.replace(pos, marker.size(), value);
  }
  return text;
}

// Writes a binary glTF: the 12-byte header, the JSON chunk (space-padded) and the BIN chunk
// (zero-padded), each padded to 4 bytes.
inline void writeGlbFile(const std::string& path, std::string json,
                         std::vector<unsigned char> bin) {
  while (json.size() % 4 != 0) json.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::vector<unsigned char> out;
  const auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<uint32_t>(json.size()));
  u32(0x4E4F534Au);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  u32(static_cast<uint32_t>(bin.size()));
  u32(0x004E4942u);  // "BIN\0"
  out.insert(out.end(), bin.begin(), bin.end());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

// Where a textured quad's images live.
enum class ImageSource { ExternalFile, DataUri, BufferView };

// A quad over [-1, 1]^2 in z = 0 facing +z, uv (0, 0) at its top-left corner (-1, 1), drawn
// once per material (one primitive each, same vertices). `materials`, `textures` and
// `samplers` are the JSON objects of those arrays; `images` the encoded image files. `uv0`
// is TEXCOORD_0 of the corners (-1, 1), (1, 1), (1, -1), (-1, -1); `uv1`, when not empty,
// TEXCOORD_1.
struct TexturedQuad {
  std::vector<float> uv0{0, 0, 1, 0, 1, 1, 0, 1};
  std::vector<float> uv1;
  std::vector<std::vector<unsigned char>> images;
  std::vector<std::string> materials{R"({"name": "m0"})"};
  std::vector<std::string> textures;
  std::vector<std::string> samplers;
  std::string topLevel;  // extra top-level members, e.g. R"("extensionsUsed": ["KHR_..."])"

  // Writes the quad as `stem`.gltf (external files, data URIs) or `stem`.glb (buffer views)
  // into `dir`; returns the file's path.
  std::string write(const std::string& dir, const std::string& stem, ImageSource source) const {
    ByteWriter w;
    const size_t pos = w.put(std::vector<float>{-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0});
    const size_t nrm = w.put(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    const size_t uv = w.put(uv0);
    const size_t idx = w.put(std::vector<uint16_t>{0, 3, 2, 0, 2, 1});
    const size_t uvSet1 = w.put(uv1.empty() ? uv0 : uv1);  // view 4, used only with uv1
    const size_t geometryBytes = w.bytes.size();
    std::string views = view(pos, 48) + "," + view(nrm, 48) + "," + view(uv, 32) + "," +
                        view(idx, 12) + "," + view(uvSet1, 32);
    std::string images;
    for (size_t i = 0; i < this->images.size(); ++i) {
      if (i > 0) images += ",";
      if (source == ImageSource::ExternalFile) {
        const std::string name = stem + "_image" + std::to_string(i) + ".png";
        const auto& bytes = this->images[i];
        std::ofstream(dir + "/" + name, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
        images += R"({"uri": ")" + name + "\"}";
      } else if (source == ImageSource::DataUri) {
        images += R"({"uri": "data:image/png;base64,)" + base64(this->images[i]) + "\"}";
      } else {
        const size_t offset = w.put(this->images[i]);
        views += ',';
        views += view(offset, this->images[i].size());
        images += R"({"bufferView": )" + std::to_string(5 + i) + R"(, "mimeType": "image/png"})";
      }
    }
    const bool binary = source == ImageSource::BufferView;
    const std::string buffer = binary ? R"({"byteLength": )" + std::to_string(w.bytes.size()) + "}"
                                      : R"({"uri": "data:application/octet-stream;base64,)" +
                                            base64(std::vector<unsigned char>(
                                                w.bytes.begin(), w.bytes.begin() + geometryBytes)) +
                                            R"(", "byteLength": )" + std::to_string(geometryBytes) +
                                            "}";
    std::string prims;
    for (size_t m = 0; m < materials.size(); ++m) {
      if (m > 0) prims += ",";
      prims += R"({"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2)" +
               std::string(uv1.empty() ? "" : R"(, "TEXCOORD_1": 4)") +
               R"(}, "indices": 3, "material": )" + std::to_string(m) + "}";
    }
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}], "meshes": [{"primitives": [)" +
                       prims + "]}], \"materials\": [" + join(materials) + "]";
    if (!textures.empty()) json += ", \"textures\": [" + join(textures) + "]";
    if (!samplers.empty()) json += ", \"samplers\": [" + join(samplers) + "]";
    if (!images.empty()) json += ", \"images\": [" + images + "]";
    if (!topLevel.empty()) json += ", " + topLevel;
    json += R"(, "buffers": [)" + buffer + "], \"bufferViews\": [" + views + R"(],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC2"}]})";
    const std::string path = dir + "/" + stem + (binary ? ".glb" : ".gltf");
    if (binary) {
      writeGlbFile(path, json, w.bytes);
    } else {
      std::ofstream(path, std::ios::binary) << json;
    }
    return path;
  }

 private:
  static std::string view(size_t offset, size_t length) {
    return R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) + R"(, "byteLength": )" +
           std::to_string(length) + "}";
  }
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out += ',';
      out += items[i];
    }
    return out;
  }
};

}  // namespace tessera::test
