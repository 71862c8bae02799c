// EmbreeScene gives paired triangles to Embree as quads (renderer/render/embree_scene.cpp): every
// hit must still name the original triangle with its barycentrics. Checked against Embree's
// documented quad parametrisation and against a brute-force ray-triangle intersection.
#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "tessera/geometry/shapes.h"
#include "tessera/renderer/render/embree_scene.h"

namespace tessera {
namespace {

// A ray-plane intersection with one triangle, in double: t and the barycentrics of vertices 1
// and 2 (not clipped to the triangle).
struct PlaneHit {
  double t = 0.0, b1 = 0.0, b2 = 0.0;
  bool valid = false;
  double minWeight() const { return std::min({1.0 - b1 - b2, b1, b2}); }
};

PlaneHit intersectPlane(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& p0,
                        const glm::dvec3& p1, const glm::dvec3& p2) {
  // Moeller-Trumbore without the inside test.
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0, pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  PlaneHit h;
  if (std::abs(det) < 1e-300) return h;
  const glm::dvec3 tv = o - p0, qv = glm::cross(tv, e1);
  h.b1 = glm::dot(tv, pv) / det;
  h.b2 = glm::dot(d, qv) / det;
  h.t = glm::dot(e2, qv) / det;
  h.valid = true;
  return h;
}

PlaneHit intersectTriangle(const Scene& scene, const glm::dvec3& o, const glm::dvec3& d, int shape,
                           int triangle) {
  const TriangleMesh& m = scene.shapes[size_t(shape)].mesh;
  const glm::uvec3 t = m.triangles[size_t(triangle)];
  return intersectPlane(o, d, glm::dvec3(m.positions[t.x]), glm::dvec3(m.positions[t.y]),
                        glm::dvec3(m.positions[t.z]));
}

// Step 1: Embree's own convention on a raw non-planar quad. The man page: triangles (v0,v1,v3)
// and (v2,v3,v1); on the second, u = 1-u', v = 1-v'. So a point (1-u-v) v0 + u v1 + v v3 must
// report (u, v), and (u+v-1) v2 + (1-u) v3 + (1-v) v1 (u + v > 1) must report (u, v) too.
TEST(EmbreeQuads, EmbreeReportsTheDocumentedQuadParametrisation) {
  RTCDevice device = rtcNewDevice("threads=1");
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
  const glm::vec3 v[4] = {{0, 0, 0}, {1, 0, 0.1f}, {1.2f, 1, 0.4f}, {0, 1, -0.2f}};
  auto* vb = static_cast<glm::vec3*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), 4));
  std::copy(v, v + 4, vb);
  auto* ib = static_cast<glm::uvec4*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, sizeof(glm::uvec4), 1));
  *ib = glm::uvec4(0, 1, 2, 3);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<float> uni(0.02f, 0.98f);
  int checked[2] = {0, 0};
  for (int i = 0; i < 400; ++i) {
    const float u = uni(rng), w = uni(rng);
    const bool second = u + w > 1.0f;
    const glm::vec3 p = second ? (u + w - 1.0f) * v[2] + (1.0f - u) * v[3] + (1.0f - w) * v[1]
                               : (1.0f - u - w) * v[0] + u * v[1] + w * v[3];
    if (std::abs(u + w - 1.0f) < 1e-3f) continue;  // the diagonal: either triangle
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    const glm::vec3 o = p + glm::vec3(0.1f, -0.2f, 2.0f);
    const glm::vec3 d = glm::normalize(p - o);
    rh.ray = {o.x, o.y, o.z, 0.0f, d.x, d.y, d.z, 0.0f, 10.0f, 0xFFFFFFFFu, 0, 0};
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    ASSERT_EQ(rh.hit.geomID, 0u);
    EXPECT_NEAR(rh.hit.u, u, 1e-4f) << "second triangle " << second;
    EXPECT_NEAR(rh.hit.v, w, 1e-4f) << "second triangle " << second;
    ++checked[second];
  }
  EXPECT_GT(checked[0], 100);
  EXPECT_GT(checked[1], 100);
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
}

// Shapes built triangle by triangle.
struct ShapeBuilder {
  Shape shape;
  uint32_t vertex(const glm::vec3& p) {
    shape.mesh.positions.push_back(p);
    return uint32_t(shape.mesh.positions.size() - 1);
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c, int material) {
    shape.mesh.triangles.emplace_back(a, b, c);
    shape.triangleMaterial.push_back(material);
  }
  Shape finish() {
    shape.mesh.positions.reserve(shape.mesh.positions.size() + 1);  // as the scene builder does
    return std::move(shape);
  }
};

