// Builds the renderable Scene from a SceneDesc: loads and tessellates shapes, loads or
// rasterises textures (scene_textures.cpp), resolves names, and maps emissive triangles to
// area-light indices.
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include <oneapi/tbb/task_arena.h>

#include "tessera/core/error.h"
#include "tessera/geometry/control_mesh.h"
#include "tessera/geometry/gltf_loader.h"
#include "tessera/geometry/mesh_curvature.h"
#include "tessera/geometry/mesh_merge.h"
#include "tessera/geometry/mesh_transform.h"
#include "tessera/geometry/mesh_validate.h"
#include "tessera/geometry/obj_loader.h"
#include "tessera/geometry/shapes.h"
#include "tessera/geometry/subdivision.h"
#include "tessera/materials/bsdf.h"
#include "tessera/renderer/render/memory_estimate.h"
#include "tessera/renderer/scene/gltf_scene_import.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/kind_table.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_limits.h"

#include "material_import.h"
#include "parallax_heights.h"
#include "scene_textures.h"

namespace tessera {

namespace {

// Whether a file exists; an unusable name (ENAMETOOLONG, ...) is a file that does not, where
// the throwing std::filesystem::exists would end the program with an internal error.
bool fileExists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

// Reverses triangle winding and shading normals; tangents keep their bitangent (image up) on
// the surface, so their sign, relative to the normal, flips.
void flipOrientation(TriangleMesh& m) {
  for (auto& t : m.triangles) std::swap(t.y, t.z);
  for (auto& n : m.normals) n = -n;
  for (auto& t : m.tangents) t.w = -t.w;
}

class Builder {
 public:
  Builder(const SceneDesc& desc, const tex::FilterOptions& defaultFilter)
      : desc_(desc), defaultFilter_(defaultFilter) {}

  Scene build() {
    textureMemory_.film = filmBytes(desc_.camera.width, desc_.camera.height);
    scene_.fileName = desc_.fileName;
    scene_.camera = desc_.camera;
    scene_.render = desc_.render;
    scene_.output = desc_.output;
    scene_.textureCache = scene_detail::createTextureCache(desc_, textureMemory_);
    prefetchDeclaredImages();
    for (const auto& t : desc_.textures) addTexture(t);
    for (const auto& m : desc_.materials) addMaterial(m);
    for (const auto& s : desc_.shapes) addShape(s);
    for (const auto& l : desc_.lights) addLight(l);
    computeBounds();
    frameSceneCamera(scene_);
    if (const std::string problem = cameraProblem(scene_.camera); !problem.empty())
      fail("camera", "the camera cannot be rendered: " + problem);
    attachDecals(scene_, desc_);
    assignEmitters(scene_);
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw InputError(desc_.fileName + ": " + pathForMessage(path) + ": " + message);
  }

  tex::FilterOptions filterFor(const std::string& name) const {
    tex::FilterOptions f = defaultFilter_;
    if (!name.empty()) tex::parseFilterMode(name, f.mode);
    return f;
  }

  // Where this scene's images are accounted (their budget, load time and error messages).
  scene_detail::ImageLoadContext images() {
    return {desc_.fileName, textureMemory_, scene_.textureLoadSeconds, &prefetch_,
            scene_.textureCache.get()};
  }

  // Threads for decoding images ahead (the render's: `render.threads`, 0 = every core).
  int imageThreads() const {
    return desc_.render.threads > 0 ? desc_.render.threads
                                    : static_cast<int>(tbb::this_task_arena::max_concurrency());
  }

  // The declared image textures, decoded several at a time before addTexture() takes them in
  // file order.
  void prefetchDeclaredImages() {
    std::vector<scene_detail::ImageRequest> requests;
    for (const auto& t : desc_.textures) {
      scene_detail::ImageRequest r;
      if (scene_detail::declaredImageRequest(t, scene_.textureCache.get(), r))
        requests.push_back(std::move(r));
    }
    prefetch_.decode(requests, textureMemory_.budget(), imageThreads(), scene_.textureLoadSeconds);
  }

