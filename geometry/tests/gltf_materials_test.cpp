// glTF materials as the loader imports them: images from external files, data URIs and GLB
// buffer views; metallic-roughness factors and textures; normal-map scale; sampler wrap modes;
// embedded images shared between materials; the TEXCOORD warning.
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

TEST(GltfMaterials, OtherTexCoordSetWarnsOnce) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1},
                      "metallicRoughnessTexture": {"index": 0, "texCoord": 1}}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "uv1", ImageSource::DataUri), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("TEXCOORD_1"), std::string::npos) << warnings[0];
  EXPECT_TRUE(m.importedMaterials.at(0).baseColorMap.present());  // still used, on TEXCOORD_0
}

TEST(GltfMaterials, EmissionStrengthAndUnsupportedEmissiveTexture) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"emissiveFactor": [1, 0.5, 0], "emissiveTexture": {"index": 0},
                     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "glow", ImageSource::DataUri), &warnings);
  EXPECT_EQ(m.importedMaterials.at(0).emission, glm::vec3(4.0f, 2.0f, 0.0f));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("emissive texture is not supported"), std::string::npos)
      << warnings[0];
}

}  // namespace
}  // namespace tessera