glm::uvec3 rotated(glm::uvec3 t, int r) {
  for (int i = 0; i < r; ++i) t = glm::uvec3(t.y, t.z, t.x);
  return t;
}

// Every consecutive-pair order: the fan (a,b,c)+(a,c,d) and the other diagonal (a,b,d)+(b,c,d),
// each with all 3 x 3 rotations of its two triangles, on non-planar quads (the diagonal matters).
Shape allPairOrders() {
  ShapeBuilder b;
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    for (int r1 = 0; r1 < 3; ++r1) {
      for (int r2 = 0; r2 < 3; ++r2) {
        const glm::vec3 at(1.5f * float(r1 + 3 * diagonal), 1.5f * float(r2), 0.0f);
        const uint32_t a = b.vertex(at), c = b.vertex(at + glm::vec3(1, 1, 0.1f));
        const uint32_t p = b.vertex(at + glm::vec3(1, 0, 0.4f)),
                       d = b.vertex(at + glm::vec3(0, 1, -0.3f));
        const glm::uvec3 t1 = diagonal ? glm::uvec3(a, p, d) : glm::uvec3(a, p, c);
        const glm::uvec3 t2 = diagonal ? glm::uvec3(p, c, d) : glm::uvec3(a, c, d);
        const glm::uvec3 x = rotated(t1, r1), y = rotated(t2, r2);
        b.triangle(x.x, x.y, x.z, 0);
        b.triangle(y.x, y.y, y.z, 0);
      }
    }
  }
  return b.finish();
}

// A bumpy 16 x 6 grid of fan quads with rotated halves (varying pairing codes) and a lone
// triangle, lifted above its cell, after every third quad: 128 quads over 4 map blocks.
Shape bumpyGridWithLoneTriangles() {
  ShapeBuilder b;
  const auto height = [](int i, int j) {
    return 0.15f * std::sin(1.7f * float(i) + 2.3f * float(j));
  };
  for (int q = 0; q < 96; ++q) {
    const int i = q % 16, j = q / 16;
    const auto corner = [&](int di, int dj) {
      return b.vertex(
          {-4.0f + 0.5f * float(i + di), 5.0f + 0.5f * float(j + dj), height(i + di, j + dj)});
    };
    const uint32_t a = corner(0, 0), p = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
    const glm::uvec3 x = rotated({a, p, c}, q % 3), y = rotated({a, c, d}, q / 3 % 3);
    b.triangle(x.x, x.y, x.z, 0);
    b.triangle(y.x, y.y, y.z, 0);
    if (q % 3 == 2) {
      const glm::vec3 at(-3.9f + 0.5f * float(i), 5.1f + 0.5f * float(j), 0.4f);
      b.triangle(b.vertex(at), b.vertex(at + glm::vec3(0.3f, 0, 0.05f)),
                 b.vertex(at + glm::vec3(0.1f, 0.3f, 0)), 0);
    }
  }
  return b.finish();
}

Shape translatedBox(const glm::vec3& offset) {
  Shape s;
  s.mesh = makeBox();
  for (glm::vec3& p : s.mesh.positions) p = 1.5f * p + offset;
  s.triangleMaterial.assign(s.mesh.triangles.size(), 3);
  s.mesh.positions.reserve(s.mesh.positions.size() + 1);
  return s;
}

