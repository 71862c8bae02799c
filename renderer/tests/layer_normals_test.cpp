// Per-layer normal maps in a layered material: each layer carries its own normal map, and the
// shading normal is the layers' normals blended as surface gradients (materials/layering.h) by
// the over weights: mask 0 gives the bottom layer's normal, mask 1 the top layer's, mask 0.5
// the normal of the mean slope (Mikkelsen 2020), never the mean of the vectors.
#include <gtest/gtest.h>

#include "tessera/renderer/render/shading.h"

namespace tessera {
namespace {

// A one-triangle scene in the z = 0 plane (normal +z, tangent +x, bitangent +y) with two
// one-texel normal maps: "x" tilts the normal to (0.6, 0, 0.8), "y" further, to (0, 0.9, 0.436).
Scene twoNormalMapsScene() {
  Scene scene;
  Shape shape;
  shape.mesh.positions = {{0, 1, 0}, {1, 1, 0}, {0, 0, 0}};
  shape.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
  shape.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  shape.mesh.triangles = {{0, 2, 1}};
  shape.triangleMaterial = {0};
  scene.shapes.push_back(shape);
  tex::TextureDesc desc;
  desc.colorSpace = tex::ColorSpace::Linear;
  const float towardsX[3] = {0.8f, 0.5f, 0.9f}, towardsY[3] = {0.5f, 0.95f, 0.718f};
  scene.textures.push_back({"x", "", tex::Texture::fromPixels(1, 1, 3, towardsX, desc), {}});
  scene.textures.push_back({"y", "", tex::Texture::fromPixels(1, 1, 3, towardsY, desc), {}});
  return scene;
}

Material layered(float topMask) {
  Material m;
  m.kind = MaterialKind::Layered;
  m.usesTextures = true;
  m.layers.resize(2);
  m.layers[0].normalMap.texture = TextureRef{"x", 0};
  m.layers[1].normalMap.texture = TextureRef{"y", 1};
  m.layers[1].mask.source = ConstantMask{topMask};
  return m;
}

glm::vec3 shadedNormal(const Scene& scene, const Material& m) {
  RayHit rh;
  rh.shape = 0;
  rh.triangle = 0;
  rh.b1 = rh.b2 = 0.25f;
  const SurfaceHit hit = makeSurfaceHit(scene, rh);
  const ShadingContext ctx{scene,   hit,    hit.shadingNormal, hit.geometricNormal, nullptr,
                           nullptr, nullptr};
  return shadeSurface(m, ctx).normal;
}

void expectNear(const glm::vec3& got, const glm::vec3& expected) {
  EXPECT_LT(glm::distance(got, expected), 2e-3f) << got.x << " " << got.y << " " << got.z;
}

TEST(LayerNormals, EachLayerItsOwnMapBlendedAsSurfaceGradients) {
  Scene scene = twoNormalMapsScene();
  // Each layer alone (one-layer materials) tilts as its own map says; the tangent frame from
  // the UVs maps the texel's +y (green, OpenGL) to the image's up, here -y in the world.
  Material alone;
  alone.kind = MaterialKind::Principled;
  alone.usesTextures = true;
  alone.layers.resize(1);
  alone.layers[0].normalMap.texture = TextureRef{"x", 0};
  const glm::vec3 nx = shadedNormal(scene, alone);
  alone.layers[0].normalMap.texture = TextureRef{"y", 1};
  const glm::vec3 ny = shadedNormal(scene, alone);
  expectNear(nx, glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f)));
  EXPECT_NEAR(std::abs(ny.y), 0.9f, 2e-3f);
  EXPECT_NEAR(ny.x, 0.0f, 2e-3f);

  scene.materials = {layered(0.0f), layered(1.0f), layered(0.5f)};
  expectNear(shadedNormal(scene, scene.materials[0]), nx);  // mask 0: the bottom layer
  expectNear(shadedNormal(scene, scene.materials[1]), ny);  // mask 1: the top layer
  // Mask 0.5: the normal of the mean slope (x/z, y/z), not the mean vector.
  const glm::vec3 slopeX = nx / nx.z, slopeY = ny / ny.z;
  const glm::vec3 mean = 0.5f * (slopeX + slopeY);
  const glm::vec3 expected = glm::normalize(glm::vec3(mean.x, mean.y, 1.0f));
  expectNear(shadedNormal(scene, scene.materials[2]), expected);
  EXPECT_GT(glm::distance(expected, glm::normalize(nx + ny)), 1e-2f);  // the test can tell
}

}  // namespace
}  // namespace tessera
