// glTF alpha and doubleSided as the loader imports them: alphaMode, alphaCutoff and the base
// colour factor's alpha, their defaults, an unknown mode's warning and a negative cutoff's
// error; and tangents generated for a normal-mapped primitive without TANGENT.
#include "gltf_files.h"
#include "tessera/geometry/gltf_loader.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace tessera {
namespace {

using test::ImageSource;
using test::ScratchDir;
using test::TexturedQuad;

const std::vector<unsigned char> kImage{0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5};

TEST(GltfAlphaMaterials, ModesCutoffFactorAndDoubleSided) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {
      R"({"name": "mask", "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true,
          "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.6]}})",
      R"({"name": "blend", "alphaMode": "BLEND",
          "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.25]}})",
      R"({"name": "default", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.1]}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "alpha", ImageSource::DataUri), &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(m.importedMaterials.size(), 3u);
  const ImportedMaterial &mask = m.importedMaterials[0], &blend = m.importedMaterials[1],
                         &opaque = m.importedMaterials[2];
  EXPECT_EQ(mask.alphaMode, ImportedAlphaMode::Mask);
  EXPECT_FLOAT_EQ(mask.alphaCutoff, 0.3f);
  EXPECT_FLOAT_EQ(mask.alpha, 0.6f);
  EXPECT_TRUE(mask.doubleSided);
  EXPECT_EQ(blend.alphaMode, ImportedAlphaMode::Blend);
  EXPECT_FLOAT_EQ(blend.alphaCutoff, 0.5f);  // the specification's default
  EXPECT_FLOAT_EQ(blend.alpha, 0.25f);
  EXPECT_FALSE(blend.doubleSided);
  EXPECT_EQ(opaque.alphaMode, ImportedAlphaMode::Opaque);
  EXPECT_FLOAT_EQ(opaque.alpha, 0.1f);  // carried, and ignored by an opaque material
}

TEST(GltfAlphaMaterials, UnknownModeWarnsNegativeCutoffFails) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {R"({"name": "odd", "alphaMode": "CUTOUT"})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "odd", ImageSource::DataUri), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("CUTOUT"), std::string::npos) << warnings[0];
  EXPECT_EQ(m.importedMaterials.at(0).alphaMode, ImportedAlphaMode::Opaque);

  q.materials = {R"({"name": "negative", "alphaMode": "MASK", "alphaCutoff": -1})"};
  const std::string path = q.write(dir.file(""), "negative", ImageSource::DataUri);
  test::expectInputError([&] { loadGltf(path); }, {path, "alphaCutoff"});
}

TEST(GltfAlphaMaterials, NormalMappedPrimitiveGetsTangents) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImage};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"name": "bumpy", "normalTexture": {"index": 0}})", R"({"name": "plain"})"};
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "tangents", ImageSource::DataUri));
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  // The normal-mapped copy of the quad (material 0) has tangents along +u = +x, sign +1; the
  // plain copy none (w = 0).
  int with = 0, without = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const glm::vec4& tangent = m.tangents[m.triangles[t].x];
    if (m.triangleMaterial[t] == 0) {
      EXPECT_NEAR(tangent.x, 1.0f, 1e-6f);
      EXPECT_EQ(tangent.w, 1.0f);
      ++with;
    } else {
      EXPECT_EQ(tangent.w, 0.0f);
      ++without;
    }
  }
  EXPECT_EQ(with, 2);
  EXPECT_EQ(without, 2);
}

}  // namespace
}  // namespace tessera
