// shadeConstant (the integrator's shortcut for materials whose BSDF does not vary over the
// surface) must give exactly what the general shadeSurface gives, and constantBsdf must refuse
// every material the shortcut would get wrong.
#include "render/shading.h"

#include <gtest/gtest.h>

namespace tessera {
namespace {

Scene oneTriangleScene(const std::vector<Material>& materials) {
  Scene scene;
  Shape shape;
  shape.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  shape.mesh.colors = {{1.0f, 0.5f, 0.25f}, {0.5f, 1.0f, 0.5f}, {0.25f, 0.5f, 1.0f}};
  shape.mesh.triangles = {{0, 1, 2}};
  shape.triangleMaterial = {0};
  scene.shapes.push_back(shape);
  scene.materials = materials;
  return scene;
}

SurfaceHit hitAt(const Scene& scene, float b1, float b2) {
  RayHit rh;
  rh.shape = 0;
  rh.triangle = 0;
  rh.b1 = b1;
  rh.b2 = b2;
  return makeSurfaceHit(scene, rh);
}

void expectSame(const ShadedSurface& a, const ShadedSurface& b) {
  EXPECT_EQ(a.bsdf.baseColor, b.bsdf.baseColor);
  EXPECT_EQ(a.bsdf.roughness, b.bsdf.roughness);
  EXPECT_EQ(a.bsdf.metallic, b.bsdf.metallic);
  EXPECT_EQ(a.bsdf.specular, b.bsdf.specular);
  EXPECT_EQ(a.bsdf.transmission, b.bsdf.transmission);
  EXPECT_EQ(a.bsdf.ior, b.bsdf.ior);
  EXPECT_EQ(a.bsdf.energyCompensation, b.bsdf.energyCompensation);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.masks, b.masks);
  EXPECT_EQ(a.ambientOcclusion, b.ambientOcclusion);
  EXPECT_EQ(a.cavity, b.cavity);
}

TEST(ShadingConstant, MatchesTheGeneralPathWithVertexColourTint) {
  Material diffuse;
  diffuse.kind = MaterialKind::Diffuse;
  diffuse.layers.resize(1);
  diffuse.layers[0].baseColor.value = {0.9f, 0.6f, 3.0f};  // z > 1 even after the tint: clamped
  diffuse.layers[0].specular.value = 0.0f;
  Material principled;
  principled.kind = MaterialKind::Principled;
  principled.layers.resize(1);
  principled.layers[0].baseColor.value = {0.3f, 0.4f, 0.5f};
  principled.layers[0].roughness.value = 0.35f;
  principled.layers[0].metallic.value = 0.6f;
  principled.layers[0].transmission = 0.2f;
  principled.layers[0].ior = 1.33f;
  principled.energyCompensation = false;
  const Scene scene = oneTriangleScene({diffuse, principled});
  for (int m = 0; m < 2; ++m) {
    mat::Bsdf constant;
    ASSERT_TRUE(constantBsdf(scene.materials[m], constant)) << m;
    for (const glm::vec2 b : {glm::vec2(0.2f, 0.3f), glm::vec2(0.7f, 0.1f)}) {
      SurfaceHit hit = hitAt(scene, b.x, b.y);
      hit.material = m;
      for (const float side : {1.0f, -1.0f}) {  // as seen from the front and from the back
        const glm::vec3 n = side * hit.shadingNormal, ng = side * hit.geometricNormal;
        const ShadingContext ctx{scene, hit, n, ng, nullptr, nullptr, nullptr};
        expectSame(shadeConstant(constant, hit.vertexColor, n),
                   shadeSurface(scene.materials[m], ctx));
      }
    }
  }
}

TEST(ShadingConstant, RefusesTexturedLayeredAndEmissiveMaterials) {
  mat::Bsdf b;
  Material textured;
  textured.layers.resize(1);
  textured.layers[0].roughness.texture = TextureRef{"rough", 0};
  textured.usesTextures = true;
  EXPECT_FALSE(constantBsdf(textured, b));
  Material normalMapped;  // a texture the usesTextures flag might not mention
  normalMapped.layers.resize(1);
  normalMapped.layers[0].normalMap.texture = TextureRef{"n", 0};
  EXPECT_FALSE(constantBsdf(normalMapped, b));
  Material layered;
  layered.kind = MaterialKind::Layered;
  layered.layers.resize(2);
  EXPECT_FALSE(constantBsdf(layered, b));
  Material emissive;
  emissive.kind = MaterialKind::Emissive;
  emissive.layers.resize(1);
  EXPECT_FALSE(constantBsdf(emissive, b));
}

}  // namespace
}  // namespace tessera
