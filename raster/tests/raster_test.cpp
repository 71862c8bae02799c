// Tests of tessera::raster: both traversals cover exactly the pixels of the exact edge-function
// reference, agree on perspective-correct attributes, count their divisions as claimed (T for
// the scanline, q = lines for constant-depth), and partition shared edges of meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "tessera/raster/constant_depth.h"
#include "tessera/raster/framebuffer.h"
#include "tessera/raster/scanline.h"
#include "tessera/raster/triangle_setup.h"

namespace tessera::raster {
namespace {

constexpr int kW = 256, kH = 192;
constexpr double kNear = 0.05;
const Projection kProj{200.0, 200.0, kW / 2.0, kH / 2.0};
const Viewport kVp{kW, kH};
constexpr double kTexels = 1024.0;  // UV differences are measured in texels of a 1024^2 texture

using Tri = std::array<ViewVertex<2>, 3>;

struct Drawn {
  std::vector<int> pixels;             // sorted by pixel index after draw()
  std::vector<Fragment<2>> fragments;  // in the same order
  OpCounters counters;
};

template <class Traversal>
Drawn draw(const TriangleSetup<2>& s, Traversal traversal) {
  Drawn d;
  traversal(s, d.counters, [&](const Fragment<2>& f) { d.fragments.push_back(f); });
  std::sort(d.fragments.begin(), d.fragments.end(), [](const Fragment<2>& a, const Fragment<2>& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  for (const Fragment<2>& f : d.fragments) d.pixels.push_back(f.y * kW + f.x);
  return d;
}

const auto kScanline = [](const TriangleSetup<2>& s, OpCounters& c, const auto& fn) {
  rasterizeScanline(s, c, fn);
};
const auto kConstantDepth = [](const TriangleSetup<2>& s, OpCounters& c, const auto& fn) {
  rasterizeConstantDepth(s, c, fn);
};

std::vector<int> reference(const TriangleSetup<2>& s) {
  std::vector<int> out;
  if (s.empty) return out;
  for (int y = s.y0; y <= s.y1; ++y)
    for (int x = s.x0; x <= s.x1; ++x)
      if (s.covers(x, y)) out.push_back(y * kW + x);
  return out;
}

// UV of the triangle's plane where the ray through the pixel centre meets it (independent of
// the rasterizer's planes), by barycentrics of the view-space hit point.
bool rayUv(const Tri& t, double px, double py, std::array<double, 2>& uv) {
  const glm::dvec3 d((px - kProj.cx) / kProj.fx, -(py - kProj.cy) / kProj.fy, 1.0);
  const glm::dvec3 e1 = t[1].position - t[0].position, e2 = t[2].position - t[0].position;
  const glm::dvec3 n = glm::cross(e1, e2);
  const double dn = glm::dot(d, n);
  if (std::abs(dn) < 1e-12) return false;
  const glm::dvec3 p = d * (glm::dot(t[0].position, n) / dn);
  const glm::dvec3 q = p - t[0].position;
  const double nn = glm::dot(n, n);
  const double b1 = glm::dot(glm::cross(q, e2), n) / nn, b2 = glm::dot(glm::cross(e1, q), n) / nn;
  for (int k = 0; k < 2; ++k)
    uv[k] = (1 - b1 - b2) * t[0].attributes[k] + b1 * t[1].attributes[k] + b2 * t[2].attributes[k];
  return true;
}

// Random view-space triangles: centres inside the view frustum at depths 0.2 .. 60, sizes from a
// hundredth of a pixel to several screens (log-uniform), orientation uniform, a quarter nearly
// edge-on (the plane's normal within 0.5 degrees of perpendicular to the view ray), a quarter
// nearly parallel to the image plane, some crossing the near plane.
Tri randomTriangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double z = 0.2 * std::pow(300.0, u01(rng));
  const glm::dvec3 c((u01(rng) - 0.5) * kW / kProj.fx * z * 1.2,
                     (u01(rng) - 0.5) * kH / kProj.fy * z * 1.2, z);
  const double sizePx = 0.01 * std::pow(10.0, 5.0 * u01(rng));  // 0.01 .. 1000 px
  const double size = sizePx * z / kProj.fx;
  auto randomUnit = [&] {
    const double a = 2 * M_PI * u01(rng), cz = 2 * u01(rng) - 1, r = std::sqrt(1 - cz * cz);
    return glm::dvec3(r * std::cos(a), r * std::sin(a), cz);
  };
  glm::dvec3 normal = randomUnit();
  const int kind = static_cast<int>(u01(rng) * 4);
  const glm::dvec3 view = glm::normalize(c);
  if (kind == 0) {  // nearly edge-on
    normal = glm::normalize(glm::cross(view, randomUnit()));
    normal = glm::normalize(normal + view * (u01(rng) - 0.5) * 0.017);
  } else if (kind == 1) {  // nearly parallel to the image plane
    normal = glm::normalize(glm::dvec3(0, 0, 1) + randomUnit() * 1e-3 * u01(rng));
  }
  const glm::dvec3 t1 = glm::normalize(glm::cross(normal, randomUnit()));
  const glm::dvec3 t2 = glm::cross(normal, t1);
  Tri t;
  for (auto& v : t) {
    const double a = 2 * M_PI * u01(rng), r = size * (0.3 + u01(rng));
    v.position = c + r * (std::cos(a) * t1 + std::sin(a) * t2);
    v.attributes = {u01(rng), u01(rng)};
  }
  return t;
}

TEST(Raster, BothTraversalsCoverTheExactReferenceAndAgreeOnUvs) {
  std::mt19937_64 rng(20);
  int triangles = 0, drawnTriangles = 0, perPixel = 0;
  std::uint64_t steepPixels = 0, maxLines = 0;
  std::uint64_t totalPixels = 0, savedDivisions = 0;
  double worstUv = 0, worstRayUv = 0;
  for (int i = 0; i < 6000; ++i) {
    const Tri tri = randomTriangle(rng);
    ++triangles;
    OpCounters setupCount;
    clipAndSetup<2>(tri, kProj, kVp, kNear, setupCount, [&](const TriangleSetup<2>& s) {
      const std::vector<int> ref = reference(s);
      const Drawn a = draw(s, kScanline), b = draw(s, kConstantDepth);
      const std::vector<int>&pa = a.pixels, &pb = b.pixels;
      ASSERT_TRUE(std::adjacent_find(pa.begin(), pa.end()) == pa.end()) << "scanline twice";
      ASSERT_TRUE(std::adjacent_find(pb.begin(), pb.end()) == pb.end()) << "constant-depth twice";
      ASSERT_EQ(pa, ref) << "scanline vs reference, triangle " << i;
      ASSERT_EQ(pb, ref) << "constant-depth vs reference, triangle " << i;
      const std::uint64_t T = ref.size();
      EXPECT_EQ(a.counters.divisions, T);
      EXPECT_EQ(a.counters.pixelsWritten, T);
      EXPECT_EQ(b.counters.pixelsWritten, T);
      // q lines each divide once, except steep lines, which divide per pixel.
      const OpCounters& c = b.counters;
      EXPECT_EQ(c.divisions, c.linesWalked - c.steepLines + c.steepPixels);
      EXPECT_LE(c.linesWalked, T);
      if (c.steepLines > 0) ++perPixel;
      steepPixels += c.steepPixels;
      savedDivisions += T - c.divisions;
      maxLines = std::max<std::uint64_t>(maxLines, c.linesWalked);
      for (std::size_t j = 0; j < ref.size(); ++j) {
        for (int k = 0; k < 2; ++k) {
          const double d = a.fragments[j].attributes[k] - b.fragments[j].attributes[k];
          worstUv = std::max(worstUv, std::abs(d) * kTexels);
        }
      }
      // Perspective-correctness against the ray's hit point on the unsnapped triangle: they
      // differ by the corners' snapping (at most 1/512 pixel in each axis) times the UV's
      // derivatives, over a sample of the pixels.
      if (!ref.empty()) {
        const Fragment<2>& f = b.fragments[ref.size() / 2];
        std::array<double, 2> uv;
        if (rayUv(tri, f.x + 0.5, f.y + 0.5, uv)) {
          for (int k = 0; k < 2; ++k) {
            const glm::dvec2 g = attributeDerivatives(s, f, k);
            const double slack = (std::abs(g.x) + std::abs(g.y)) / 256.0 + 1e-9;
            worstRayUv = std::max(worstRayUv, std::abs(uv[k] - f.attributes[k]) / slack);
          }
        }
      }
      totalPixels += T;
      ++drawnTriangles;
    });
    if (HasFatalFailure()) return;
  }
  RecordProperty("triangles", triangles);
  RecordProperty("drawn", drawnTriangles);
  std::printf(
      "%d triangles -> %d drawn, %llu pixels, %llu divisions saved, %d triangles "
      "with steep lines (%llu pixels), most lines %llu, worst UV difference %.3g texel, worst "
      "ray-UV / snapping bound %.3g\n",
      triangles, drawnTriangles, static_cast<unsigned long long>(totalPixels),
      static_cast<unsigned long long>(savedDivisions), perPixel,
      static_cast<unsigned long long>(steepPixels), static_cast<unsigned long long>(maxLines),
      worstUv, worstRayUv);
  EXPECT_LE(worstUv, 1e-4);
  EXPECT_GT(drawnTriangles, 3000);
  // Steep lines (a division per pixel) only at the far ends of near-edge-on triangles: the set
  // has a quarter of them, at depths down to 4 times the near plane. 0.11 % of the pixels.
  EXPECT_LT(steepPixels, totalPixels / 200);
  // Relative to the snapping bound: below 1 means the hit point's UV is reproduced.
  EXPECT_LE(worstRayUv, 1.0);
}

// A mesh drawn triangle by triangle: each pixel's coverage count.
template <class Traversal>
std::vector<int> coverageCounts(const std::vector<Tri>& mesh, Traversal traversal) {
  std::vector<int> count(kW * kH, 0);
  OpCounters c;
  for (const Tri& t : mesh) {
    clipAndSetup<2>(t, kProj, kVp, kNear, c, [&](const TriangleSetup<2>& s) {
      traversal(s, c, [&](const Fragment<2>& f) { ++count[f.y * kW + f.x]; });
    });
  }
  return count;
}

// A jittered grid of quads (two triangles each, diagonals alternating) on the plane through
// `origin` spanned by ex, ey.
std::vector<Tri> gridMesh(std::mt19937_64& rng, const glm::dvec3& origin, const glm::dvec3& ex,
                          const glm::dvec3& ey, int n) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<glm::dvec3> p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      const double a = i + (border ? 0 : jitter(rng)), b = j + (border ? 0 : jitter(rng));
      p.push_back(origin + ex * (a / n) + ey * (b / n));
    }
  std::vector<Tri> mesh;
  auto corner = [&](int i, int j) {
    ViewVertex<2> v;
    v.position = p[j * (n + 1) + i];
    v.attributes = {static_cast<double>(i) / n, static_cast<double>(j) / n};
    return v;
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = corner(i, j), b = corner(i + 1, j), c = corner(i + 1, j + 1),
                 d = corner(i, j + 1);
      if ((i + j) % 2 == 0) {
        mesh.push_back({a, b, c});
        mesh.push_back({a, c, d});
      } else {
        mesh.push_back({a, b, d});
        mesh.push_back({b, c, d});
      }
    }
  return mesh;
}

TEST(Raster, OnLineSamplingIsWithinHalfAPixelAlongTheMinorAxis) {
  // The thesis' form: the same pixels; each UV is the exact one of a point at most half a pixel
  // away along the lines' minor axis, so it differs by at most half the UV's derivative along
  // that axis (to first order: the tolerance allows 10 % for its change over the half pixel).
  std::mt19937_64 rng(21);
  std::uint64_t pixels = 0, outside = 0;
  for (int i = 0; i < 1500; ++i) {
    const Tri tri = randomTriangle(rng);
    OpCounters c;
    clipAndSetup<2>(tri, kProj, kVp, kNear, c, [&](const TriangleSetup<2>& s) {
      const Drawn exact = draw(s, kScanline);
      const Drawn online = draw(s, [](const TriangleSetup<2>& t, OpCounters& k, const auto& fn) {
        rasterizeConstantDepth<LineSampling::OnLine>(t, k, fn);
      });
      ASSERT_EQ(exact.pixels, online.pixels);
      EXPECT_EQ(online.counters.divisions, online.counters.linesWalked);
      const bool xMajor = planConstantDepth(s).xMajor;
      for (std::size_t j = 0; j < exact.fragments.size(); ++j) {
        for (int k = 0; k < 2; ++k) {
          const glm::dvec2 g = attributeDerivatives(s, exact.fragments[j], k);
          const double bound = 0.55 * std::abs(xMajor ? g.y : g.x) + 1e-9;
          const double d = exact.fragments[j].attributes[k] - online.fragments[j].attributes[k];
          if (std::abs(d) > bound) ++outside;
        }
        ++pixels;
      }
    });
    if (HasFatalFailure()) return;
  }
  std::printf("on-line sampling: %llu of %llu UVs beyond 0.55 pixel's derivative\n",
              static_cast<unsigned long long>(outside), static_cast<unsigned long long>(pixels));
  EXPECT_LT(outside, pixels / 100);
}

TEST(Raster, SharedEdgesOfAMeshCoverEachPixelOnce) {
  std::mt19937_64 rng(7);
  // A tilted wall filling the whole view (every pixel once), and a floor under the camera that
  // runs from behind it (crossing the near plane) to the distance (every pixel below the
  // horizon once, none above).
  const std::vector<Tri> wall = gridMesh(rng, {-8, -8, 2}, {16, 0, 6}, {0, 16, 2}, 24);
  const std::vector<Tri> floor = gridMesh(rng, {-40, -1, -5}, {80, 0, 0}, {0, 0, 80}, 40);
  for (const auto& count : {coverageCounts(wall, kScanline), coverageCounts(wall, kConstantDepth)})
    for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(count[i], 1) << "wall pixel " << i;
  const std::vector<int> a = coverageCounts(floor, kScanline),
                         b = coverageCounts(floor, kConstantDepth);
  EXPECT_EQ(a, b);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      ASSERT_LE(a[y * kW + x], 1);
      // Rows clearly below the horizon (y = cy) and above the floor's far edge (z = 75).
      const double below = (y + 0.5 - kProj.cy) / kProj.fy;  // -Y / Z of the pixel's ray
      if (below > 1.0 / 70.0 && x > 2 && x < kW - 3) {
        ASSERT_EQ(a[y * kW + x], 1) << x << "," << y;
      }
      if (below < 0) {
        ASSERT_EQ(a[y * kW + x], 0);
      }
    }
  }
}