  int addTexture(const TextureDecl& t) {
    SceneTexture st = scene_detail::loadDeclaredTexture(t, filterFor(t.filter), images());
    textureIndex_[t.name] = static_cast<int>(scene_.textures.size());
    scene_.textures.push_back(std::move(st));
    return textureIndex_[t.name];
  }

  void resolve(TextureRef& ref) const {
    if (ref.present()) ref.index = textureIndex_.at(ref.name);
  }

  void addMaterial(const Material& declared) {
    Material m = declared;  // a deep copy, masks' multiply chains too: its own texture indices
    forEachTexture(m, [&](TextureRef& r) { resolve(r); });
    parallaxHeights_.resolve(scene_, m, desc_.fileName);
    materialIndex_[m.name] = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(std::move(m));
  }

  // The importer of mesh files' materials, sharing this builder's texture table.
  scene_detail::MaterialImporter& importer() {
    if (!importer_) {
      tex::FilterOptions filter = filterFor("");
      tex::prepareFilter(filter);
      importer_.emplace(
          scene_detail::TextureRegistry{scene_, textureIndex_, textureMemory_,
                                        [this](const TextureDecl& t) { return addTexture(t); },
                                        filter, prefetch_, imageThreads()},
          desc_.fileName);
    }
    return *importer_;
  }

  int defaultMaterial() {
    if (defaultMaterial_ < 0) {
      defaultMaterial_ = static_cast<int>(scene_.materials.size());
      scene_.materials.push_back(scene_detail::diffuseMaterial("(default)", glm::vec3(0.8f)));
    }
    return defaultMaterial_;
  }

  TriangleMesh loadMeshFile(const ShapeDecl& s, const std::string& file) const {
    if (!fileExists(file)) fail(s.jsonPath + ".file", "file not found: " + excerptForMessage(file));
    const std::string ext = std::filesystem::path(file).extension().string();
    if (ext == ".obj" || ext == ".OBJ") {
      // A missing MTL library is an error only when the file's materials are rendered.
      return loadObj(file, nullptr,
                     s.material.empty() ? ObjMaterialUse::FromFile : ObjMaterialUse::Overridden);
    }
    if (ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB") return loadGltf(file);
    fail(s.jsonPath + ".file",
         "unsupported mesh format '" + excerptForMessage(ext) + "' (expected .obj, .gltf or .glb)");
  }

  // The triangles of a shape that is not subdivided, in object space.
  TriangleMesh meshOf(const ShapeDecl& s) const {
    try {
      return std::visit(
          Overloaded{[&](const MeshFile& m) { return loadMeshFile(s, m.file); },
                     [](const QuadShape&) { return makeQuad(); },
                     [](const BoxShape&) { return makeBox(); },
                     [](const SphereShape& k) { return makeSphere(k.segments, k.rings); },
                     [](const DiskShape& k) { return makeDisk(k.segments); },
                     [](const BuiltinControlMesh&) -> TriangleMesh {
                       throw std::logic_error("built-in subdivision shapes are always subdivided");
                     }},
          s.source);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind(desc_.fileName + ": ", 0) == 0) throw;
      fail(s.jsonPath + ".file", what);
    }
  }

  // Subdivision surfaces: control mesh -> OpenSubdiv tessellation (+ displacement), already in
  // world space and validated by tessellate().
  TriangleMesh tessellateShape(const ShapeDecl& s) const {
    std::vector<DisplacementLayer> layers;
    for (std::size_t i = 0; i < s.displacement.size(); ++i) {
      const DisplacementDecl& d = s.displacement[i];
      const auto it = textureIndex_.find(d.texture);
      const std::string key = s.jsonPath + ".displacement[" + std::to_string(i) + "].texture";
      if (it == textureIndex_.end()) {
        std::vector<std::string> names;
        for (const auto& [name, index] : textureIndex_) names.push_back(name);
        const std::string sug = closestMatch(d.texture, names);
        fail(key, "unknown texture '" + excerptForMessage(d.texture) + "'" +
                      (sug.empty() ? "" : " (did you mean '" + excerptForMessage(sug) + "'?)"));
      }
      const SceneTexture& t = scene_.textures[it->second];
      layers.push_back(DisplacementLayer{t.image, d.channel, d.scale, d.midlevel, t.filter});
    }
    try {
      const ControlMesh control = controlMeshOf(s);
      const CameraProjection camera{desc_.camera.position, desc_.camera.fovYDegrees,
                                    desc_.camera.height};
      return tessellate(control, s.transform, s.subdivision, layers, &camera, s.jsonPath);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind(desc_.fileName + ": ", 0) == 0) throw;
      throw InputError(desc_.fileName + ": " + what);
    }
  }

