// The rasterized first hits of `tessera preview`: every triangle of a built Scene (world-space
// shapes and instance placements, the tessellated and displaced meshes as the renderer holds
// them) projected with the scene's camera and drawn by one of tessera::raster's traversals
// into a depth-tested buffer of per-pixel hits: the triangle and its perspective-correct
// barycentrics with their analytic screen-space derivatives.
//
// Thread-safety: rasterizeScene reads the Scene only. Allocation: the buffer (about 48 bytes a
// pixel). Degenerate input: triangles behind the near plane or of zero area are not drawn.
#pragma once

#include <glm/glm.hpp>

#include <string_view>
#include <vector>

#include "tessera/cli/preview_command.h"
#include "tessera/raster/framebuffer.h"
#include "tessera/raster/raster_types.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

// "scanline" / "constant-depth"; false for any other name.
bool parsePreviewTraversal(std::string_view name, PreviewTraversal& out);

// The pinhole camera of CameraDesc (render/camera.h's arithmetic: same window, lens shift,
// resolution), as a view basis and a raster::Projection. A thin lens is drawn as a pinhole.
struct PreviewView {
  glm::dvec3 eye{0.0}, right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, 1};
  raster::Projection projection;
  raster::Viewport viewport;
  double zNear = 1e-3, zFar = 1e30;
  glm::dvec3 toView(const glm::vec3& p) const {
    const glm::dvec3 d = glm::dvec3(p) - eye;
    return {glm::dot(d, right), glm::dot(d, up), glm::dot(d, forward)};
  }
};
// zNear: the camera's clipNear, or 1e-5 of the scene's diagonal when it has none.
PreviewView previewView(const Scene& scene);

struct PixelHit {
  int shape = -1, triangle = -1, instance = -1;
  float b1 = 0, b2 = 0;            // barycentrics of the mesh's corners 1 and 2
  glm::vec2 db1{0.0f}, db2{0.0f};  // their derivatives d/dx, d/dy per pixel
  float depth = 0;                 // view depth w
};

struct PreviewGBuffer {
  raster::Framebuffer depth;
  std::vector<PixelHit> hits;  // per pixel; shape < 0: nothing drawn
  raster::OpCounters counters;
  std::size_t triangles = 0;  // submitted (instances counted per placement)
  explicit PreviewGBuffer(const raster::Viewport& vp)
      : depth(vp.width, vp.height), hits(static_cast<std::size_t>(vp.width) * vp.height) {}
};

PreviewGBuffer rasterizeScene(const Scene& scene, const PreviewView& view,
                              PreviewTraversal traversal);

}  // namespace tessera
