// What a scene takes from glTF files besides their triangles and materials: a camera
// ("camera": {"gltf": ...}), KHR_lights_punctual lights (a mesh shape's "import_lights"), and
// the scene `tessera render model.glb` renders around a file given on its own
// (docs/scene-format.md, docs/gltf.md).
#pragma once

#include <string>

#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

struct Scene;

// Lumens per watt at 555 nm: KHR_lights_punctual's photometric units (candela, lux) to
// Tessera's radiometric ones (W/sr, W/m^2), as Blender's glTF importer converts them.
inline constexpr float kLumensPerWatt = 683.0f;

// True if `path` ends in .gltf or .glb (any case).
bool isGltfPath(const std::string& path);

// True if `desc` still names a glTF camera or lights to import (resolveGltfSceneParts has work).
bool hasGltfSceneParts(const SceneDesc& desc);

// Replaces the glTF references by what they name: the camera of `camera.gltfFile` (its node's
// position and orientation, yfov as fov_y; the scene keeps its resolution, so yfov stays the
// vertical field of view) and the lights of every shape with `importLights` (placed by their
// nodes and the shape's transform; intensities divided by kLumensPerWatt; `range` ignored with a
// warning). An orthographic camera warns and renders as a perspective one of the default
// fov_y at its node. Without any camera in the file, `frameScene` (if set) is kept for the
// builder, else it is an error. Throws InputError naming the scene key and the glTF file.
void resolveGltfSceneParts(SceneDesc& desc);

// `--camera NAME|INDEX`: selects a camera of the scene's glTF camera file, else of its first
// glTF mesh shape (digits = an index into the file's `cameras`, anything else a name). Throws
// InputError if the scene has no glTF file to take a camera from.
void selectGltfCamera(SceneDesc& desc, const std::string& selector);

// The scene `tessera render model.glb` renders: the file as one mesh shape with its own
// materials; its camera (`cameraSelector`, else its first camera; else one framing the model
// from a 3/4 view; at 480 pixels high, as wide as the camera's aspectRatio says, else 640);
// its own lights, else a uniform sky and a sun; 64 samples per pixel (as the built-in default
// scene). Resolved: the result names no glTF camera or lights any more.
SceneDesc gltfViewerScene(const std::string& path, const std::string& cameraSelector = "");

// For a scene whose camera has `frameScene`: points it at the bounding sphere of the shapes
// from above front right, far enough that the sphere fits in the field of view (both axes).
void frameSceneCamera(Scene& scene);

}  // namespace tessera