// The test scene; expected Embree quads per shape (0 = kept as triangles).
Scene testScene(std::vector<size_t>& expectedQuads) {
  Scene scene;
  {  // A fan-triangulated non-planar quad and a lone triangle: one pair, one degenerate quad.
    ShapeBuilder b;
    const uint32_t a = b.vertex({-4, 0, 0}), p = b.vertex({-3, 0, 0.5f}), c = b.vertex({-3, 1, 0}),
                   d = b.vertex({-4, 1, 0.3f});
    b.triangle(a, p, c, 1);
    b.triangle(a, c, d, 1);
    b.triangle(b.vertex({-4, 2, 0}), b.vertex({-3, 2, 0.2f}), b.vertex({-3.5f, 3, 0}), 1);
    scene.shapes.push_back(b.finish());
    expectedQuads.push_back(2);
  }
  scene.shapes.push_back(allPairOrders());
  expectedQuads.push_back(18);
  {  // A quad pair with different materials (not paired) and a pair with the same material.
    ShapeBuilder b;
    for (int q = 0; q < 2; ++q) {
      const glm::vec3 at(-4.0f, -3.0f + 1.5f * float(q), 0.5f);
      const uint32_t a = b.vertex(at), p = b.vertex(at + glm::vec3(1, 0, 0.3f)),
                     c = b.vertex(at + glm::vec3(1, 1, 0)),
                     d = b.vertex(at + glm::vec3(0, 1, 0.2f));
      b.triangle(a, p, c, 1);
      b.triangle(a, c, d, q == 0 ? 2 : 1);
    }
    scene.shapes.push_back(b.finish());
    expectedQuads.push_back(3);
  }
  scene.shapes.push_back(bumpyGridWithLoneTriangles());
  expectedQuads.push_back(128);
  scene.shapes.push_back(translatedBox({3.0f, -3.0f, 0.5f}));
  expectedQuads.push_back(6);
  {  // A lone triangle on its own stays a triangle geometry.
    ShapeBuilder b;
    b.triangle(b.vertex({0, -3, 0}), b.vertex({1, -3, 0.2f}), b.vertex({0.5f, -2, -0.1f}), 4);
    scene.shapes.push_back(b.finish());
    expectedQuads.push_back(0);
  }
  return scene;
}

// 1 / |cos| of the ray and the triangle (up to 50): float errors in t and barycentrics grow so.
double grazing(const Scene& scene, const glm::dvec3& d, int shape, int triangle) {
  const TriangleMesh& m = scene.shapes[size_t(shape)].mesh;
  const glm::uvec3 t = m.triangles[size_t(triangle)];
  const glm::dvec3 p0(m.positions[t.x]), p1(m.positions[t.y]), p2(m.positions[t.z]);
  const glm::dvec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  return 1.0 / std::max(std::abs(glm::dot(n, d)), 0.02);
}

// How far outside a triangle (in barycentrics) float intersection may still hit, or inside miss.
double edgeTolerance(const Scene& scene, const glm::dvec3& d, int shape, int triangle) {
  return 1e-5 * grazing(scene, d, shape, triangle);
}

// Brute-force nearest hits in double: strictly inside (all weights >= the edge tolerance, the
// hit Embree must not miss) and loosely (>= -tolerance, what Embree may report near an edge).
struct Nearest {
  PlaneHit hit;  // the strict nearest
  int shape = -1, triangle = -1;
  double tLoose = std::numeric_limits<double>::infinity();
  double worstGrazing = 1.0;  // over the triangles the ray passes within 1e-3 of
};

Nearest bruteForce(const Scene& scene, const glm::dvec3& o, const glm::dvec3& d) {
  Nearest best;
  for (size_t s = 0; s < scene.shapes.size(); ++s) {
    for (size_t t = 0; t < scene.shapes[s].mesh.triangles.size(); ++t) {
      const PlaneHit h = intersectTriangle(scene, o, d, int(s), int(t));
      if (!h.valid || h.t <= 0.0) continue;
      const double tolerance = edgeTolerance(scene, d, int(s), int(t));
      if (h.minWeight() >= -1e-3) {
        best.worstGrazing = std::max(best.worstGrazing, grazing(scene, d, int(s), int(t)));
      }
      if (h.minWeight() < -tolerance) continue;
      best.tLoose = std::min(best.tLoose, h.t);
      if (h.minWeight() >= tolerance && (best.shape < 0 || h.t < best.hit.t)) {
        best = {h, int(s), int(t), best.tLoose, best.worstGrazing};
      }
    }
  }
  return best;
}

struct HitCheck {
  bool edgeTie = false;  // another triangle than the brute force's (on an edge both share)
  double tError = 0.0;   // |t - exact t| / max(1, t), times |cos|
  double bError = 0.0;   // max barycentric error, times |cos|
};

