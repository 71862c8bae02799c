// glTF material extensions as the loader imports them (KHR_materials_transmission, _ior,
// _volume, _specular, _clearcoat: factors, textures, thin-walled vs solid, the volume's
// attenuation tint), and the extension table: unsupported used extensions warn once per file,
// unsupported required ones refuse the file, malformed extension values name their JSON path.
#include "gltf_files.h"
#include "tessera/core/error.h"
#include "tessera/geometry/gltf_loader.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera {
namespace {

using test::ImageSource;
using test::ScratchDir;
using test::TexturedQuad;

// Stand-in encoded images: the loader never decodes, so any bytes do.
const std::vector<unsigned char> kImageA{0x89, 'P', 'N', 'G', 1, 2, 3, 4, 5};
const std::vector<unsigned char> kImageB{0x89, 'P', 'N', 'G', 9, 8, 7};

TEST(GltfExtensions, NoExtensionsLeaveTheCoreModel) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {R"({"pbrMetallicRoughness": {"metallicFactor": 0}})"};
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "plain", ImageSource::DataUri));
  const ImportedDielectric& d = m.importedMaterials.at(0).dielectric;
  EXPECT_EQ(d.transmission, 0.0f);
  EXPECT_FALSE(d.transmissionMap.present());
  EXPECT_EQ(d.ior, 1.5f);
  EXPECT_FALSE(d.specifiesF0);
  EXPECT_TRUE(d.thinWalled);
  EXPECT_EQ(d.transmissionTint, glm::vec3(1.0f));
  EXPECT_EQ(d.clearcoat, 0.0f);
  EXPECT_FALSE(d.clearcoatMap.present());
}

TEST(GltfExtensions, TransmissionIorVolumeSpecularAndClearcoatValues) {
  ScratchDir dir;
  TexturedQuad q;
  q.images = {kImageA, kImageB};
  q.textures = {R"({"source": 0})", R"({"source": 1})"};
  q.topLevel = R"("extensionsUsed": ["KHR_materials_transmission", "KHR_materials_ior",
      "KHR_materials_volume", "KHR_materials_specular", "KHR_materials_clearcoat"])";
  q.materials = {R"({"name": "lacquered glass", "pbrMetallicRoughness": {"metallicFactor": 0},
    "extensions": {
      "KHR_materials_transmission": {"transmissionFactor": 0.8, "transmissionTexture": {"index": 0}},
      "KHR_materials_ior": {"ior": 1.33},
      "KHR_materials_volume": {"thicknessFactor": 0.5, "attenuationDistance": 2,
                               "attenuationColor": [0.25, 1, 0.5]},
      "KHR_materials_specular": {"specularFactor": 0.5, "specularTexture": {"index": 1},
                                 "specularColorFactor": [1, 0.5, 0.25],
                                 "specularColorTexture": {"index": 0}},
      "KHR_materials_clearcoat": {"clearcoatFactor": 0.9, "clearcoatTexture": {"index": 1},
                                  "clearcoatRoughnessFactor": 0.2,
                                  "clearcoatRoughnessTexture": {"index": 0}}}})"};
  for (const ImageSource source : {ImageSource::ExternalFile, ImageSource::BufferView}) {
    std::vector<std::string> warnings;
    const TriangleMesh m = loadGltf(q.write(dir.file(""), "ext", source), &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    const ImportedDielectric& d = m.importedMaterials.at(0).dielectric;
    EXPECT_FLOAT_EQ(d.transmission, 0.8f);
    EXPECT_FLOAT_EQ(d.ior, 1.33f);
    EXPECT_TRUE(d.specifiesF0);
    EXPECT_FLOAT_EQ(d.specularFactor, 0.5f);
    EXPECT_EQ(d.specularColor, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_FALSE(d.thinWalled);  // thicknessFactor > 0: a solid
    // Beer-Lambert c^(thickness / distance), half of it per crossing: c^(0.125).
    EXPECT_NEAR(d.transmissionTint.x, std::pow(0.25f, 0.125f), 1e-6f);
    EXPECT_EQ(d.transmissionTint.y, 1.0f);
    EXPECT_NEAR(d.transmissionTint.z, std::pow(0.5f, 0.125f), 1e-6f);
    EXPECT_FLOAT_EQ(d.clearcoat, 0.9f);
    EXPECT_FLOAT_EQ(d.clearcoatRoughness, 0.2f);
    ASSERT_TRUE(d.transmissionMap.present());
    ASSERT_TRUE(d.specularMap.present());
    ASSERT_TRUE(d.specularColorMap.present());
    ASSERT_TRUE(d.clearcoatMap.present());
    ASSERT_TRUE(d.clearcoatRoughnessMap.present());
    if (source == ImageSource::BufferView) {
      EXPECT_EQ(*d.transmissionMap.bytes, kImageA);
      EXPECT_EQ(*d.specularMap.bytes, kImageB);
      EXPECT_EQ(d.specularColorMap.bytes, d.transmissionMap.bytes);  // one image, shared
      EXPECT_EQ(*d.clearcoatMap.bytes, kImageB);
      EXPECT_EQ(*d.clearcoatRoughnessMap.bytes, kImageA);
    } else {
      EXPECT_EQ(d.clearcoatMap.path, dir.file("ext_image1.png"));
    }
  }
}

// KHR_materials_transmission alone is thin-walled (the specification's default), as is a
// volume of thickness 0; defaults of the other extensions' absent properties.
TEST(GltfExtensions, ThinWalledUnlessTheVolumeHasThickness) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {R"({"extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}}})",
                 R"({"extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                         "KHR_materials_volume": {"thicknessFactor": 0,
                                                  "attenuationColor": [0.5, 0.5, 0.5],
                                                  "attenuationDistance": 1}}})",
                 R"({"extensions": {"KHR_materials_transmission": {},
                         "KHR_materials_volume": {"thicknessFactor": 1},
                         "KHR_materials_clearcoat": {}, "KHR_materials_specular": {}}})"};
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "thin", ImageSource::DataUri));
  ASSERT_EQ(m.importedMaterials.size(), 3u);
  EXPECT_TRUE(m.importedMaterials[0].dielectric.thinWalled);
  EXPECT_FALSE(m.importedMaterials[0].dielectric.specifiesF0);
  EXPECT_TRUE(m.importedMaterials[1].dielectric.thinWalled);
  EXPECT_EQ(m.importedMaterials[1].dielectric.transmissionTint, glm::vec3(1.0f));
  const ImportedDielectric& solid = m.importedMaterials[2].dielectric;
  EXPECT_FALSE(solid.thinWalled);
  EXPECT_EQ(solid.transmission, 0.0f);
  EXPECT_EQ(solid.transmissionTint, glm::vec3(1.0f));  // attenuationDistance: infinite
  EXPECT_EQ(solid.clearcoat, 0.0f);
  EXPECT_TRUE(solid.specifiesF0);
  EXPECT_EQ(solid.specularFactor, 1.0f);
  EXPECT_EQ(solid.specularColor, glm::vec3(1.0f));
}

