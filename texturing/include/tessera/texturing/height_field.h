// Height fields for parallax occlusion mapping: one channel of a texture as heights in [0, 1],
// with a maximum-MIP pyramid, and ray tracing through it in texture space by three methods
// behind one call (linear search + binary refinement, relief mapping's linear + secant search,
// and the max-MIP quadtree traversal), plus the self-shadow query towards a light.
//
// Texture space: (u, v) as in texture.h (u right, v down, [0, 1] across the image) and a depth
// in [0, 1] below the top of the height field: the surface at (u, v) lies at depth
// 1 - height(u, v), so height 1 is the top (depth 0) and height 0 the floor (depth 1).
//
// The surface is piecewise constant: texel (x, y) of level 0 is a box of its height over its
// footprint [x, x + 1) x [y, y + 1) in texels (the usual "height-field as columns" of Tevs et al.
// 2008, "Maximum Mipmaps for Fast, Accurate, and Scalable Dynamic Height Field Rendering").
// All three methods read that same surface, one texel per fetch, so their hits and costs are
// comparable: the max-MIP traversal intersects it exactly (a ray entering a column below its
// top hits the column's wall, a ray passing down through its top height hits the top); the
// linear and relief searches sample it at their steps and refine between the last sample above
// and the first below, so they can step over thin features (docs/texturing.md, "Parallax").
//
// Wrap modes: Repeat and Mirror make the field periodic (a ray crosses the edge into the next
// period, mirrored for Mirror); Clamp and Black end it at the edge of [0, 1] along that axis, and
// a ray leaving there ends as HeightOutcome::SideExit.
//
// Thread-safety: a HeightField is immutable after construction; every const member and the free
// functions may be called from any number of threads at once. Allocation: only construction
// allocates (level 0 plus the pyramid as floats: about 4/3 * 4 bytes a texel); tracing,
// shadowing and sampling never allocate. Degenerate input: construction throws TextureError
// for an empty size, a channel outside [0, 4), an upsampling factor outside [1, 16], non-finite
// heights or a missing pointer; heights outside [0, 1] are clamped into it. A ray with a non-finite
// component, or one that cannot reach the surface (ddepth <= 0 and starting above it), returns
// HeightOutcome::Miss with no fetch; a ray starting inside the field (below the surface) is a hit
// at its origin.
#pragma once

#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

// The tracing method, "linear", "relief" or "maxmip" in scenes and tools.
enum class HeightTraceMethod { Linear, Relief, MaxMip };
// The method's name ("linear", "relief", "maxmip"; "unknown" outside the enum) and the reverse
// (false for an unknown name, `method` untouched).
const char* heightTraceMethodName(HeightTraceMethod method);
bool heightTraceMethodFromName(const char* name, HeightTraceMethod& method);

class HeightField {
 public:
  HeightField() = default;
  // Heights from `width` x `height` floats, row-major, with the given wrap modes.
  static HeightField fromHeights(int width, int height, const float* heights, WrapMode wrapU,
                                 WrapMode wrapV);
  // Heights from one channel (0 = red or grey, 1 green, 2 blue, 3 alpha, after texture.h's
  // expansion to linear RGBA) of the texture's level 0, with the texture's wrap modes.
  // `upsample` > 1 (at most 16, and the result within kMaxTextureSide) makes the field that many
  // times finer along each axis, each fine texel the bilinear height at its centre: the
  // piecewise-constant surface then follows the bilinear one within 1 / upsample texel.
  static HeightField fromTexture(const Texture& texture, int channel, int upsample = 1);

  int width() const { return width_; }
  int height() const { return height_; }
  WrapMode wrapU() const { return wrapU_; }
  WrapMode wrapV() const { return wrapV_; }
  // Levels 0 .. levelCount() - 1; the last is 1 x 1. Level k has ceil(W / 2^k) x ceil(H / 2^k)
  // texels; its texel (x, y) is the maximum of level 0 over texels [x 2^k, (x + 1) 2^k) x
  // [y 2^k, (y + 1) 2^k) that lie inside the image (odd sizes: the last row or column has
  // fewer children; wrapped texels never enter a cell, the traversal applies the wrap).
  int levelCount() const { return static_cast<int>(levels_.size()); }
  int levelWidth(int level) const { return levelSize(level, width_); }
  int levelHeight(int level) const { return levelSize(level, height_); }
  // One texel of a level, (x, y) inside that level (not checked).
  float texel(int level, int x, int y) const {
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return l.heights[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) +
                     static_cast<std::size_t>(x)];
  }
  // The piecewise-constant height at (u, v) with the wrap modes applied (Clamp: the edge texel,
  // Black: 0 outside [0, 1]); 0 for non-finite (u, v).
  float heightAt(float u, float v) const;
  // The gradient (dh/du, dh/dv) of the bilinearly interpolated height at (u, v), by central
  // differences one texel apart: the smooth normal a renderer shades a parallax hit with.
  void gradient(float u, float v, float& dhdu, float& dhdv) const;
  // The bilinearly interpolated height at texel coordinates (x, y) = (u width, v height)
  // (texel centres at half-integers), with the wrap modes (Black: 0 outside); what gradient()
  // differentiates. 0 for non-finite (x, y).
  double bilinearHeight(double x, double y) const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> heights;
  };
  static int levelSize(int level, int size) { return ((size - 1) >> level) + 1; }
  void buildPyramid();

  int width_ = 0, height_ = 0;
  WrapMode wrapU_ = WrapMode::Repeat, wrapV_ = WrapMode::Repeat;
  std::vector<Level> levels_;
};

// A ray in texture space: origin (u, v, depth) and direction (du, dv, ddepth), any length. A
// view ray goes into the field (ddepth > 0), usually from depth 0.
struct HeightRay {
  double u = 0, v = 0, depth = 0;
  double du = 0, dv = 0, ddepth = 1;
};

struct HeightTraceOptions {
  HeightTraceMethod method = HeightTraceMethod::MaxMip;
  // Linear and relief: samples over the depth range [0, 1] (at least 1; the step along the ray
  // is the stretch over which the ray descends 1 / steps), then `refineSteps` binary (linear)
  // or secant (relief) iterations. The max-MIP traversal reads neither.
  int steps = 32;
  int refineSteps = 8;
};

enum class HeightOutcome { Hit, Miss, SideExit };

struct HeightHit {
  HeightOutcome outcome = HeightOutcome::Miss;
  // The hit (Hit) or where the ray left the field (SideExit): texture coordinates, unwrapped
  // (a Repeat field hit in the next period has u > 1), and depth.
  double u = 0, v = 0, depth = 0;
  double t = 0;     // the ray parameter of that point
  int fetches = 0;  // height texels read, of any level
};

// Traces the ray to its first intersection with the surface. Thread-safe, allocation-free.
HeightHit traceHeightField(const HeightField& field, const HeightRay& ray,
                           const HeightTraceOptions& options);

struct HeightShadow {
  bool shadowed = false;
  int fetches = 0;
};
// Whether the point (u, v, depth), usually a hit, is shadowed by the field towards a light in
// direction (du, dv, ddepth) (towards the light, so ddepth < 0: upwards): the same method's
// trace from the point until the ray leaves the top (depth 0) — unshadowed — or passes
// strictly below the surface — shadowed. The point is moved 1e-6 texel along the direction
// first, so it does not shadow itself. A side exit is unshadowed; a light below the surface
// (ddepth >= 0) shadows.
HeightShadow heightFieldShadow(const HeightField& field, double u, double v, double depth,
                               double du, double dv, double ddepth,
                               const HeightTraceOptions& options);

}  // namespace tessera::tex