  // The subdivision control mesh of a subdivided shape.
  ControlMesh controlMeshOf(const ShapeDecl& s) const {
    return std::visit(
        Overloaded{[](const SubdivCube&) { return makeControlCube(); },
                   [](const SubdivSphere& k) { return makeControlCubeSphere(k.controlResolution); },
                   [](const SubdivPlane& k) { return makeControlPlane(k.controlResolution); },
                   [&](const MeshFile& m) {
                     if (!fileExists(m.file))
                       fail(s.jsonPath + ".file", "file not found: " + excerptForMessage(m.file));
                     const std::string ext = std::filesystem::path(m.file).extension().string();
                     if (ext != ".obj" && ext != ".OBJ")
                       fail(s.jsonPath + ".file", "subdivision needs an .obj control mesh");
                     return loadControlMeshObj(m.file);
                   },
                   [](const BuiltinMesh&) -> ControlMesh {
                     throw std::logic_error("only mesh and subdiv-* shapes are subdivided");
                   }},
        s.source);
  }

  // What mesh validation messages call the shape: its file, or its built-in type.
  static std::string meshLabel(const ShapeDecl& s) {
    if (const auto* m = std::get_if<MeshFile>(&s.source)) return m->file;
    return std::string(typeName(s.source));
  }

  void addShape(const ShapeDecl& s) {
    const auto* file = std::get_if<MeshFile>(&s.source);
    if (!s.subdivided && file && isGltfFile(file->file)) {
      InstancedGltf gltf = loadGltfFile(s, file->file);
      if (!gltf.prototypes.empty()) return addInstancedGltf(s, std::move(gltf));
      // No mesh is shared: exactly what loadGltf gives, placed like any mesh file.
      TriangleMesh mesh = std::move(gltf.flat);
      mesh.importedMaterials = std::move(gltf.materials);
      return addMeshShape(s, std::move(mesh));
    }
    addMeshShape(s, s.subdivided ? tessellateShape(s) : meshOf(s));
  }

  static bool isGltfFile(const std::string& file) {
    const std::string ext = std::filesystem::path(file).extension().string();
    return ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
  }

  InstancedGltf loadGltfFile(const ShapeDecl& s, const std::string& file) const {
    if (!fileExists(file)) fail(s.jsonPath + ".file", "file not found: " + excerptForMessage(file));
    try {
      return loadGltfInstanced(file);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind(desc_.fileName + ": ", 0) == 0) throw;
      fail(s.jsonPath + ".file", what);
    }
  }

  // A shape from a mesh in the shape's object space (world space when subdivided).
  void addMeshShape(const ShapeDecl& s, TriangleMesh mesh) {
    Shape shape = placedShape(s, std::move(mesh), s.subdivided ? nullptr : &s.transform);
    resolveMaterials(s, shape, importMaterials(s, shape.mesh.importedMaterials));
    addCurvatureIfNeeded(shape);
    scene_.shapes.push_back(std::move(shape));
  }

  // Per-vertex curvature, for shapes with a material that reads it.
  void addCurvatureIfNeeded(Shape& shape) const {
    bool needsCurvature = false;
    for (int m : shape.triangleMaterial)
      needsCurvature = needsCurvature || scene_.materials[m].usesCurvature;
    if (needsCurvature) shape.curvature = meanCurvature(shape.mesh);
  }

