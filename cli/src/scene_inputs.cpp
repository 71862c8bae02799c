// sceneInputFiles(): the files a scene's image depends on, including the ones its OBJ and glTF
// mesh files reference, resolved the way the loaders resolve them (geometry/load_util.h).
#include "tessera/cli/scene_inputs.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <variant>

#include "tessera/cli/fnv1a.h"
#include "tessera/geometry/load_util.h"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using geometry_detail::lowerExtension;
using geometry_detail::resolveAssetPath;

bool isRegularFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// Whitespace-separated tokens of a line; `\ ` keeps a space inside a token (as tinyobjloader's
// mtllib parsing does).
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::string current;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\\' && i + 1 < line.size() && line[i + 1] == ' ') {
      current += ' ';
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (!current.empty()) out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(current);
  return out;
}

// True for the MTL statements that name a texture file (map_Kd, map_Bump, bump, disp, ...).
bool isMtlTextureStatement(const std::string& keyword) {
  static const std::array<const char*, 5> plain = {"bump", "disp", "decal", "refl", "norm"};
  if (keyword.rfind("map_", 0) == 0) return true;
  return std::any_of(plain.begin(), plain.end(), [&](const char* k) { return keyword == k; });
}

// The texture files one MTL texture statement may name. tinyobjloader reads the file name as
// the rest of the line after the options (-s u v w, -bm b, ...), so every rest of the line that
// starts at a token is a candidate; the existing ones are listed, else the last token.
void addMtlTexture(const std::string& objPath, const std::vector<std::string>& words,
                   std::set<std::string>& out) {
  bool found = false;
  for (std::size_t first = 1; first < words.size(); ++first) {
    std::string rest = words[first];
    for (std::size_t k = first + 1; k < words.size(); ++k) rest += ' ' + words[k];
    for (const std::string& name : {words[first], rest}) {
      const std::string path = resolveAssetPath(objPath, name);
      if (isRegularFile(path)) {
        out.insert(path);
        found = true;
      }
    }
  }
  if (!found && words.size() > 1) out.insert(resolveAssetPath(objPath, words.back()));
}

// An OBJ's material libraries (beside the OBJ) and the texture maps they name.
void addObjDependencies(const std::string& objPath, std::set<std::string>& out) {
  std::ifstream obj(objPath);
  const fs::path dir = fs::path(objPath).parent_path();
  std::vector<std::string> libraries;
  for (std::string line; std::getline(obj, line);) {
    const std::vector<std::string> words = tokens(line);
    if (words.empty() || words[0] != "mtllib") continue;
    for (std::size_t i = 1; i < words.size(); ++i)
      libraries.push_back((dir / words[i]).lexically_normal().string());
  }
  for (const std::string& library : libraries) {
    out.insert(library);
    std::ifstream mtl(library);
    for (std::string line; std::getline(mtl, line);) {
      const std::vector<std::string> words = tokens(line);
      if (!words.empty() && isMtlTextureStatement(words[0])) addMtlTexture(objPath, words, out);
    }
  }
}

// The JSON of a .gltf file, or of a .glb's first chunk; null if it cannot be read.
nlohmann::json gltfJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  std::string_view text = data;
  if (data.size() >= 20 && data.compare(0, 4, "glTF") == 0) {
    // GLB: 12-byte header, then chunk length (little-endian), chunk type "JSON", chunk data.
    std::uint32_t length = 0;
    for (int i = 3; i >= 0; --i) length = (length << 8) | static_cast<unsigned char>(data[12 + i]);
    if (data.compare(16, 4, "JSON") != 0 || length > data.size() - 20) return nullptr;
    text = std::string_view(data).substr(20, length);
  }
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

// A glTF's external buffers and images (as the glTF loader resolves image URIs).
void addGltfDependencies(const std::string& path, std::set<std::string>& out) {
  const nlohmann::json j = gltfJson(path);
  if (!j.is_object()) return;
  for (const char* key : {"buffers", "images"}) {
    if (!j.contains(key) || !j[key].is_array()) continue;
    for (const nlohmann::json& item : j[key]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.empty() || geometry_detail::isDataUri(uri)) continue;
      out.insert(resolveAssetPath(path, geometry_detail::percentDecode(uri)));
    }
  }
}

void addMeshFile(const std::string& path, std::set<std::string>& out) {
  out.insert(path);
  if (!isRegularFile(path)) return;
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") addObjDependencies(path, out);
  if (ext == ".gltf" || ext == ".glb") addGltfDependencies(path, out);
}

// The file a texture, shape or light alternative names (its `file` member), if it has one.
template <typename Kind>
std::string fileOf(const Kind& kind) {
  return std::visit(
      [](const auto& k) -> std::string {
        if constexpr (requires { k.file; }) {
          return k.file;
        } else {
          return {};
        }
      },
      kind);
}

}  // namespace

std::vector<std::string> sceneInputFiles(const SceneDesc& desc) {
  std::set<std::string> files;
  for (const TextureDecl& t : desc.textures)
    if (const std::string f = fileOf(t.source); !f.empty()) files.insert(f);
  for (const ShapeDecl& s : desc.shapes)
    if (const std::string f = fileOf(s.source); !f.empty()) addMeshFile(f, files);
  for (const LightDecl& l : desc.lights)
    if (const std::string f = fileOf(l.kind); !f.empty()) files.insert(f);
  if (!desc.camera.gltfFile.empty()) files.insert(desc.camera.gltfFile);  // its camera
  return {files.begin(), files.end()};
}

InputFileStamp stampInputFile(const std::string& path) {
  InputFileStamp stamp;
  stamp.path = path;
  if (!isRegularFile(path)) return stamp;
  std::ifstream in(path, std::ios::binary);
  if (!in) return stamp;
  std::uint64_t h = kFnv1aOffset;
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), buffer.size());
    const auto n = static_cast<std::size_t>(in.gcount());
    h = fnv1a(std::string_view(buffer.data(), n), h);
    stamp.size += n;
  }
  if (in.bad()) return stamp;
  stamp.exists = true;
  stamp.contentHash = h;
  return stamp;
}

}  // namespace tessera
