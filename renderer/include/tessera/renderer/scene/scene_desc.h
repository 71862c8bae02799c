// The scene as described by the JSON file (format v1, docs/scene-format.md): plain data, with
// file paths already resolved against the scene's directory. Building it into something
// renderable happens in scene_builder.
#pragma once

#include <glm/glm.hpp>

#include <limits>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tessera/geometry/subdivision.h"
#include "tessera/renderer/render/pixel_rect.h"
#include "tessera/renderer/render/sampler_kind.h"
#include "tessera/renderer/scene/decal.h"
#include "tessera/renderer/scene/light_types.h"
#include "tessera/renderer/scene/material.h"
#include "tessera/renderer/scene/shape_types.h"
#include "tessera/renderer/scene/texture_types.h"
#include "tessera/texturing/texture.h"

namespace tessera {

struct CameraDesc {
  glm::vec3 position{0.0f, 1.0f, 5.0f};
  glm::vec3 lookAt{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 40.0f;
  int width = 640, height = 480;
  float aperture = 0.0f;       // lens radius in scene units; 0 = pinhole
  float focusDistance = 0.0f;  // 0 = distance to look_at
  // Lens shift (Blender's convention): the image window moves by shift x the image's larger
  // side, parallel to the image plane, without turning the camera (x right, y up).
  glm::vec2 shift{0.0f};
  // Clipping planes perpendicular to the view axis at these distances from the eye: nothing
  // nearer than clipNear is seen, camera rays end at clipFar (beyond it: the environment).
  float clipNear = 0.0f;
  float clipFar = std::numeric_limits<float>::infinity();
  // A camera of a glTF file instead of position / look_at / up / fov_y ("gltf", "camera";
  // docs/scene-format.md): resolveGltfSceneParts (gltf_scene_import.h) fills the fields above
  // from it before the build. By name (the camera's or its node's) or by index into the file's
  // `cameras`; neither = the file's first camera.
  std::string gltfFile;      // resolved path; empty = the fields above place the camera
  std::string gltfCamera;    // name; empty = by index
  int gltfCameraIndex = -1;  // index into `cameras`; -1 = by name (or the first camera)
  // The builder points the camera at the scene's bounds from a 3/4 view (a glTF file rendered
  // directly, without a camera of its own); position, look_at and up are then ignored.
  bool frameScene = false;
};

struct RenderSettings {
  int spp = 16;
  int maxDepth = 8;  // maximum number of bounces (scattering events) along a path
  uint64_t seed = 0;
  int threads = 0;      // 0 = all cores
  bool shadows = true;  // false: look-development mode (shadow rays never blocked)
  // "bend_normals": shading normals whose mirror reflection of the view would point below the
  // surface are bent back towards it (mat::bendTowardsValidReflection); false: used as they are.
  bool bendNormals = true;
  // "bump_shadowing": the diffuse lobe of a shading normal moved away from the smooth normal (by
  // a normal, bump or parallax map, or the bend) gets Chiang et al. 2019's shadowing term
  // (mat::bumpShadowing); false: no term. Both are on in Blender Cycles too.
  bool bumpShadowing = true;
  SamplerKind sampler = kDefaultSamplerKind;  // "sampler" (render/sampler_kind.h)
  // "texture_cache_mb" / --texture-cache: the tile cache's size in bytes; with it, textures
  // from tiled, MIP-mapped files are streamed through the cache (tex::TextureCache) instead of
  // being loaded whole. 0: every texture is loaded.
  std::uint64_t textureCacheBytes = 0;
  // "region" / --region: only these pixels of the frame are rendered (each exactly as in a
  // render of the whole frame); none = the whole frame. Inside the frame (checked by the parser
  // and again once --resolution has been applied: checkRegionInFrame).
  std::optional<PixelRect> region;
};

struct OutputSettings {
  std::string path;  // .exr (or .png); empty = decided by the CLI
  std::vector<std::string> aovs{"beauty"};
  bool half = false;
};

struct TextureDecl {
  std::string name;
  TextureSource source;   // image file or procedural (texture_types.h)
  std::string jsonPath;   // e.g. "textures.wood" (for error messages)
  tex::TextureDesc desc;  // wrap modes; the colour space is the source's
  std::string filter;     // filter mode name; empty = global default
};

// One displacement layer of a subdivided shape (texture by name; resolved by the builder).
struct DisplacementDecl {
  std::string texture;
  int channel = 0;
  float scale = 1.0f;
  float midlevel = 0.5f;
};

struct ShapeDecl {
  ShapeSource source;    // mesh file or built-in (shape_types.h)
  std::string jsonPath;  // e.g. "shapes[2]"
  std::string name;      // "name": optional, what decals' "targets" refer to
  std::string material;  // empty = the mesh file's materials, or the default grey
  glm::mat4 transform{1.0f};
  bool flipNormals = false;  // reverse winding and normals (e.g. to light a room from inside)
  bool subdivided = false;   // tessellated with OpenSubdiv (geometry/subdivision.h)
  SubdivisionDesc subdivision;
  std::vector<DisplacementDecl> displacement;
  // "materials": the mesh file's material name -> scene material name, replacing those of its
  // materials (the others are imported as usual). Checked against the file when it is loaded.
  std::vector<std::pair<std::string, std::string>> materialOverrides;
  // "import_lights": the glTF file's KHR_lights_punctual lights join the scene's lights, placed
  // by their nodes and this shape's transform (resolveGltfSceneParts).
  bool importLights = false;
};

struct LightDecl {
  LightKind kind;  // point, spot, directional or environment (light_types.h)
  std::string jsonPath;
};

// The pixels a render covers: render.region, else the whole camera.resolution frame.
inline PixelRect renderedRect(const CameraDesc& camera, const RenderSettings& render) {
  return render.region ? *render.region : PixelRect::frame(camera.width, camera.height);
}

struct SceneDesc {
  std::string fileName;  // for messages
  std::string baseDir;
  CameraDesc camera;
  RenderSettings render;
  OutputSettings output;
  std::vector<TextureDecl> textures;
  std::vector<Material> materials;  // texture names not yet resolved
  std::vector<ShapeDecl> shapes;
  std::vector<LightDecl> lights;
  std::vector<Decal> decals;  // texture names not yet resolved (scene/decal.h)
};

}  // namespace tessera