  // A glTF file whose shared meshes stay single: its flat part as one shape, then one instanced
  // shape per prototype, placed by the shape's transform after the node's. A prototype with an
  // emissive material (area lights are world-space triangles), one needing curvature (it is
  // not invariant under scaling) or a masked / blended one (the alpha hit filter works on
  // top-level geometries) gets world-space copies instead, one shape of them.
  void addInstancedGltf(const ShapeDecl& s, InstancedGltf gltf) {
    const std::vector<int> imported = importMaterials(s, gltf.materials);
    // Every part refers to the file's materials (validateMesh checks the indices).
    gltf.flat.importedMaterials = gltf.materials;
    for (TriangleMesh& prototype : gltf.prototypes) prototype.importedMaterials = gltf.materials;
    if (!gltf.flat.triangles.empty()) {
      Shape flat = placedShape(s, std::move(gltf.flat), &s.transform);
      resolveMaterials(s, flat, imported);
      addCurvatureIfNeeded(flat);
      scene_.shapes.push_back(std::move(flat));
    }
    for (std::size_t p = 0; p < gltf.prototypes.size(); ++p) {
      Shape shape = placedShape(s, std::move(gltf.prototypes[p]), nullptr);
      resolveMaterials(s, shape, imported);
      bool copies = false;
      for (int m : shape.triangleMaterial) {
        const Material& material = scene_.materials[m];
        copies = copies || material.isEmissive() || material.usesCurvature ||
                 material.alpha.mode != AlphaMode::Opaque;
      }
      std::vector<glm::mat4> placements;
      for (const GltfInstance& i : gltf.instances) {
        if (i.prototype != p) continue;
        placements.push_back(s.transform * i.objectToWorld);
        if (!isUsableTransform(placements.back()))
          fail(s.jsonPath, "transform times a node's transform is singular or not finite");
      }
      if (!copies) {
        for (const glm::mat4& m : placements) shape.instances.emplace_back(m);
        scene_.shapes.push_back(std::move(shape));
        continue;
      }
      Shape world;
      world.jsonPath = s.jsonPath;
      world.worldToObject = glm::inverse(s.transform);
      for (const glm::mat4& m : placements) {
        TriangleMesh copy = shape.mesh;
        transformMesh(copy, m);
        appendMesh(world.mesh, copy);
        world.triangleMaterial.insert(world.triangleMaterial.end(), shape.triangleMaterial.begin(),
                                      shape.triangleMaterial.end());
      }
      world.mesh.positions.reserve(world.mesh.positions.size() + 1);  // Embree's padding
      addCurvatureIfNeeded(world);
      scene_.shapes.push_back(std::move(world));
    }
  }

  // A shape of `mesh` transformed by `toWorld` (null: left as it is), validated and oriented.
  Shape placedShape(const ShapeDecl& s, TriangleMesh mesh, const glm::mat4* toWorld) const {
    Shape shape;
    shape.jsonPath = s.jsonPath;
    shape.mesh = std::move(mesh);
    shape.worldToObject = glm::inverse(s.transform);
    try {
      if (toWorld) transformMesh(shape.mesh, *toWorld);
      validateMesh(shape.mesh, meshLabel(s));
    } catch (const InputError& e) {
      fail(s.jsonPath, e.what());
    }
    removeDegenerateTriangles(shape.mesh);
    if (s.flipNormals) flipOrientation(shape.mesh);
    shape.mesh.positions.reserve(shape.mesh.positions.size() + 1);  // Embree's padding
    return shape;
  }

  // Scene material indices of a mesh file's materials (none when the shape names its own).
  std::vector<int> importMaterials(const ShapeDecl& s, const std::vector<ImportedMaterial>& in) {
    std::vector<int> imported;
    if (!s.material.empty()) return imported;
    imported = overriddenMaterials(s, in);
    std::vector<const ImportedMaterial*> toImport;
    for (std::size_t k = 0; k < imported.size(); ++k)
      if (imported[k] < 0) toImport.push_back(&in[k]);
    importer().prefetchImages(toImport, s.jsonPath);
    for (std::size_t k = 0; k < imported.size(); ++k) {
      if (imported[k] < 0) imported[k] = importer().importMaterial(in[k], s.jsonPath);
    }
    return imported;
  }