TEST(Raster, FanAroundAVertexCoversEachPixelOnce) {
  // Sixteen triangles around a centre inside the view, reaching beyond every side.
  std::vector<Tri> fan;
  const glm::dvec3 c(0.1, -0.05, 3.0);
  for (int i = 0; i < 16; ++i) {
    auto rim = [&](int k) {
      const double a = 2 * M_PI * k / 16;
      ViewVertex<2> v;
      v.position = glm::dvec3(8 * std::cos(a), 8 * std::sin(a), 3.0 + 2.5 * std::sin(a + 1));
      v.attributes = {std::cos(a), std::sin(a)};
      return v;
    };
    ViewVertex<2> centre;
    centre.position = c;
    fan.push_back({centre, rim(i), rim(i + 1)});
  }
  for (const auto& count : {coverageCounts(fan, kScanline), coverageCounts(fan, kConstantDepth)})
    for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(count[i], 1) << "pixel " << i;
}

TEST(Raster, ParallelToTheImagePlaneIsAffineOneDivisionPerRow) {
  Tri t;
  t[0].position = {-1, -1, 4};
  t[1].position = {1, -1, 4};
  t[2].position = {0, 1, 4};
  OpCounters c;
  TriangleSetup<2> s = setupTriangle<2>(t, kProj, kVp, c);
  ASSERT_FALSE(s.empty);
  EXPECT_EQ(s.invW.dx, 0.0);
  EXPECT_EQ(s.invW.dy, 0.0);
  const ConstantDepthPlan plan = planConstantDepth(s);
  EXPECT_TRUE(plan.xMajor);
  EXPECT_EQ(plan.P, 0);
  const Drawn a = draw(s, kScanline), b = draw(s, kConstantDepth);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(b.counters.linesWalked, a.counters.linesWalked);  // the same rows
  EXPECT_EQ(b.counters.divisions, a.counters.linesWalked);
  EXPECT_EQ(a.counters.divisions, a.pixels.size());
}

