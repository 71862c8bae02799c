// Ray differentials (label: filtering): camera differentials match finite differences of
// neighbouring pixel rays, the transfer to a surface matches where neighbouring rays really
// hit, and a mirror reflection's differentials match the reflected neighbours.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/renderer/render/camera.h"
#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/scene/texture_ref.h"
#include "test_support.h"

namespace tessera {
namespace {

constexpr float kEps = 0.05f;  // pixels, for the (central) finite differences

CameraDesc cameraDesc(float aperture) {
  CameraDesc d;
  d.position = {0.3f, 1.0f, 4.0f};
  d.lookAt = {0.0f, 0.0f, 0.0f};
  d.fovYDegrees = 50.0f;
  d.width = 320;
  d.height = 200;
  d.aperture = aperture;
  return d;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol, const char* what) {
  EXPECT_LT(glm::length(a - b), tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z
                                     << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")";
}

class CameraDifferentials : public ::testing::TestWithParam<float> {};

TEST_P(CameraDifferentials, MatchFiniteDifferencesOfNeighbouringPixelRays) {
  const Camera cam(cameraDesc(GetParam()));
  const glm::vec2 lens(0.3f, 0.8f);
  for (const glm::vec2 raster :
       {glm::vec2(10.5f, 20.5f), glm::vec2(160.0f, 100.0f), glm::vec2(300.2f, 190.7f)}) {
    RayDifferential rd;
    cam.generateRayDifferential(raster, lens, 1.0f, rd);
    const Ray rx0 = cam.generateRay(raster - glm::vec2(kEps, 0.0f), lens);
    const Ray rx1 = cam.generateRay(raster + glm::vec2(kEps, 0.0f), lens);
    const Ray ry0 = cam.generateRay(raster - glm::vec2(0.0f, kEps), lens);
    const Ray ry1 = cam.generateRay(raster + glm::vec2(0.0f, kEps), lens);
    const glm::vec3 fdDx = (rx1.direction - rx0.direction) / (2 * kEps);
    const glm::vec3 fdDy = (ry1.direction - ry0.direction) / (2 * kEps);
    // The differentials are one-pixel differences: they agree with the derivative up to half a
    // pixel of the direction's second derivative, well under 2 % at this field of view.
    expectNear(rd.dDirectionDx, fdDx, 0.02f * glm::length(fdDx), "dD/dx");
    expectNear(rd.dDirectionDy, fdDy, 0.02f * glm::length(fdDy), "dD/dy");
    expectNear(rd.dOriginDx, (rx1.origin - rx0.origin) / (2 * kEps), 1e-3f, "dO/dx");
    // The spp scale multiplies every differential.
    RayDifferential half;
    cam.generateRayDifferential(raster, lens, 0.5f, half);
    expectNear(half.dDirectionDx, 0.5f * rd.dDirectionDx, 1e-7f, "scaled dD/dx");
  }
}

INSTANTIATE_TEST_SUITE_P(PinholeAndThinLens, CameraDifferentials, ::testing::Values(0.0f, 0.05f));

// A unit-UV quad in the plane y = 0 spanning [-2, 2]^2, u along +x, v along +z.
TriangleMesh groundQuad() {
  TriangleMesh m;
  m.positions = {{-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.normals = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}};
  return m;
}

glm::vec3 hitPlane(const Ray& r) {
  return r.origin + r.direction * (-r.origin.y / r.direction.y);
}

TEST(SurfaceTransfer, FootprintMatchesNeighbouringHitsOnAPlane) {
  const Camera cam(cameraDesc(0.0f));
  const TriangleMesh quad = groundQuad();
  const glm::vec2 raster(100.0f, 120.0f);
  RayDifferential rd;
  const Ray r = cam.generateRayDifferential(raster, {0.5f, 0.5f}, 1.0f, rd);
  const glm::vec3 p = hitPlane(r);
  ASSERT_LT(std::abs(p.x), 2.0f);
  ASSERT_LT(std::abs(p.z), 2.0f);
  glm::vec3 dpdx, dpdy;
  ASSERT_TRUE(transferToSurface(r, rd, p, {0, 1, 0}, dpdx, dpdy));
  auto at = [&](const glm::vec2& offset) {
    return hitPlane(cam.generateRay(raster + offset, {0.5f, 0.5f}));
  };
  const glm::vec3 fdx = (at({kEps, 0}) - at({-kEps, 0})) / (2 * kEps);
  const glm::vec3 fdy = (at({0, kEps}) - at({0, -kEps})) / (2 * kEps);
  // Transfer uses the one-pixel offset rays: second-order agreement at this grazing-ish angle.
  expectNear(dpdx, fdx, 0.03f * glm::length(fdx), "dp/dx");
  expectNear(dpdy, fdy, 0.03f * glm::length(fdy), "dp/dy");
  const SurfaceDifferentials sd =
      attributeDifferentials(quad, quad.triangles[0], dpdx, dpdy, {0, 1, 0});
  // u = (x + 2) / 4, v = (z + 2) / 4 on this quad.
  EXPECT_NEAR(sd.duvdx.x, dpdx.x / 4.0f, 1e-5f);
  EXPECT_NEAR(sd.duvdx.y, dpdx.z / 4.0f, 1e-5f);
  EXPECT_NEAR(sd.duvdy.y, dpdy.z / 4.0f, 1e-5f);
  EXPECT_EQ(sd.dndx, glm::vec3(0.0f));  // flat: constant normal
  const tex::Footprint fp = footprintAt({0.5f, 0.5f}, sd);
  EXPECT_FLOAT_EQ(fp.dudx, sd.duvdx.x);
}

TEST(SurfaceTransfer, DegenerateCasesGiveFiniteZeroDerivatives) {
  const TriangleMesh quad = groundQuad();
  Ray r;
  r.origin = {0, 1, 0};
  r.direction = {1, 0, 0};  // parallel to the plane: no transfer
  RayDifferential rd;
  rd.valid = true;
  rd.dDirectionDx = {0, 0, 1e-3f};
  glm::vec3 dpdx, dpdy;
  EXPECT_FALSE(transferToSurface(r, rd, {0, 0, 0}, {0, 1, 0}, dpdx, dpdy));
  const glm::vec3 inf(std::numeric_limits<float>::infinity());
  const SurfaceDifferentials sd =
      attributeDifferentials(quad, quad.triangles[0], inf, inf, {0, 1, 0});
  const tex::Footprint fp = footprintAt({0.5f, 0.5f}, sd);
  for (float v : {fp.dudx, fp.dvdx, fp.dudy, fp.dvdy}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(std::abs(v), kMaxUvDerivative);
  }
}

TEST(SpecularTransfer, ReflectionDifferentialsMatchReflectedNeighbours) {
  // A mirror sphere of radius 1 at the origin; neighbouring camera rays reflect off it.
  CameraDesc d = cameraDesc(0.0f);
  d.lookAt = {0, 0, 0};
  const Camera cam(d);
  auto reflectOffSphere = [](const Ray& r, glm::vec3& p, glm::vec3& n) {
    const float b = glm::dot(r.origin, r.direction);
    const float c = glm::dot(r.origin, r.origin) - 1.0f;
    const float t = -b - std::sqrt(b * b - c);
    p = r.origin + t * r.direction;
    n = glm::normalize(p);
    return r.direction - 2.0f * glm::dot(r.direction, n) * n;
  };
  const glm::vec2 raster(170.0f, 95.0f);
  RayDifferential rd;
  const Ray r = cam.generateRayDifferential(raster, {0.5f, 0.5f}, 1.0f, rd);
  glm::vec3 p, n;
  const glm::vec3 refl = reflectOffSphere(r, p, n);
  glm::vec3 dpdx, dpdy;
  ASSERT_TRUE(transferToSurface(r, rd, p, n, dpdx, dpdy));
  // dn/dx of the unit sphere normal is dp/dx projected on the tangent plane (n = p).
  SurfaceDifferentials sd;
  sd.dpdx = dpdx;
  sd.dpdy = dpdy;
  sd.dndx = dpdx - n * glm::dot(n, dpdx);
  sd.dndy = dpdy - n * glm::dot(n, dpdy);
  const RayDifferential out = reflectDifferential(r.direction, n, sd, rd);
  glm::vec3 px, nx;
  const glm::vec3 reflX1 =
      reflectOffSphere(cam.generateRay(raster + glm::vec2(kEps, 0), {0.5f, 0.5f}), px, nx);
  const glm::vec3 reflX0 =
      reflectOffSphere(cam.generateRay(raster - glm::vec2(kEps, 0), {0.5f, 0.5f}), px, nx);
  const glm::vec3 fd = (reflX1 - reflX0) / (2 * kEps);
  EXPECT_GT(glm::length(refl), 0.99f);
  expectNear(out.dDirectionDx, fd, 0.05f * glm::length(fd), "reflected dD/dx");
  EXPECT_GT(glm::length(out.dDirectionDx),
            2.0f * glm::length(rd.dDirectionDx));  // a convex mirror spreads
}

TEST(SpecularTransfer, RefractionDifferentialsMatchFiniteDifferences) {
  // Refraction of a fan of directions through a flat interface: t(d) computed directly.
  const glm::vec3 n(0, 1, 0);
  const float eta = 1.0f / 1.5f;
  auto refract = [&](const glm::vec3& d) {
    const float c = -glm::dot(d, n);
    const float k = std::sqrt(1.0f - eta * eta * (1.0f - c * c));
    return eta * d + (eta * c - k) * n;
  };
  const glm::vec3 d = glm::normalize(glm::vec3(0.4f, -1.0f, 0.2f));
  const glm::vec3 dd(1e-2f, 0.0f, -5e-3f);
  RayDifferential in;
  in.valid = true;
  in.dDirectionDx = dd;
  in.dDirectionDy = dd;
  SurfaceDifferentials sd;
  const glm::vec3 t = refract(d);
  const RayDifferential out = refractDifferential(d, n, eta, t, sd, in);
  const float h = 0.1f;
  const glm::vec3 fd = (refract(d + h * dd) - refract(d - h * dd)) / (2.0f * h);
  expectNear(out.dDirectionDx, fd, 1e-3f * glm::length(fd) + 1e-6f, "refracted dD/dx");
}

TEST(SpecularTransfer, HundredsOfConcaveBouncesStayFinite) {
  // A ray reflected 500 times inside a unit mirror sphere: the transferred differentials grow and
  // shrink with the focusing, but every component stays finite.
  Ray r;
  r.origin = {0.1f, 0.2f, 0.0f};
  r.direction = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
  RayDifferential rd;
  rd.valid = true;
  rd.dDirectionDx = {1e-3f, 0, 0};
  rd.dDirectionDy = {0, 1e-3f, 0};
  for (int bounce = 0; bounce < 500; ++bounce) {
    const float b = glm::dot(r.origin, r.direction);
    const float t = -b + std::sqrt(std::max(0.0f, b * b - (glm::dot(r.origin, r.origin) - 1.0f)));
    const glm::vec3 p = r.origin + t * r.direction;
    const glm::vec3 n = -glm::normalize(p);  // facing the inside
    glm::vec3 dpdx, dpdy;
    if (!transferToSurface(r, rd, p, n, dpdx, dpdy)) dpdx = dpdy = glm::vec3(0.0f);
    SurfaceDifferentials sd;
    sd.dpdx = dpdx;
    sd.dpdy = dpdy;
    sd.dndx = -(dpdx - glm::normalize(p) * glm::dot(glm::normalize(p), dpdx));
    sd.dndy = -(dpdy - glm::normalize(p) * glm::dot(glm::normalize(p), dpdy));
    rd = reflectDifferential(r.direction, n, sd, rd);
    r.direction = glm::normalize(r.direction - 2.0f * glm::dot(r.direction, n) * n);
    r.origin = p + 1e-4f * n;
    for (const glm::vec3& v : {rd.dOriginDx, rd.dOriginDy, rd.dDirectionDx, rd.dDirectionDy}) {
      ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
          << "bounce " << bounce;
    }
  }
}

TEST(SpecularTransfer, ManyMirrorBouncesStayFinite) {
  // A textured sphere between two parallel mirrors (a hall of mirrors, 64 bounces): the
  // differentials are reflected dozens of times and the footprints must stay finite.
  const std::string json = R"({
    "camera": {"position": [0, 0.2, 1.5], "look_at": [0.3, 0, -3], "fov_y": 60, "resolution": [48, 32]},
    "render": {"spp": 2, "max_depth": 64, "seed": 2},
    "textures": {"c": {"type": "checker", "checks": 32}},
    "materials": {"mirror": {"type": "conductor", "base_color": 1, "roughness": 0, "energy_compensation": false},
                  "ball": {"base_color": "c"}},
    "shapes": [
      {"type": "quad", "material": "mirror", "transform": {"position": [0, 0, -2], "rotation_deg": [90, 0, 0], "scale": 1000}},
      {"type": "quad", "material": "mirror", "transform": {"position": [0, 0, 2], "rotation_deg": [-90, 0, 0], "scale": 1000}},
      {"type": "sphere", "material": "ball", "transform": {"position": [0.4, 0, -1], "scale": 0.3}}
    ],
    "lights": [{"type": "environment", "radiance": 1}]
  })";
  RenderStats stats;
  const Film film = test::renderJson(json, &stats);
  EXPECT_EQ(stats.invalidSamples, 0u);
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    ASSERT_TRUE(std::isfinite(film.beauty[i].x) && std::isfinite(film.plane(Aov::MipLevel)[i]) &&
                std::isfinite(film.plane(Aov::Anisotropy)[i]));
  }
  // The paths really bounce: far more rays than two per path.
  EXPECT_GT(stats.rays, 10u * stats.paths);
}

