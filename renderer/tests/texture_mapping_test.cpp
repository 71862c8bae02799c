// Projected texture mappings (scene/texture_mapping.h, render/mapped_lookup.h; label: mapping):
// triplanar on an axis-aligned box is, face by face, the planar projection along that face's
// axis (colours and normal-mapped normals, bit for bit) and the box's own UV mapping (normals,
// to rounding); triplanar footprints grow with distance as UV footprints do (MIP level AOV);
// a mesh without UVs is textured by triplanar mapping; the parser's kinds and refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/render/mapped_lookup.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

// A unit cube centred at the origin without UVs or normals, one OBJ material per face (px, nx,
// py, ny, pz, nz), counter-clockwise seen from outside.
void writeBox(const test::TempDir& dir) {
  dir.write("box.mtl", "newmtl px\nnewmtl nx\nnewmtl py\nnewmtl ny\nnewmtl pz\nnewmtl nz\n");
  dir.write("box.obj",
            "mtllib box.mtl\n"
            "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
            "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
            "usemtl px\nf 2 3 7 6\nusemtl nx\nf 1 5 8 4\nusemtl py\nf 4 8 7 3\n"
            "usemtl ny\nf 1 2 6 5\nusemtl pz\nf 5 6 7 8\nusemtl nz\nf 1 4 3 2\n");
}

const char* kTextures = R"("textures": {
    "c": {"type": "checker", "checks": 5, "resolution": 64, "filter": "ewa",
          "color0": [0.1, 0.2, 0.3], "color1": [0.9, 0.7, 0.5]},
    "n": {"type": "checker", "checks": 3, "resolution": 64, "filter": "ewa",
          "color0": [0.7, 0.4, 0.8], "color1": [0.35, 0.6, 0.9]}})";

// A diffuse material whose base colour and normal map both use `mapping`.
std::string mappedMaterial(const std::string& mapping) {
  return R"({"base_color": {"texture": "c", "mapping": )" + mapping +
         R"(}, "normal_map": {"texture": "n", "mapping": )" + mapping + "}}";
}

// "{" + the camera, render and output keys of a view from `position`, + ", ".
std::string camera(const std::string& position) {
  return R"({"camera": {"position": )" + position +
         R"(, "look_at": [0, 0, 0], "fov_y": 30, "resolution": [40, 40]},
    "render": {"spp": 2, "max_depth": 1}, "output": {"aovs": ["beauty", "albedo", "normal"]}, )";
}

// Renders the box of writeBox with `materials` and the shape's material keys `use`.
Film renderBox(const test::TempDir& dir, const std::string& position, const std::string& materials,
               const std::string& use) {
  const std::string scene = camera(position) + kTextures + R"(, "materials": {)" + materials +
                            R"(}, "shapes": [{"type": "mesh", "file": "box.obj", )" + use + "}]}";
  return test::renderJson(scene, nullptr, dir.path());
}

void expectSameAovs(const Film& a, const Film& b, float tolerance) {
  ASSERT_EQ(a.beauty.size(), b.beauty.size());
  for (Aov aov : {Aov::Albedo, Aov::Normal}) {
    for (std::size_t i = 0; i < a.beauty.size(); ++i) {
      const glm::vec3 x = a.vec3(aov, i), y = b.vec3(aov, i);
      if (tolerance == 0.0f) {
        ASSERT_EQ(x, y) << "pixel " << i << " of " << aovInfo(aov).name;
      } else {
        ASSERT_NEAR(glm::length(x - y), 0.0f, tolerance) << "pixel " << i;
      }
    }
  }
}

// The range of the albedo's red channel over the view's centre (20 x 20 pixels, all on the box).
float centreSpread(const Film& f) {
  float lo = 1.0f, hi = 0.0f;
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 30; ++x) {
      const float r = f.vec3(Aov::Albedo, f.index(x, y)).x;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  }
  return hi - lo;
}