TEST(GltfExtensions, UnsupportedUsedExtensionsWarnOncePerFile) {
  ScratchDir dir;
  TexturedQuad q;
  q.materials = {R"({"extensions": {"KHR_materials_sheen": {"sheenColorFactor": [1, 1, 1]}}})",
                 R"({"extensions": {"KHR_materials_sheen": {}}})"};
  q.topLevel = R"("extensionsUsed": ["KHR_materials_sheen", "KHR_materials_clearcoat",
      "KHR_materials_iridescence", "KHR_materials_sheen", "KHR_materials_emissive_strength"])";
  std::vector<std::string> warnings;
  loadGltf(q.write(dir.file(""), "sheen", ImageSource::DataUri), &warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("KHR_materials_sheen"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("KHR_materials_iridescence"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[0].find("sheen.gltf"), std::string::npos) << warnings[0];
}

TEST(GltfExtensions, UnsupportedRequiredExtensionRefusesTheFile) {
  ScratchDir dir;
  TexturedQuad q;
  q.topLevel = R"("extensionsUsed": ["KHR_materials_anisotropy", "KHR_materials_clearcoat"],
      "extensionsRequired": ["KHR_materials_clearcoat", "KHR_materials_anisotropy"])";
  const std::string path = q.write(dir.file(""), "required", ImageSource::DataUri);
  try {
    loadGltf(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("KHR_materials_anisotropy"), std::string::npos) << message;
    EXPECT_NE(message.find("extensionsRequired"), std::string::npos) << message;
  }
  // A required extension Tessera honours is fine.
  q.topLevel = R"("extensionsUsed": ["KHR_materials_clearcoat"],
      "extensionsRequired": ["KHR_materials_clearcoat"])";
  EXPECT_NO_THROW(loadGltf(q.write(dir.file(""), "required_ok", ImageSource::DataUri)));
}

TEST(GltfExtensions, MalformedExtensionValuesNameTheirPath) {
  ScratchDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {R"({"KHR_materials_transmission": {"transmissionFactor": "most"}})",
       "extensions.KHR_materials_transmission.transmissionFactor: expected a number"},
      {R"({"KHR_materials_specular": {"specularColorFactor": [1, 1]}})",
       "extensions.KHR_materials_specular.specularColorFactor: expected 3 numbers"},
      {R"({"KHR_materials_clearcoat": {"clearcoatTexture": {"texCoord": 0}}})",
       "extensions.KHR_materials_clearcoat.clearcoatTexture: expected a texture info"},
      {R"({"KHR_materials_clearcoat": {"clearcoatTexture": {"index": 7}}})",
       "clear coat texture 7 does not exist"},
  };
  for (const auto& [extensions, expected] : cases) {
    TexturedQuad q;
    q.materials = {R"({"name": "bad", "extensions": )" + extensions + "}"};
    const std::string path = q.write(dir.file(""), "bad", ImageSource::DataUri);
    try {
      loadGltf(path);
      ADD_FAILURE() << "expected an InputError for " << extensions;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("material 'bad'"), std::string::npos) << e.what();
    }
  }
  // Out of range: clamped, with a warning naming the property.
  TexturedQuad q;
  q.materials = {R"({"extensions": {"KHR_materials_clearcoat": {"clearcoatFactor": 3}}})"};
  std::vector<std::string> warnings;
  const TriangleMesh m = loadGltf(q.write(dir.file(""), "range", ImageSource::DataUri), &warnings);
  EXPECT_EQ(m.importedMaterials.at(0).dielectric.clearcoat, 1.0f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("clearcoatFactor"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace tessera