// The second UV set has its own derivatives (here twice the first set's, mirrored in u), and
// footprintsAt gives both sets' footprints.
TEST(SurfaceTransfer, SecondUvSetHasItsOwnDerivatives) {
  TriangleMesh quad = groundQuad();
  for (const glm::vec2& uv : quad.uvs) quad.uvs1.emplace_back(2.0f - 2.0f * uv.x, 2.0f * uv.y);
  const glm::vec3 dpdx(0.1f, 0.0f, 0.02f), dpdy(-0.03f, 0.0f, 0.2f);
  const SurfaceDifferentials sd =
      attributeDifferentials(quad, quad.triangles[0], dpdx, dpdy, {0, 1, 0});
  EXPECT_NEAR(sd.duv1dx.x, -2.0f * sd.duvdx.x, 1e-6f);
  EXPECT_NEAR(sd.duv1dx.y, 2.0f * sd.duvdx.y, 1e-6f);
  EXPECT_NEAR(sd.duv1dy.x, -2.0f * sd.duvdy.x, 1e-6f);
  EXPECT_NEAR(sd.duv1dy.y, 2.0f * sd.duvdy.y, 1e-6f);
  tex::Footprint set0, set1;
  footprintsAt({0.25f, 0.5f}, {1.5f, 1.0f}, &sd, set0, set1);
  EXPECT_EQ(set0.u, 0.25f);
  EXPECT_EQ(set1.v, 1.0f);
  EXPECT_FLOAT_EQ(set1.dudy, sd.duv1dy.x);
  footprintsAt({0.25f, 0.5f}, {1.5f, 1.0f}, nullptr, set0, set1);
  EXPECT_EQ(set1.dudx, 0.0f);  // no differentials: zero derivatives
  EXPECT_EQ(set1.u, 1.5f);
}