TEST(Raster, IsoDepthLinesFollowTheGradientAtEverySlope) {
  // Planes turned about the view axis by 0..360 degrees and tilted: the lines' direction keeps
  // 1/w constant (a + b s = 0 on the major axis), axis-aligned and diagonal cases included.
  for (int deg = 0; deg < 360; deg += 5) {
    const double a = deg * M_PI / 180;
    const glm::dvec3 n = glm::normalize(glm::dvec3(std::cos(a), std::sin(a), 1.5));
    const glm::dvec3 t1 = glm::normalize(glm::cross(n, glm::dvec3(0.3, 0.2, 1)));
    const glm::dvec3 t2 = glm::cross(n, t1);
    Tri t;
    const glm::dvec3 c(0, 0, 5);
    t[0].position = c + 2.0 * t1;
    t[1].position = c - t1 + 1.7 * t2;
    t[2].position = c - t1 - 1.7 * t2;
    OpCounters k;
    const TriangleSetup<2> s = setupTriangle<2>(t, kProj, kVp, k);
    ASSERT_FALSE(s.empty);
    const ConstantDepthPlan p = planConstantDepth(s);
    const double gm = p.xMajor ? s.invW.dx : s.invW.dy, gn = p.xMajor ? s.invW.dy : s.invW.dx;
    EXPECT_LE(std::abs(p.slope), 1.0);
    EXPECT_NEAR(gm + gn * p.slope, 0.0, 1e-12 * std::abs(gn)) << deg;
    const Drawn x = draw(s, kScanline), y = draw(s, kConstantDepth);
    EXPECT_EQ(x.pixels, y.pixels) << deg;
    EXPECT_EQ(y.counters.divisions, y.counters.linesWalked) << deg;
    EXPECT_LT(y.counters.linesWalked, x.pixels.size() / 10) << deg;
  }
}