  void resolveMaterials(const ShapeDecl& s, Shape& shape, const std::vector<int>& imported) {
    const std::size_t n = shape.mesh.triangles.size();
    if (!s.material.empty()) {
      const int material = materialIndex_.at(s.material);
      shape.triangleMaterial.assign(n, material);
      // Masks of the scene material may read the mesh file's own occlusion maps.
      if (scene_.materials[material].usesFileOcclusion) {
        for (const auto& im : shape.mesh.importedMaterials)
          shape.fileOcclusion.push_back(importer().importOcclusion(im, s.jsonPath));
      }
      return;
    }
    shape.triangleMaterial.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const int local =
          i < shape.mesh.triangleMaterial.size() ? shape.mesh.triangleMaterial[i] : -1;
      shape.triangleMaterial[i] = local >= 0 && local < static_cast<int>(imported.size())
                                      ? imported[local]
                                      : defaultMaterial();
    }
  }

  // Per mesh-file material: the scene material "materials" puts in its place, or -1. Every
  // name it replaces must be one of the file's.
  std::vector<int> overriddenMaterials(const ShapeDecl& s,
                                       const std::vector<ImportedMaterial>& materials) const {
    std::vector<int> result(materials.size(), -1);
    for (const auto& [fileName, sceneName] : s.materialOverrides) {
      std::vector<std::string> names;
      bool found = false;
      for (std::size_t k = 0; k < result.size(); ++k) {
        names.push_back(materials[k].name);
        if (names.back() != fileName) continue;
        result[k] = materialIndex_.at(sceneName);
        found = true;
      }
      if (found) continue;
      std::string message = "the mesh file has no material '" + excerptForMessage(fileName) + "'";
      const std::string sug = closestMatch(fileName, names);
      if (!sug.empty()) message += " (did you mean '" + excerptForMessage(sug) + "'?)";
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      message += names.empty() ? "; it has none" : "; its materials: " + list;
      fail(s.jsonPath + ".materials." + fileName, message);
    }
    return result;
  }

  void addLight(const LightDecl& l) {
    const auto* environment = std::get_if<EnvironmentLightDesc>(&l.kind);
    if (environment && !environment->file.empty())
      scene_.environmentMap =
          scene_detail::loadEnvironmentMap(environment->file, l.jsonPath, images());
    scene_.lights.push_back(l);
  }

  void computeBounds() {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& s : scene_.shapes) {
      if (s.instances.empty()) {
        for (const auto& p : s.mesh.positions) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
      }
      // Every instance's vertices, placed as a world-space copy would hold them.
      for (const MeshPlacement& place : s.instances) {
        for (const auto& p : s.mesh.positions) {
          const glm::vec3 w = place.point(p);
          lo = glm::min(lo, w);
          hi = glm::max(hi, w);
        }
      }
    }
    // Lights with a position widen the bounds (the scene radius scales distant lights' power).
    const auto include = [&](const glm::vec3& p) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    };
    for (const auto& l : scene_.lights) {
      std::visit(
          [&](const auto& k) {
            if (const glm::vec3* p = k.location()) include(*p);
          },
          l.kind);
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    scene_.boundsMin = lo;
    scene_.boundsMax = hi;
  }

  const SceneDesc& desc_;
  tex::FilterOptions defaultFilter_;
  Scene scene_;
  std::map<std::string, int> textureIndex_;
  scene_detail::TextureMemory textureMemory_;  // the images' share of the memory limit
  scene_detail::ImagePrefetch prefetch_;
  std::map<std::string, int> materialIndex_;
  scene_detail::ParallaxHeights parallaxHeights_;
  int defaultMaterial_ = -1;
  std::optional<scene_detail::MaterialImporter> importer_;
};

}  // namespace

Scene buildScene(const SceneDesc& desc, const tex::FilterOptions& defaultFilter) {
  if (hasGltfSceneParts(desc)) {
    SceneDesc resolved = desc;
    resolveGltfSceneParts(resolved);
    return Builder(resolved, defaultFilter).build();
  }
  return Builder(desc, defaultFilter).build();
}

}  // namespace tessera
