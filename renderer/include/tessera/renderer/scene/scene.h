// The renderable scene: world-space meshes (or instanced ones), resolved materials, loaded
// textures and lights.
// Built from a SceneDesc by buildScene(); immutable while rendering.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/geometry/mesh.h"
#include "tessera/geometry/mesh_transform.h"
#include "tessera/renderer/scene/material.h"
#include "tessera/renderer/scene/scene_desc.h"
#include "tessera/texturing/map_codec.h"
#include "tessera/texturing/texture.h"
#include "tessera/texturing/texture_cache.h"

namespace tessera {

struct SceneTexture {
  std::string name;
  std::string source;  // the image file, "<mesh file>#<image name>" if embedded, or "checker"
  std::shared_ptr<const tex::Texture> image;
  tex::FilterOptions filter;
  // The codec of an encoded file ("encoding"): `image` is what tex::loadEncodedTexture gives
  // (normal-xy: X, Y in two channels, Z reconstructed in shading after filtering).
  std::optional<tex::MapCodec> encoding;
};

// One shape in world space, or one prototype mesh placed several times (instances: stored
// once, one Embree instance each). triangleMaterial holds a scene material index per triangle.
//   instances  empty: `mesh` is in world space. Otherwise `mesh` is in object space and each
//              placement puts one copy of it in the world; such a shape is never emissive and
//              has no curvature (the builder gives those meshes world-space copies instead).
struct Shape {
  std::string jsonPath;
  TriangleMesh mesh;
  std::vector<int> triangleMaterial;
  int emitterOffset = -1;            // first Scene::emitters index of this shape, or -1
  std::vector<int> triangleEmitter;  // per triangle: Scene::emitters index or -1; empty = none
  std::vector<float> curvature;      // per vertex mean curvature (when a material needs it)
  std::vector<MeshPlacement> instances;
  // Per material of the mesh file (TriangleMesh::importedMaterials, indexed by
  // mesh.triangleMaterial): its baked occlusion map. Filled only when the shape's scene
  // material has an `ao` mask reading it (layer_mask.h, "source": "mesh").
  std::vector<OcclusionInput> fileOcclusion;
  // World to the shape's object space (the inverse of its "transform"; instances and
  // subdivided shapes too): what object-space texture mappings read (render/mapped_lookup.h).
  glm::mat4 worldToObject{1.0f};
};

// One emissive triangle of positive area: an area light, in world space.
struct AreaEmitter {
  int shape = -1, triangle = -1;
  glm::vec3 p0{0.0f}, e1{0.0f}, e2{0.0f};  // vertex 0 and the edges to vertices 1 and 2
  glm::vec3 normal{0.0f};                  // unit, counter-clockwise front (the emitting side)
  float area = 0.0f;
  glm::vec3 emission{0.0f};  // radiance leaving the front side
};

struct Scene {
  std::string fileName;
  CameraDesc camera;
  RenderSettings render;
  OutputSettings output;
  std::vector<SceneTexture> textures;
  std::vector<Material> materials;
  std::vector<Shape> shapes;
  std::vector<LightDecl> lights;      // declared lights (light_types.h), in file order
  std::vector<AreaEmitter> emitters;  // emissive triangles, shape by shape, triangle order
  std::vector<Decal> decals;          // resolved; Material::decals index them
  std::shared_ptr<const tex::Texture> environmentMap;  // for the environment light, if any
  // The tile cache of the streamed textures (render.textureCacheBytes > 0), else null.
  std::shared_ptr<tex::TextureCache> textureCache;
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
  // Wall-clock seconds buildScene spent loading textures (decoding or rasterising, colour
  // conversion, MIP pyramid): the scene's textures, mesh files' embedded and external images,
  // the environment map.
  double textureLoadSeconds = 0.0;
};

// Triangle counts of a scene: stored (each mesh once), in instances (prototype triangles times
// their placements), and as rendered (world-space shapes' plus instanced).
struct SceneTriangleCounts {
  std::size_t unique = 0, instanced = 0, rendered = 0, instances = 0;
};
SceneTriangleCounts countTriangles(const Scene& scene);

// Loads meshes and textures, resolves names and assigns the emitters. Throws InputError naming
// the key at fault. `defaultFilter` applies to textures without their own "filter".
Scene buildScene(const SceneDesc& desc, const tex::FilterOptions& defaultFilter);

// (Re)builds Scene::emitters and each shape's triangleEmitter / emitterOffset from the meshes
// and materials; buildScene() calls it, code that edits meshes afterwards calls it again.
void assignEmitters(Scene& scene);

}  // namespace tessera