// One Embree hit against the brute force: the reported triangle is hit at the nearest t, at the
// reported barycentrics, which interpolate the ray's point at t.
HitCheck checkHit(const Scene& scene, const Ray& ray, const RayHit& hit, const Nearest& nearest) {
  HitCheck check;
  const glm::dvec3 o(ray.origin), d(ray.direction);
  const PlaneHit own = intersectTriangle(scene, o, d, hit.shape, hit.triangle);
  EXPECT_TRUE(own.valid);
  const double tolerance = edgeTolerance(scene, d, hit.shape, hit.triangle);
  EXPECT_GE(own.minWeight(), -tolerance);
  const double cosine = 1.0 / grazing(scene, d, hit.shape, hit.triangle);
  const double tTol = 1e-4 * std::max(1.0, own.t) / cosine;
  EXPECT_GE(own.t, nearest.tLoose - tTol);
  if (nearest.shape >= 0) {
    EXPECT_LE(own.t, nearest.hit.t + tTol);
  }
  EXPECT_NEAR(hit.t, own.t, tTol);
  EXPECT_NEAR(hit.b1, own.b1, 1e-4 / cosine);
  EXPECT_NEAR(hit.b2, own.b2, 1e-4 / cosine);
  check.tError = std::abs(hit.t - own.t) / std::max(1.0, own.t) * cosine;
  check.bError = std::max(std::abs(hit.b1 - own.b1), std::abs(hit.b2 - own.b2)) * cosine;
  if (nearest.shape >= 0 && (hit.shape != nearest.shape || hit.triangle != nearest.triangle)) {
    check.edgeTie = true;  // on the reported triangle's edge, in front of or at the nearest
    EXPECT_LT(own.minWeight(), tolerance);
  }
  const TriangleMesh& m = scene.shapes[size_t(hit.shape)].mesh;
  const glm::uvec3 t = m.triangles[size_t(hit.triangle)];
  const glm::vec3 p = (1.0f - hit.b1 - hit.b2) * m.positions[t.x] + hit.b1 * m.positions[t.y] +
                      hit.b2 * m.positions[t.z];
  const glm::vec3 q = ray.origin + hit.t * ray.direction;
  EXPECT_LE(glm::length(p - q), 1e-3f * std::max(1.0f, glm::length(q)));
  return check;
}

// A ray from 0.5 to 4 units away at a random point of a random triangle, a fifth of them within
// 1e-6 of one of its edges (diagonals included). Not inlined: GCC 12.2 at -O2/-O3 (SLP
// vectorizer) forwards the unrounded double origin to the caller's glm::dvec3(ray.origin).
[[gnu::noinline]] Ray randomRay(const Scene& scene,
                                const std::vector<std::pair<int, int>>& triangles, int i,
                                std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const auto [shape, triangle] = triangles[size_t(uni(rng) * double(triangles.size()))];
  double w[3] = {0.0, uni(rng), uni(rng)};
  if (w[1] + w[2] > 1.0) w[1] = 1.0 - w[1], w[2] = 1.0 - w[2];
  if (i % 5 == 0) {  // at edge e (opposite corner e)
    const int e = i / 5 % 3;
    w[e] = (uni(rng) - 0.5) * 2e-6;
    w[(e + 1) % 3] = uni(rng) * (1.0 - w[e]);
    w[(e + 2) % 3] = 1.0 - w[e] - w[(e + 1) % 3];
  }
  const TriangleMesh& m = scene.shapes[size_t(shape)].mesh;
  const glm::uvec3 t = m.triangles[size_t(triangle)];
  const glm::dvec3 target = (1.0 - w[1] - w[2]) * glm::dvec3(m.positions[t.x]) +
                            w[1] * glm::dvec3(m.positions[t.y]) +
                            w[2] * glm::dvec3(m.positions[t.z]);
  glm::dvec3 offset;
  do offset = glm::dvec3(uni(rng), uni(rng), uni(rng)) * 2.0 - 1.0;
  while (glm::dot(offset, offset) > 1.0 || glm::dot(offset, offset) < 1e-2);
  Ray ray;
  ray.origin = glm::vec3(target + (0.5 + 3.5 * uni(rng)) * glm::normalize(offset));
  ray.direction = glm::normalize(glm::vec3(target) - ray.origin);
  return ray;
}

// The same scene with a material per triangle: nothing pairs, all shapes stay triangles.
Scene unpaired(const Scene& scene) {
  Scene copy = scene;
  for (Shape& s : copy.shapes) {
    for (size_t t = 0; t < s.triangleMaterial.size(); ++t) s.triangleMaterial[t] = int(t);
    s.mesh.positions.reserve(s.mesh.positions.size() + 1);
  }
  return copy;
}

