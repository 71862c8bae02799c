// Finding the baked shape and building its low-poly and high-poly scenes: bake/bake_scene.h.
#include "tessera/bake/bake_scene.h"

#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/kind_table.h"

namespace tessera::bake {

namespace {

// The names a shape answers to besides its index and JSON path.
std::string shortName(const ShapeDecl& s) {
  if (const auto* m = std::get_if<MeshFile>(&s.source))
    return std::filesystem::path(m->file).stem().string();
  return std::string(typeName(s.source));
}

// A scene holding only `shape` of `full`, with all its materials and textures.
std::unique_ptr<Scene> sceneOfShape(const Scene& full, Shape shape) {
  auto high = std::make_unique<Scene>();
  high->fileName = full.fileName;
  high->camera = full.camera;
  high->render = full.render;
  high->textures = full.textures;
  high->materials = full.materials;
  high->shapes.push_back(std::move(shape));
  high->boundsMin = full.boundsMin;
  high->boundsMax = full.boundsMax;
  return high;
}

// The index in `scene` of the one shape built from desc's shape `jsonPath` (a glTF file whose
// meshes are instanced becomes several shapes: an InputError, as that cannot be baked whole).
int builtShape(const Scene& scene, const std::string& jsonPath) {
  int found = -1;
  for (int i = 0; i < static_cast<int>(scene.shapes.size()); ++i) {
    if (scene.shapes[i].jsonPath != jsonPath) continue;
    if (found >= 0)
      throw InputError(jsonPath +
                       ": the file holds instanced meshes (several shapes); bake a "
                       "file without instancing");
    found = i;
  }
  if (found < 0) throw std::logic_error("bake: shape " + jsonPath + " was not built");
  return found;
}

}  // namespace

int findShape(const SceneDesc& desc, const std::string& name, const std::string& option) {
  const int count = static_cast<int>(desc.shapes.size());
  std::vector<int> matches;
  std::string known;
  for (int i = 0; i < count; ++i) {
    const ShapeDecl& s = desc.shapes[i];
    if (name == std::to_string(i) || name == s.jsonPath) return i;
    if (name == shortName(s)) matches.push_back(i);
    known += (known.empty() ? "" : ", ") + s.jsonPath + " (" + shortName(s) + ")";
  }
  if (matches.size() == 1) return matches[0];
  if (matches.size() > 1) {
    std::string list;
    for (int i : matches) list += (list.empty() ? "" : ", ") + desc.shapes[i].jsonPath;
    throw InputError(option + ": '" + excerptForMessage(name) + "' is ambiguous: " + list +
                     " (name one by index or JSON path)");
  }
  throw InputError(option + ": unknown shape '" + excerptForMessage(name) + "' (the scene has " +
                   (known.empty() ? std::string("no shapes") : excerptForMessage(known)) + ")");
}

BakeScenes buildBakeScenes(const SceneDesc& desc, int shape, int from,
                           const tex::FilterOptions& filter) {
  const ShapeDecl& decl = desc.shapes.at(shape);
  BakeScenes out;
  out.objectToWorld = decl.transform;
  if (from == shape) throw InputError("--from: the high-poly source must be another shape");
  if (decl.subdivided && from < 0) {
    if (!std::holds_alternative<MeshFile>(decl.source))
      throw InputError(desc.fileName + ": " + decl.jsonPath + ": a built-in subdivision shape (" +
                       std::string(typeName(decl.source)) +
                       ") has no control-mesh file to bake into; use a mesh file");
    Scene high = buildScene(desc, filter);
    const int built = builtShape(high, decl.jsonPath);
    out.highPoly = sceneOfShape(high, std::move(high.shapes[built]));
    SceneDesc low = desc;
    low.shapes[shape].subdivided = false;
    low.shapes[shape].displacement.clear();
    out.scene = buildScene(low, filter);
    out.shape = builtShape(out.scene, decl.jsonPath);
    return out;
  }
  out.scene = buildScene(desc, filter);
  if (from >= 0) {
    const int source = builtShape(out.scene, desc.shapes.at(from).jsonPath);
    out.highPoly = sceneOfShape(out.scene, out.scene.shapes[source]);
    out.scene.shapes.erase(out.scene.shapes.begin() + source);
    assignEmitters(out.scene);
  }
  out.shape = builtShape(out.scene, decl.jsonPath);
  return out;
}

}  // namespace tessera::bake