TEST(Raster, DegenerateTrianglesDrawNothing) {
  OpCounters c;
  int emitted = 0, pixels = 0;
  auto count = [&](const TriangleSetup<2>& s) {
    rasterizeConstantDepth(s, c, [&](const Fragment<2>&) { ++pixels; });
    ++emitted;
  };
  Tri line;  // collinear corners
  line[0].position = {0, 0, 2};
  line[1].position = {1, 1, 3};
  line[2].position = {2, 2, 4};
  clipAndSetup<2>(line, kProj, kVp, kNear, c, count);
  Tri behind = line;  // wholly behind the near plane
  behind[0].position = {0, 0, -1};
  behind[1].position = {1, 0, -1};
  behind[2].position = {0, 1, 0.01};
  clipAndSetup<2>(behind, kProj, kVp, kNear, c, count);
  Tri nan = behind;
  nan[0].position = {std::nan(""), 0, 1};
  nan[1].position = {1, 0, 1};
  nan[2].position = {0, 1, 1};
  clipAndSetup<2>(nan, kProj, kVp, kNear, c, count);
  Tri edgeOn;  // the plane contains the eye
  edgeOn[0].position = {0, 0, 1};
  edgeOn[1].position = {0, 0, 3};
  edgeOn[2].position = {0, 1, 2};
  clipAndSetup<2>(edgeOn, kProj, kVp, kNear, c, count);
  EXPECT_EQ(pixels, 0);
  emitted = 0;
  // Crossing the near plane: the part in front is drawn (a quadrilateral, cut further by the
  // guard band below the view: a fan of several triangles).
  Tri crossing;
  crossing[0].position = {-1, -0.5, 5};
  crossing[1].position = {1, -0.5, 5};
  crossing[2].position = {0, -0.5, -2};
  clipAndSetup<2>(crossing, kProj, kVp, kNear, c, count);
  EXPECT_GE(emitted, 2);
  EXPECT_GT(pixels, 0);
}

TEST(Raster, FramebufferKeepsTheNearestFragment) {
  Framebuffer fb(4, 3);
  EXPECT_TRUE(fb.depthTest(1, 2, 0.5, 7));
  EXPECT_FALSE(fb.depthTest(1, 2, 0.25, 8));  // farther
  EXPECT_FALSE(fb.depthTest(1, 2, 0.5, 9));   // as near: the first stays
  EXPECT_TRUE(fb.depthTest(1, 2, 1.0, 10));
  EXPECT_EQ(fb.id(fb.index(1, 2)), 10);
  EXPECT_EQ(fb.id(0), -1);
  EXPECT_THROW(Framebuffer(-1, 2), std::invalid_argument);
  // Counters off: compiles to the same traversal without counting.
  Tri t;
  t[0].position = {-1, -1, 4};
  t[1].position = {1, -1, 5};
  t[2].position = {0, 1, 6};
  NoCounters none;
  const TriangleSetup<2> s = setupTriangle<2>(t, kProj, kVp, none);
  int n = 0;
  rasterizeConstantDepth(s, none, [&](const Fragment<2>&) { ++n; });
  EXPECT_EQ(n, static_cast<int>(reference(s).size()));
}

}  // namespace
}  // namespace tessera::raster
