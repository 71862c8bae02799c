// The rasterized first hits of `tessera preview` (preview_gbuffer.h).
#include "preview_gbuffer.h"

#include <algorithm>
#include <cmath>

#include "tessera/raster/constant_depth.h"
#include "tessera/raster/scanline.h"
#include "tessera/raster/triangle_setup.h"
#include "tessera/renderer/render/hit_triangle.h"

namespace tessera {

bool parsePreviewTraversal(std::string_view name, PreviewTraversal& out) {
  if (name == "scanline") {
    out = PreviewTraversal::Scanline;
  } else if (name == "constant-depth") {
    out = PreviewTraversal::ConstantDepth;
  } else {
    return false;
  }
  return true;
}

PreviewView previewView(const Scene& scene) {
  const CameraDesc& d = scene.camera;
  PreviewView v;
  // The basis and window of Camera's constructor (render/camera.cpp), in double.
  v.eye = glm::dvec3(d.position);
  v.forward = glm::normalize(glm::dvec3(d.lookAt) - v.eye);
  v.right = glm::normalize(glm::cross(v.forward, glm::dvec3(d.up)));
  v.up = glm::cross(v.right, v.forward);
  const double w = d.width, h = d.height;
  const double tanY = std::tan(glm::radians(static_cast<double>(d.fovYDegrees)) * 0.5);
  const double tanX = tanY * w / h;
  const glm::dvec2 shift = glm::dvec2(d.shift) * (2.0 * std::max(tanX, tanY));
  // A view point (X, Y, Z) is on the ray of raster (px, py) when X/Z = sx tanX + shift.x and
  // Y/Z = sy tanY + shift.y, with sx = 2 px / w - 1 and sy = 1 - 2 py / h.
  v.projection.fx = w / (2.0 * tanX);
  v.projection.fy = h / (2.0 * tanY);
  v.projection.cx = w / 2.0 - v.projection.fx * shift.x;
  v.projection.cy = h / 2.0 + v.projection.fy * shift.y;
  v.viewport = {d.width, d.height};
  const double diagonal = glm::length(glm::dvec3(scene.boundsMax - scene.boundsMin));
  v.zNear = d.clipNear > 0 ? d.clipNear : std::max(1e-5 * diagonal, 1e-7);
  v.zFar = std::isfinite(d.clipFar) ? d.clipFar : 1e30;
  return v;
}

namespace {

struct Drawer {
  const PreviewView& view;
  PreviewGBuffer& out;
  PreviewTraversal traversal;

  void triangle(const HitTriangle& tri, int shape, int t, int instance) {
    // Mesh corner order (the barycentrics' order), not the mirrored one of HitTriangle.
    const glm::uvec3 c = tri.mesh->triangles[t];
    std::array<raster::ViewVertex<2>, 3> v;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = tri.mesh->positions[c[k]];
      v[k].position = view.toView(tri.placement ? tri.placement->point(p) : p);
    }
    v[1].attributes = {1.0, 0.0};
    v[2].attributes = {0.0, 1.0};
    ++out.triangles;
    raster::clipAndSetup<2>(
        v, view.projection, view.viewport, view.zNear, out.counters,
        [&](const raster::TriangleSetup<2>& s) { draw(s, shape, t, instance); });
  }

  void draw(const raster::TriangleSetup<2>& s, int shape, int t, int instance) {
    auto fragment = [&](const raster::Fragment<2>& f) {
      if (f.w > view.zFar || !out.depth.depthTest(f.x, f.y, f.invW, shape)) return;
      PixelHit& h = out.hits[out.depth.index(f.x, f.y)];
      h.shape = shape;
      h.triangle = t;
      h.instance = instance;
      h.b1 = static_cast<float>(f.attributes[0]);
      h.b2 = static_cast<float>(f.attributes[1]);
      h.db1 = glm::vec2(raster::attributeDerivatives(s, f, 0));
      h.db2 = glm::vec2(raster::attributeDerivatives(s, f, 1));
      h.depth = static_cast<float>(f.w);
    };
    if (traversal == PreviewTraversal::Scanline) {
      raster::rasterizeScanline(s, out.counters, fragment);
    } else {
      raster::rasterizeConstantDepth(s, out.counters, fragment);
    }
  }
};

}  // namespace

PreviewGBuffer rasterizeScene(const Scene& scene, const PreviewView& view,
                              PreviewTraversal traversal) {
  PreviewGBuffer out(view.viewport);
  Drawer drawer{view, out, traversal};
  for (std::size_t si = 0; si < scene.shapes.size(); ++si) {
    const Shape& shape = scene.shapes[si];
    const int count = static_cast<int>(shape.mesh.triangles.size());
    if (shape.instances.empty()) {
      for (int t = 0; t < count; ++t)
        drawer.triangle(HitTriangle(shape.mesh, shape.mesh.triangles[t], nullptr),
                        static_cast<int>(si), t, -1);
      continue;
    }
    for (std::size_t i = 0; i < shape.instances.size(); ++i)
      for (int t = 0; t < count; ++t)
        drawer.triangle(HitTriangle(shape.mesh, shape.mesh.triangles[t], &shape.instances[i]),
                        static_cast<int>(si), t, static_cast<int>(i));
  }
  return out;
}

}  // namespace tessera