// Step 2: random rays agree with the brute-force nearest hit, and with the same scene given to
// Embree as triangles (the quads are invisible to callers).
TEST(EmbreeQuads, HitsReportTheOriginalTriangleAndBarycentrics) {
  std::vector<size_t> expectedQuads;
  const Scene scene = testScene(expectedQuads);
  const Scene reference = unpaired(scene);
  const EmbreeScene embree(scene, 1, 0), triangles(reference, 1, 0);
  std::vector<std::pair<int, int>> targets;
  for (size_t s = 0; s < scene.shapes.size(); ++s) {
    EXPECT_EQ(embree.quadCount(s), expectedQuads[s]);
    EXPECT_EQ(triangles.quadCount(s), 0u);
    for (size_t t = 0; t < scene.shapes[s].mesh.triangles.size(); ++t) targets.emplace_back(s, t);
  }
  std::mt19937 rng(2024u);
  size_t hits = 0, edgeTies[2] = {0, 0}, interiorTies = 0, secondHalves = 0, grazingRays = 0;
  double tError[2] = {0.0, 0.0}, bError[2] = {0.0, 0.0};
  for (int i = 0; i < 40000; ++i) {
    SCOPED_TRACE("ray " + std::to_string(i));
    const Ray ray = randomRay(scene, targets, i, rng);
    const Nearest nearest = bruteForce(scene, glm::dvec3(ray.origin), glm::dvec3(ray.direction));
    if (nearest.worstGrazing > 20.0) {  // within 3 degrees of a plane: ill-conditioned in float
      ++grazingRays;
      continue;
    }
    for (int mode = 0; mode < 2; ++mode) {  // quads, then the triangle reference
      RayHit hit;
      if (!(mode ? triangles : embree).intersect(ray, hit)) {
        EXPECT_LT(nearest.shape, 0);  // misses only at edges
        continue;
      }
      ASSERT_TRUE(hit.shape >= 0 && size_t(hit.shape) < scene.shapes.size());
      ASSERT_TRUE(hit.triangle >= 0 &&
                  size_t(hit.triangle) < scene.shapes[size_t(hit.shape)].mesh.triangles.size());
      const HitCheck check = checkHit(scene, ray, hit, nearest);
      edgeTies[mode] += check.edgeTie;
      if (mode == 0 && i % 5 != 0) interiorTies += check.edgeTie;  // rays not aimed at an edge
      tError[mode] = std::max(tError[mode], check.tError);
      bError[mode] = std::max(bError[mode], check.bError);
      if (mode == 0) hits += 1, secondHalves += hit.triangle % 2;
    }
    // Shadow rays see the same surface (unless the origin is as good as on it).
    if (nearest.shape >= 0 && nearest.tLoose > 1e-3) {
      EXPECT_TRUE(embree.occluded(ray.origin, ray.direction, float(nearest.hit.t * 1.001)));
      EXPECT_FALSE(embree.occluded(ray.origin, ray.direction, float(nearest.tLoose * 0.999)));
    }
  }
  std::printf(
      "quads: %zu hits, %zu edge ties, max t error %.2g, max barycentric error %.2g\n"
      "triangles: %zu edge ties, max t error %.2g, max barycentric error %.2g\n",
      hits, edgeTies[0], tError[0], bError[0], edgeTies[1], tError[1], bError[1]);
  EXPECT_LT(grazingRays, 4000u);
  EXPECT_GT(hits, 35000u);
  EXPECT_GT(secondHalves, 10000u);  // both halves of the quads are exercised
  EXPECT_LE(interiorTies, hits / 1000);
  EXPECT_LE(edgeTies[0], edgeTies[1] + edgeTies[1] / 10 + 10);  // no more than triangles have
}

// Step 3: above kLargeSceneTriangles (compact BVH) hits on a quad-paired sphere stay consistent.
TEST(EmbreeQuads, LargeCompactSceneReportsConsistentHits) {
  Scene scene;
  scene.shapes.emplace_back();
  scene.shapes[0].mesh = makeSphere(1000, 512);
  scene.shapes[0].mesh.positions.reserve(scene.shapes[0].mesh.positions.size() + 1);
  ASSERT_GT(scene.shapes[0].mesh.triangles.size(), kLargeSceneTriangles);
  const EmbreeScene embree(scene, 0);
  EXPECT_GT(embree.quadCount(0), 0u);
  std::mt19937 rng(5u);
  std::normal_distribution<float> normal;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 dir = glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
    Ray ray;
    ray.origin = 3.0f * dir;
    const glm::vec3 target =
        0.5f * glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
    ray.direction = glm::normalize(target - ray.origin);
    RayHit hit;
    ASSERT_TRUE(embree.intersect(ray, hit)) << "ray " << i;
    const PlaneHit own = intersectTriangle(scene, glm::dvec3(ray.origin), glm::dvec3(ray.direction),
                                           hit.shape, hit.triangle);
    EXPECT_GE(own.minWeight(), -1e-5) << "ray " << i;
    EXPECT_NEAR(hit.t, own.t, 1e-4 * std::max(1.0, own.t)) << "ray " << i;
    EXPECT_NEAR(hit.b1, own.b1, 1e-3) << "ray " << i;
    EXPECT_NEAR(hit.b2, own.b2, 1e-3) << "ray " << i;
  }
}