const char* kTriplanar = R"({"type": "triplanar", "scale": 2, "offset": [0.5, 0.5]})";

std::string planarFaces() {
  std::string materials;
  const char* faces[] = {"px", "nx", "py", "ny", "pz", "nz"};
  const char* axes[] = {"x", "y", "z"};
  for (int f = 0; f < 6; ++f) {
    if (f > 0) materials += ", ";
    materials += std::string("\"") + faces[f] + "\": " +
                 mappedMaterial(std::string(R"({"type": "planar", "axis": ")") + axes[f / 2] +
                                R"(", "scale": 2, "offset": [0.5, 0.5]})");
  }
  return materials;
}

TEST(TriplanarMapping, EqualsThePlanarProjectionOfEachFaceOfABox) {
  test::TempDir dir;
  writeBox(dir);
  const std::string triplanar = R"("tri": )" + mappedMaterial(kTriplanar);
  const std::string byFace = R"("materials": {"px": "px", "nx": "nx", "py": "py", "ny": "ny",
                                               "pz": "pz", "nz": "nz"})";
  // From two opposite corners: all six faces.
  for (const char* eye : {"[2.2, 1.9, 2.6]", "[-2.4, -2.0, -2.1]"}) {
    const Film tri = renderBox(dir, eye, triplanar, R"("material": "tri")");
    const Film planar = renderBox(dir, eye, planarFaces(), byFace);
    expectSameAovs(tri, planar, 0.0f);
    // The texture is really there: the albedo takes both checker colours.
    EXPECT_GT(centreSpread(tri), 0.7f);
  }
}

// The built-in box's UVs on each face are the triplanar projection with scale 1 and offset 0.5
// (mapped_lookup.cpp's plane frames): a constant normal map decodes to the same normals both
// ways (the whiteout blend on a face is the tangent-space normal in the UV frame).
TEST(TriplanarMapping, NormalMapsOnAFaceEqualTheUvMappedResult) {
  const std::string textures = R"("textures": {"n": {"type": "checker", "checks": 1,
      "resolution": 4, "color0": [0.75, 0.3, 0.8]}})";
  const auto render = [&](const std::string& normalMap, const char* eye) {
    return test::renderJson(camera(eye) + textures + R"(, "materials": {"m": {"normal_map": )" +
                            normalMap + R"(}}, "shapes": [{"type": "box", "material": "m"}]})");
  };
  for (const char* eye : {"[2.2, 1.9, 2.6]", "[-2.4, -2.0, -2.1]"}) {
    const Film uv = render(R"("n")", eye);
    const Film tri =
        render(R"({"texture": "n", "mapping": {"type": "triplanar", "offset": [0.5, 0.5]}})", eye);
    int covered = 0;
    for (std::size_t i = 0; i < uv.beauty.size(); ++i)
      covered += glm::length(uv.vec3(Aov::Normal, i)) > 0.5f;
    EXPECT_GT(covered, 200);
    expectSameAovs(uv, tri, 2e-6f);
  }
}

TEST(TriplanarMapping, AMeshWithoutUvsIsTextured) {
  test::TempDir dir;
  writeBox(dir);
  // UV mapping on a mesh without UVs reads one texel everywhere; triplanar varies.
  const auto spread = [&](const std::string& mapping) {
    return centreSpread(renderBox(dir, "[2.2, 1.9, 2.6]", R"("m": )" + mappedMaterial(mapping),
                                  R"("material": "m")"));
  };
  EXPECT_EQ(spread(R"("uv")"), 0.0f);
  EXPECT_GT(spread(kTriplanar), 0.7f);
  EXPECT_GT(spread(R"({"type": "spherical", "scale": [4, 2]})"), 0.7f);
}

