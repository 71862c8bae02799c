// The scenes a bake reads (docs/baking.md): the scene with the baked shape as its low-poly
// surface, and the high-poly source, if any, as a scene of its own.
//  - A subdivided shape (a .obj control mesh with "subdivision" / "displacement") bakes its
//    control mesh, loaded as triangles like any mesh file; its subdivided and displaced surface
//    is the high-poly source.
//  - `from` >= 0 names another shape as the high-poly source; it is taken out of the scene the
//    ambient-occlusion rays see (the low-poly stands in for it).
//
// Thread-safety: none needed (builds new scenes). Allocation: the scene is built once, twice
// for a subdivided shape (low-poly and high-poly builds).
// Degenerate input: an unknown or ambiguous shape name, a built-in subdivision shape (no
// control mesh file), `from` equal to the shape: InputError naming it.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <string>

#include "tessera/renderer/scene/scene.h"
#include "tessera/texturing/texture.h"

namespace tessera::bake {

struct BakeScenes {
  Scene scene;                      // what the bake and its AO rays see
  int shape = -1;                   // the baked (low-poly) shape in `scene`
  glm::mat4 objectToWorld{1.0f};    // its transform
  std::unique_ptr<Scene> highPoly;  // its shape 0 is the high-poly source; null: none
};

// The shape `name` names in desc: its index ("2"), its JSON path ("shapes[2]"), or — when only
// one shape has it — its mesh file's name without extension ("mossy-block") or its built-in
// type ("quad"). `option` names the flag in messages.
int findShape(const SceneDesc& desc, const std::string& name, const std::string& option);

BakeScenes buildBakeScenes(const SceneDesc& desc, int shape, int from,
                           const tex::FilterOptions& filter);

}  // namespace tessera::bake
