// glTF materials as the loader imports them: images from external files, data URIs and GLB
// buffer views; metallic-roughness factors and textures; normal-map scale; sampler wrap modes;
// embedded images shared between materials; per-texture UV sets (TEXCOORD_0/1) and
// KHR_texture_transform; occlusion and emissive textures.
#include "gltf_files.h"
#include "tessera/geometry/gltf_loader.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace tessera {
namespace {

using test::ImageSource;
using test::ScratchDir;
using test::TexturedQuad;

// Stand-in encoded image: the loader never decodes, so any bytes do.
const std::vector<unsigned char> kImageA{0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5};
const std::vector<unsigned char> kImageB{0x89, 'P', 'N', 'G', 9, 8, 7};

TexturedQuad baseColorQuad() {
  TexturedQuad q;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"name": "m0", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})"};
  return q;
}

TEST(GltfMaterials, ImageFromExternalFileDataUriAndBufferView) {
  ScratchDir dir;
  const TexturedQuad q = baseColorQuad();
  const TriangleMesh external = loadGltf(q.write(dir.file(""), "ext", ImageSource::ExternalFile));
  const ImportedTexture& e = external.importedMaterials.at(0).baseColorMap;
  EXPECT_EQ(e.path, dir.file("ext_image0.png"));
  EXPECT_EQ(e.bytes, nullptr);

  for (const ImageSource source : {ImageSource::DataUri, ImageSource::BufferView}) {
    const std::string path = q.write(dir.file(""), "embedded", source);
    std::vector<std::string> warnings;
    const TriangleMesh m = loadGltf(path, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    const ImportedTexture& t = m.importedMaterials.at(0).baseColorMap;
    EXPECT_TRUE(t.path.empty());
    ASSERT_NE(t.bytes, nullptr);
    EXPECT_EQ(*t.bytes, kImageA);  // exactly the file's bytes
    EXPECT_EQ(t.name, path + "#image0");
    EXPECT_TRUE(m.importedMaterials[0].principled);
  }
}

TEST(GltfMaterials, MetallicRoughnessAndNormalMap) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA, kImageB};
  q.textures = {R"({"source": 0})", R"({"source": 1})"};
  q.materials = {R"({"name": "metal",
    "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 0.5], "metallicFactor": 0.75,
                             "roughnessFactor": 0.25, "metallicRoughnessTexture": {"index": 0}},
    "normalTexture": {"index": 1, "scale": 0.4}})"};
  for (const ImageSource source : {ImageSource::ExternalFile, ImageSource::BufferView}) {
    const TriangleMesh m = loadGltf(q.write(dir.file(""), "metal", source));
    const ImportedMaterial& mat = m.importedMaterials.at(0);
    EXPECT_TRUE(mat.principled);
    EXPECT_EQ(mat.diffuse, glm::vec3(0.5f, 0.25f, 1.0f));  // alpha ignored
    EXPECT_EQ(mat.metallic, 0.75f);
    EXPECT_EQ(mat.roughness, 0.25f);
    EXPECT_FLOAT_EQ(mat.normalScale, 0.4f);
    EXPECT_FALSE(mat.baseColorMap.present());
    ASSERT_TRUE(mat.metallicRoughnessMap.present());
    ASSERT_TRUE(mat.normalMap.present());
    if (source == ImageSource::BufferView) {
      EXPECT_EQ(*mat.metallicRoughnessMap.bytes, kImageA);
      EXPECT_EQ(*mat.normalMap.bytes, kImageB);
    } else {
      EXPECT_EQ(mat.normalMap.path, dir.file("metal_image1.png"));
    }
  }
}

// The specification's defaults hold where the file gives no factor (metallic 1, roughness 1).
TEST(GltfMaterials, UntexturedMaterialsKeepTheSpecDefaults) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {R"({"name": "plain", "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}})",
                 R"({"name": "dielectric", "pbrMetallicRoughness": {"metallicFactor": 0}})"};
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "plain", ImageSource::DataUri));
  EXPECT_TRUE(m.importedMaterials.at(0).principled);
  EXPECT_EQ(m.importedMaterials[0].metallic, 1.0f);
  EXPECT_EQ(m.importedMaterials[0].roughness, 1.0f);
  EXPECT_TRUE(m.importedMaterials.at(1).principled);
  EXPECT_EQ(m.importedMaterials[1].metallic, 0.0f);
  EXPECT_EQ(m.importedMaterials[1].roughness, 1.0f);
}

TEST(GltfMaterials, SharedEmbeddedImageKeptOnce) {
  ScratchDir dir;
  TexturedQuad q = baseColorQuad();
  q.textures.push_back(R"({"source": 0, "sampler": 0})");  // same image, another texture
  q.samplers = {R"({"wrapS": 33071, "wrapT": 33071})"};
  q.materials.push_back(
      R"({"name": "m1", "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}})");
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "shared", ImageSource::BufferView));
  ASSERT_EQ(m.importedMaterials.size(), 2u);
  const ImportedTexture& a = m.importedMaterials[0].baseColorMap;
  const ImportedTexture& b = m.importedMaterials[1].baseColorMap;
  ASSERT_NE(a.bytes, nullptr);
  EXPECT_EQ(a.bytes, b.bytes);  // one copy of the bytes
  EXPECT_EQ(a.name, b.name);
}