// Step 4: packets (EmbreeScene::intersectPacket / occludedPacket, used by the path integrator)
// report what single rays report: the same hits, checked against the brute force too, for
// packets of every size 1..16, coherent or not; and the same occlusion of random segments.
TEST(EmbreePackets, PacketsAgreeWithSingleRays) {
  std::vector<size_t> expectedQuads;
  const Scene scene = testScene(expectedQuads);
  const EmbreeScene embree(scene, 1, 0);
  std::vector<std::pair<int, int>> targets;
  for (size_t s = 0; s < scene.shapes.size(); ++s) {
    for (size_t t = 0; t < scene.shapes[s].mesh.triangles.size(); ++t) targets.emplace_back(s, t);
  }
  std::mt19937 rng(77u);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  size_t hits = 0, ties = 0, occludedCount = 0, segments = 0;
  int index = 0;
  for (int packet = 0; packet < 1500; ++packet) {
    const int count = 1 + packet % EmbreeScene::kPacketSize;
    std::array<Ray, EmbreeScene::kPacketSize> rays, shadow;
    std::array<Nearest, EmbreeScene::kPacketSize> nearest;
    for (int i = 0; i < count; ++i, ++index) {
      rays[i] = randomRay(scene, targets, index, rng);
      nearest[i] = bruteForce(scene, glm::dvec3(rays[i].origin), glm::dvec3(rays[i].direction));
      shadow[i] = rays[i];
      shadow[i].tMax = 6.0f * uni(rng);  // segments that end before or after the surface
    }
    std::array<RayHit, EmbreeScene::kPacketSize> packetHits;
    std::array<bool, EmbreeScene::kPacketSize> found, blocked;
    embree.intersectPacket(rays.data(), count, packet % 2 == 0, packetHits.data(), found.data());
    embree.occludedPacket(shadow.data(), count, packet % 2 == 0, blocked.data());
    for (int i = 0; i < count; ++i) {
      SCOPED_TRACE("packet " + std::to_string(packet) + " lane " + std::to_string(i));
      if (nearest[i].worstGrazing > 20.0) continue;  // ill-conditioned in float (see above)
      RayHit single;
      const bool singleFound = embree.intersect(rays[i], single);
      ASSERT_EQ(found[i], singleFound);
      EXPECT_EQ(blocked[i], embree.occluded(shadow[i].origin, shadow[i].direction, shadow[i].tMax));
      occludedCount += blocked[i];
      ++segments;
      if (!found[i]) continue;
      ++hits;
      const HitCheck check = checkHit(scene, rays[i], packetHits[i], nearest[i]);
      ties += check.edgeTie;
      if (packetHits[i].shape != single.shape || packetHits[i].triangle != single.triangle) {
        // On a shared edge (no strict nearest triangle there, or one of the two is not it).
        EXPECT_TRUE(nearest[i].shape < 0 || check.edgeTie ||
                    checkHit(scene, rays[i], single, nearest[i]).edgeTie);
        continue;
      }
      EXPECT_NEAR(packetHits[i].t, single.t, 1e-4f * std::max(1.0f, single.t));
      EXPECT_NEAR(packetHits[i].b1, single.b1, 1e-4f);
      EXPECT_NEAR(packetHits[i].b2, single.b2, 1e-4f);
    }
  }
  std::printf("packets: %zu hits (%zu edge ties), %zu of %zu segments occluded\n", hits, ties,
              occludedCount, segments);
  EXPECT_GT(hits, 8000u);
  EXPECT_GT(occludedCount, 1000u);
  EXPECT_LT(occludedCount, segments - 1000u);
}

}  // namespace
}  // namespace tessera