// The mean MIP level over the centre of a 16 x 16 view of a ground quad 8 units wide, seen at
// 37 degrees from above from `distance`: UV-mapped (one repeat over the quad) or with
// `mapping`.
float centreMipLevel(float distance, const std::string& mapping = "") {
  const std::string eye =
      "[0, " + std::to_string(0.6f * distance) + ", " + std::to_string(0.8f * distance) + "]";
  const std::string texture =
      mapping.empty() ? R"("c")" : R"({"texture": "c", "mapping": )" + mapping + "}";
  const Film f = test::renderJson(R"({"camera": {"position": )" + eye +
                                  R"(, "look_at": [0, 0, 0], "fov_y": 6, "resolution": [16, 16]},
      "render": {"spp": 1, "max_depth": 1}, "output": {"aovs": ["beauty", "mip_level"]},
      "textures": {"c": {"type": "checker", "checks": 16, "resolution": 2048}},
      "materials": {"m": {"base_color": )" +
                                  texture +
                                  R"(}}, "shapes": [{"type": "quad", "material": "m",
                                    "transform": {"scale": 8}}]})");
  double sum = 0.0;
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) sum += f.plane(Aov::MipLevel)[f.index(x, y)];
  return static_cast<float>(sum / 64.0);
}

TEST(TriplanarMapping, FootprintsGrowWithDistanceLikeUvFootprints) {
  // World space: 1/8 repeat per unit, as the quad's UVs; object space: the quad is a unit
  // square before its transform.
  const std::string world = R"({"type": "triplanar", "space": "world", "scale": 0.125})";
  float previous = -1.0f;
  for (float distance : {3.0f, 6.0f, 12.0f, 24.0f, 48.0f}) {
    const float uv = centreMipLevel(distance);
    const float tri = centreMipLevel(distance, world);
    EXPECT_NEAR(tri, uv, 0.5f) << "at distance " << distance;
    // Twice as far: one level coarser (the footprint's width doubles).
    if (previous >= 0.0f) {
      EXPECT_NEAR(tri - previous, 1.0f, 0.25f) << distance;
    }
    previous = tri;
  }
  EXPECT_NEAR(centreMipLevel(12.0f, R"("triplanar")"), centreMipLevel(12.0f), 0.5f);
  EXPECT_NEAR(centreMipLevel(12.0f, R"({"type": "planar", "axis": "y"})"), centreMipLevel(12.0f),
              0.5f);
}

std::string parseError(const std::string& material) {
  const std::string text =
      R"({"textures": {"c": {"type": "checker"}}, "materials": {"m": )" + material + "}}";
  try {
    parseScene(parseJsonText(text, "s.json"), "s.json", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TextureMappingParser, ListsTheKindsAndRefusesUnsupportedSlots) {
  const std::string unknown =
      parseError(R"({"base_color": {"texture": "c", "mapping": {"type": "cubic"}}})");
  for (const MappingKindInfo& k : kMappingKinds)
    EXPECT_NE(unknown.find(k.name), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("materials.m.base_color.mapping"), std::string::npos) << unknown;
  EXPECT_NE(parseError(R"({"alpha_mode": "mask",
                           "alpha": {"texture": "c", "mapping": "triplanar"}})")
                .find("materials.m.alpha"),
            std::string::npos);
  EXPECT_NE(parseError(R"({"type": "principled", "roughness": {"texture": "c",
                           "mapping": {"type": "triplanar", "sharpness": 0}}})")
                .find("sharpness"),
            std::string::npos);
  EXPECT_NE(parseError(R"({"type": "principled", "roughness": {"texture": "c",
                           "mapping": {"type": "planar", "axis": "w"}}})")
                .find("axis"),
            std::string::npos);
  EXPECT_EQ(parseError(R"({"type": "principled", "roughness": {"texture": "c",
      "mapping": {"type": "spherical",
      "space": "world", "transform": {"position": [0, 1, 0]}, "scale": [2, 1]}}})"),
            "");
}

}  // namespace
}  // namespace tessera