// KHR_texture_transform: uv' = offset + R S uv with R counter-clockwise in UV space (v down):
// 90 degrees takes +u to -v; the footprint's derivatives get the same linear part.
TEST(UvTransform, GltfRotationScaleOffsetOnPointsAndFootprints) {
  const UvTransform identity = UvTransform::fromGltf({0, 0}, 0.0f, {1, 1});
  EXPECT_TRUE(identity.identity);
  const UvTransform t = UvTransform::fromGltf({0.5f, 1.0f}, 1.5707963f, {2.0f, 3.0f});
  EXPECT_FALSE(t.identity);
  // (1, 0) -> scale (2, 0) -> rotate (0, -2) -> offset (0.5, -1).
  const glm::vec2 a = t.apply(glm::vec2(1.0f, 0.0f));
  EXPECT_NEAR(a.x, 0.5f, 1e-6f);
  EXPECT_NEAR(a.y, -1.0f, 1e-6f);
  // (0, 1) -> (0, 3) -> (3, 0) -> (3.5, 1).
  const glm::vec2 b = t.apply(glm::vec2(0.0f, 1.0f));
  EXPECT_NEAR(b.x, 3.5f, 1e-6f);
  EXPECT_NEAR(b.y, 1.0f, 1e-6f);
  tex::Footprint fp;
  fp.u = 1.0f;
  fp.v = 0.0f;
  fp.dudx = 0.01f;  // along +u
  fp.dvdy = 0.02f;  // along +v
  const tex::Footprint out = t.apply(fp);
  EXPECT_NEAR(out.u, 0.5f, 1e-6f);
  EXPECT_NEAR(out.v, -1.0f, 1e-6f);
  EXPECT_NEAR(out.dudx, 0.0f, 1e-7f);
  EXPECT_NEAR(out.dvdx, -0.02f, 1e-7f);  // 2 x 0.01 along -v
  EXPECT_NEAR(out.dudy, 0.06f, 1e-7f);   // 3 x 0.02 along +u
  EXPECT_NEAR(out.dvdy, 0.0f, 1e-7f);
  // A texture reference picks its UV set's footprint, then transforms it.
  TextureRef r;
  r.uvSet = 1;
  r.transform = t;
  tex::Footprint other;
  EXPECT_NEAR(r.footprint(other, fp).dvdx, -0.02f, 1e-7f);
}

}  // namespace
}  // namespace tessera