TEST(GltfMaterials, SamplerWrapModes) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA};
  q.samplers = {R"({"wrapS": 33071, "wrapT": 33648})", R"({"wrapS": 33648, "wrapT": 10497})",
                R"({})"};
  q.textures = {R"({"source": 0, "sampler": 0})", R"({"source": 0, "sampler": 1})",
                R"({"source": 0, "sampler": 2})", R"({"source": 0})"};
  q.materials.clear();
  for (int i = 0; i < 4; ++i) {
    q.materials.push_back(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": )" +
                          std::to_string(i) + "}}}");
  }
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "wrap", ImageSource::DataUri));
  using tex::WrapMode;
  const std::vector<std::pair<WrapMode, WrapMode>> expected{{WrapMode::Clamp, WrapMode::Mirror},
                                                            {WrapMode::Mirror, WrapMode::Repeat},
                                                            {WrapMode::Repeat, WrapMode::Repeat},
                                                            {WrapMode::Repeat, WrapMode::Repeat}};
  ASSERT_EQ(m.importedMaterials.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(m.importedMaterials[i].baseColorMap.wrapU, expected[i].first) << i;
    EXPECT_EQ(m.importedMaterials[i].baseColorMap.wrapV, expected[i].second) << i;
  }
}

TEST(GltfMaterials, EveryTextureKeepsItsTexCoord) {
  ScratchDir dir;
  TexturedQuad q;
  q.uv1 = {0.5f, 0.5f, 1, 0.5f, 1, 1, 0.5f, 1};
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1},
                      "metallicRoughnessTexture": {"index": 0}},
                     "normalTexture": {"index": 0, "texCoord": 1},
                     "occlusionTexture": {"index": 0, "texCoord": 1, "strength": 0.25},
                     "emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "uv1", ImageSource::DataUri), &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // TEXCOORD_1 is read as the second UV set, vertex for vertex.
  ASSERT_EQ(m.uvs1.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(m.uvs1[i], 0.5f * m.uvs[i] + glm::vec2(0.5f)) << i;
  }
  const ImportedMaterial& im = m.importedMaterials.at(0);
  EXPECT_EQ(im.baseColorMap.uvSet, 1);
  EXPECT_EQ(im.metallicRoughnessMap.uvSet, 0);
  EXPECT_EQ(im.normalMap.uvSet, 1);
  EXPECT_EQ(im.occlusionMap.uvSet, 1);
  EXPECT_FLOAT_EQ(im.occlusionStrength, 0.25f);
  EXPECT_TRUE(im.emissionMap.present());
  EXPECT_EQ(im.emissionMap.uvSet, 0);
}

TEST(GltfMaterials, TexCoordBeyondOneWarnsOnceAndUsesTheFirstSet) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 2},
                      "metallicRoughnessTexture": {"index": 0, "texCoord": 3}}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "uv2", ImageSource::DataUri), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("TEXCOORD_2"), std::string::npos) << warnings[0];
  EXPECT_EQ(m.importedMaterials.at(0).baseColorMap.uvSet, 0);
}

TEST(GltfMaterials, TextureTransformOnEveryTextureInfo) {
  ScratchDir dir;
  TexturedQuad q;
  q.uv1 = q.uv0;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions":
      {"KHR_texture_transform": {"offset": [0.25, -0.5], "rotation": 1.5, "scale": [2, 3]}}}},
    "normalTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"texCoord": 1}}},
    "occlusionTexture": {"index": 0, "texCoord": 1,
                         "extensions": {"KHR_texture_transform": {"texCoord": 0}}}})"};
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "xf", ImageSource::DataUri));
  const ImportedMaterial& im = m.importedMaterials.at(0);
  EXPECT_EQ(im.baseColorMap.uvOffset, glm::vec2(0.25f, -0.5f));
  EXPECT_FLOAT_EQ(im.baseColorMap.uvRotation, 1.5f);
  EXPECT_EQ(im.baseColorMap.uvScale, glm::vec2(2.0f, 3.0f));
  EXPECT_EQ(im.baseColorMap.uvSet, 0);
  // texCoord in the extension overrides the textureInfo's.
  EXPECT_EQ(im.normalMap.uvSet, 1);
  EXPECT_EQ(im.normalMap.uvScale, glm::vec2(1.0f));
  EXPECT_EQ(im.occlusionMap.uvSet, 0);

  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions":
      {"KHR_texture_transform": {"scale": [2]}}}}})"};
  const std::string bad = q.write(dir.file(""), "badxf", ImageSource::DataUri);
  test::expectInputError([&] { loadGltf(bad); },
                         {bad, "base colour texture KHR_texture_transform.scale", "2 numbers"});
}

TEST(GltfMaterials, EmissionStrengthAndEmissiveTexture) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"emissiveFactor": [1, 0.5, 0], "emissiveTexture": {"index": 0},
                     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "glow", ImageSource::DataUri), &warnings);
  EXPECT_EQ(m.importedMaterials.at(0).emission, glm::vec3(4.0f, 2.0f, 0.0f));
  EXPECT_TRUE(warnings.empty()) << warnings.front();  // the texture is supported
  ASSERT_NE(m.importedMaterials[0].emissionMap.bytes, nullptr);
  EXPECT_EQ(*m.importedMaterials[0].emissionMap.bytes, kImageA);
}

}  // namespace
}  // namespace tessera
