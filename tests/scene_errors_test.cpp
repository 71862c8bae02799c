// Bad input never crashes (label: scene-errors): each malformed scene makes `tessera render`
// exit with code 2 and a message that names the place at fault, and a failed render never
// touches an existing output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gltf_files.h"
#include "test_support.h"

namespace tessera::test {
namespace {

const char* kCamera =
    R"("camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "resolution": [8, 8]})";

struct BadScene {
  const char* name;
  std::string json;                   // scene text; "{DIR}" is replaced by the temp directory
  std::vector<std::string> expected;  // substrings of the message
  std::vector<std::pair<std::string, std::string>> files{};  // extra files to write
};

// Test names show the case name, not a byte dump of the parameter.
void PrintTo(const BadScene& bad, std::ostream* os) {
  *os << bad.name;
}

std::string withCamera(const std::string& body) {
  return std::string("{") + kCamera + (body.empty() ? "" : ", ") + body + "}";
}

std::vector<BadScene> badScenes() {
  const std::string quad = R"("shapes": [{"type": "quad"}])";
  return {
      {"syntax_error_position",
       "{\n  \"camera\": {\n    \"fov_y\" 40\n  }\n}",
       {"scene.json:3:13", "syntax error", "expected ':'"}},
      {"trailing_comma", "{\"render\": {\"spp\": 4,}}", {"scene.json:1:22"}},
      {"unknown_top_level_key",
       withCamera(R"("shapse": [])"),
       {"unknown key 'shapse'", "did you mean 'shapes'"}},
      {"wrong_type_vector",
       withCamera(R"("materials": {"floor": {"base_color": [1, 2]}})"
                  ", " +
                  quad),
       {"materials.floor.base_color", "expected 3 numbers"}},
      {"wrong_type_string",
       withCamera(R"("render": {"spp": "many"})"),
       {"render.spp", "expected a number"}},
      {"unknown_material_key",
       withCamera(R"("materials": {"m": {"base_colour": 0.5}})"),
       {"materials.m", "unknown key 'base_colour'", "did you mean 'base_color'"}},
      {"missing_mesh_file",
       withCamera(R"("shapes": [{"type": "mesh", "file": "nope.obj"}])"),
       {"shapes[0].file", "nope.obj"}},
      {"missing_texture_file",
       withCamera(
           R"("textures": {"wood": {"file": "wood.png"}}, "materials": {"m": {"base_color": "wood"}}, )" +
           quad),
       {"textures.wood.file", "wood.png"}},
      {"unknown_texture_reference",
       withCamera(
           R"("textures": {"wood": {"type": "checker"}}, "materials": {"m": {"base_color": "wod"}})"),
       {"materials.m.base_color", "unknown texture 'wod'", "did you mean 'wood'"}},
      {"unknown_material_reference",
       withCamera(
           R"("materials": {"floor": {}}, "shapes": [{"type": "quad", "material": "flor"}])"),
       {"shapes[0].material", "did you mean 'floor'"}},
      {"unknown_shape_type",
       withCamera(R"("shapes": [{"type": "cone"}])"),
       {"shapes[0].type", "unknown value 'cone'"}},
      {"resolution_too_large",
       R"({"camera": {"resolution": [40000, 10]}})",
       {"camera.resolution", "32768"}},
      {"resolution_zero", R"({"camera": {"resolution": [0, 10]}})", {"camera.resolution"}},
      {"shift_too_large", R"({"camera": {"shift": [0, 1000]}})", {"camera.shift", "100"}},
      {"clip_reversed", R"({"camera": {"clip": [5, 1]}})", {"camera.clip", "near < far"}},
      {"shift_one_number", R"({"camera": {"shift": [0.5]}})", {"camera.shift"}},
      {"negative_spp", withCamera(R"("render": {"spp": -3})"), {"render.spp"}},
      {"non_finite_number", withCamera(R"("render": {"spp": 1e999})"), {"1e999", "number"}},
      {"infinite_vertex",
       withCamera(R"("shapes": [{"type": "mesh", "file": "inf.obj"}])"),
       {"shapes[0]", "inf.obj:3", "non-finite", "vertex position '1e999'"},
       {{"inf.obj", "v 0 0 0\nv 1 0 0\nv 1e999 1 0\nf 1 2 3\n"}}},
      {"nan_vertex",  // tinyobjloader alone reads "nan" as 0
       withCamera(R"("shapes": [{"type": "mesh", "file": "nan.obj"}])"),
       {"shapes[0]", "nan.obj:2", "non-finite", "vertex position 'nan'"},
       {{"nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"}}},
      {"malformed_normal",
       withCamera(R"("shapes": [{"type": "mesh", "file": "normal.obj"}])"),
       {"shapes[0]", "normal.obj:4", "malformed normal '0.x'"},
       {{"normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0.x 1 # comment\nf 1//1 2//1 3//1\n"}}},
      {"index_out_of_range",
       withCamera(R"("shapes": [{"type": "mesh", "file": "bad.obj"}])"),
       {"shapes[0]"},
       {{"bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"}}},
      {"zero_area_mesh",
       withCamera(R"("shapes": [{"type": "mesh", "file": "flat.obj"}])"),
       {"shapes[0]", "zero area"},
       {{"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"}}},
      {"unknown_aov",
       withCamera(R"("output": {"aovs": ["beauty", "motion"]})"),
       {"output.aovs[1]", "motion"}},
      {"unknown_light_type",
       withCamera(R"("lights": [{"type": "area", "position": [0, 1, 0]}])"),
       {"lights[0].type", "unknown value 'area'",
        "expected one of: point, directional, environment, spot"}},
      {"spot_inner_not_below_outer",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "inner_cone_angle_deg": 40,
                                 "outer_cone_angle_deg": 30}])"),
       {"lights[0].inner_cone_angle_deg", "less than outer_cone_angle_deg"}},
      {"spot_negative_inner",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "inner_cone_angle_deg": -5}])"),
       {"lights[0].inner_cone_angle_deg", "must be >= 0"}},
      {"spot_outer_above_90",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "outer_cone_angle_deg": 120}])"),
       {"lights[0].outer_cone_angle_deg", "(0, 90]"}},
      {"spot_negative_radius",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "radius": -0.5}])"),
       {"lights[0].radius", "must be >= 0"}},
      {"spot_unknown_falloff",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "falloff": "cycle"}])"),
       {"lights[0].falloff", "unknown value 'cycle'", "did you mean 'cycles'"}},
      {"spot_radius_not_a_number",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "radius": "big"}])"),
       {"lights[0].radius", "expected a number"}},
      {"texture_transform_scale_length",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"base_color": {"texture": "t",
                                                        "transform": {"scale": [1, 2, 3]}}}})"),
       {"materials.m.base_color.transform.scale", "expected 2 numbers"}},
      {"texture_transform_unknown_key",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"type": "principled",
                                         "roughness": {"texture": "t",
                                                       "transform": {"rotaton": 1}}}})"),
       {"materials.m.roughness.transform", "unknown key 'rotaton'", "did you mean 'rotation'"}},
      {"texture_transform_huge_offset",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"normal_map": {"texture": "t",
                                                        "transform": {"offset": [0, 1e9]}}}})"),
       {"materials.m.normal_map.transform.offset", "within"}},
      {"texture_transform_not_an_object",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"base_color": {"texture": "t", "transform": 2}}})"),
       {"materials.m.base_color.transform", "expected an object"}},
      {"spot_outer_zero",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "outer_cone_angle_deg": 0}])"),
       {"lights[0].outer_cone_angle_deg", "(0, 90]"}},
      {"spot_zero_direction",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, 0, 0],
                                 "intensity": [1, 1, 1]}])"),
       {"lights[0].direction", "must be non-zero"}},
      {"spot_missing_direction",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "intensity": [1, 1, 1]}])"),
       {"lights[0].direction"}},
      {"spot_negative_intensity",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, -1, 1]}])"),
       {"lights[0]", "light power must be >= 0"}},
      {"spot_unknown_key",
       withCamera(R"("lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "intensity": [1, 1, 1], "cone_angle_deg": 30}])"),
       {"lights[0]", "unknown key 'cone_angle_deg'"}},
      {"disk_has_no_rings",
       withCamera(R"("shapes": [{"type": "disk", "segments": 32, "rings": 8}])"),
       {"shapes[0]", "unknown key 'rings'"}},
      {"unknown_texture_type",
       withCamera(R"("textures": {"t": {"type": "noise"}})"),
       {"textures.t.type", "unknown value 'noise'", "expected one of: image, checker"}},
      {"singular_matrix",
       withCamera(
           R"("shapes": [{"type": "quad", "transform": {"matrix": [0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,1]}}])"),
       {"shapes[0].transform.matrix", "singular"}},
      {"camera_up_parallel",
       R"({"camera": {"position": [0, 5, 0], "look_at": [0, 0, 0]}})",
       {"camera.up", "parallel"}},
      {"uv_set_out_of_range",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"base_color": {"texture": "t", "uv_set": 2}}})"),
       {"materials.m.base_color.uv_set", "must be 0 or 1"}},
      {"ao_mask_unknown_source",
       withCamera(R"("materials": {"m": {"type": "layered", "layers": [{},
                       {"mask": {"type": "ao", "source": "baked"}}]}})"),
       {"materials.m.layers[1].mask.source", "unknown value 'baked'"}},
      {"occlusion_strength_above_one",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"occlusion": {"texture": "t", "strength": 2}}})"),
       {"materials.m.occlusion.strength", "[0, 1]"}},
      {"parallax_not_object",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"type": "principled", "parallax": "t"}})"),
       {"materials.m.parallax", "expected an object"}},
      {"parallax_depth_not_positive",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"parallax": {"texture": "t", "depth": 0}}})"),
       {"materials.m.parallax.depth", "> 0"}},
      {"parallax_unknown_method",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"parallax": {"texture": "t", "method": "steep"}}})"),
       {"materials.m.parallax.method", "unknown value 'steep'"}},
      {"parallax_steps_out_of_range",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"parallax": {"texture": "t", "steps": 0}}})"),
       {"materials.m.parallax.steps", "[1, 4096]"}},
      {"parallax_upsample_out_of_range",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"parallax": {"texture": "t", "upsample": 32}}})"),
       {"materials.m.parallax.upsample", "[1, 16]"}},
      {"parallax_unknown_texture",
       withCamera(R"("materials": {"m": {"type": "layered", "layers": [{}],
                       "parallax": {"texture": "bricks"}}})"),
       {"materials.m.parallax.texture", "unknown texture 'bricks'"}},
      {"parallax_on_emissive",
       withCamera(R"("textures": {"t": {"type": "checker"}},
                     "materials": {"m": {"type": "emissive", "parallax": {"texture": "t"}}})"),
       {"materials.m.parallax", "emissive"}},
      {"root_not_object", "[1, 2, 3]", {"expected an object"}},
  };
}

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, ExitCodeTwoAndAMessageNamingTheFault) {
  const BadScene& bad = GetParam();
  TempDir dir;
  for (const auto& [name, content] : bad.files) dir.write(name, content);
  const std::string scene = dir.write("scene.json", bad.json);
  const CommandResult r = runTessera({"render", scene, "-o", dir.file("out.exr"), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  for (const auto& part : bad.expected)
    EXPECT_NE(r.output.find(part), std::string::npos)
        << "missing '" << part << "' in: " << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Malformed, SceneErrors, ::testing::ValuesIn(badScenes()),
                         [](const ::testing::TestParamInfo<BadScene>& info) {
                           return std::string(info.param.name);
                         });

TEST(SceneErrorsCli, MissingSceneFileIsNamed) {
  const CommandResult r = runTessera({"render", "/nonexistent/scene.json", "--quiet"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.json"), std::string::npos) << r.output;
}

TEST(SceneErrorsCli, UnknownOptionAndBadValues) {
  EXPECT_EQ(runTessera({"render", "--frobnicate"}).exitCode, 2);
  EXPECT_EQ(runTessera({"render", "--spp", "zero"}).exitCode, 2);
  EXPECT_EQ(runTessera({"render", "--resolution", "100"}).exitCode, 2);
  EXPECT_EQ(runTessera({"render", "--resolution", "0x100"}).exitCode, 2);
  EXPECT_EQ(runTessera({"render", "--filter", "gaussian"}).exitCode, 2);
  EXPECT_EQ(runTessera({"bogus"}).exitCode, 2);
  EXPECT_EQ(runTessera({}).exitCode, 2);
}

TEST(SceneErrorsCli, FailedRenderLeavesExistingOutputUntouched) {
  TempDir dir;
  const std::string out = dir.write("out.exr", "precious bytes");
  const std::string scene =
      dir.write("scene.json", withCamera(R"("shapes": [{"type": "mesh", "file": "gone.obj"}])"));
  const CommandResult r = runTessera({"render", scene, "-o", out, "--quiet"});
  EXPECT_EQ(r.exitCode, 2);
  std::ifstream in(out);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "precious bytes");
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(SceneErrorsCli, OutputIntoMissingDirectoryIsAnInputError) {
  TempDir dir;
  const std::string scene = dir.write("scene.json", withCamera(R"("render": {"spp": 1})"));
  const CommandResult r =
      runTessera({"render", scene, "-o", dir.file("no/such/dir/out.exr"), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("output directory"), std::string::npos) << r.output;
}

// A glTF requiring an extension Tessera cannot honour: exit 2, naming the extension and file.
TEST(SceneErrorsCli, GltfRequiringAnUnsupportedExtension) {
  TempDir dir;
  TexturedQuad q;
  q.topLevel = R"("extensionsUsed": ["KHR_materials_sheen"],
                  "extensionsRequired": ["KHR_materials_sheen"])";
  const std::string model = q.write(dir.path(), "sheen", ImageSource::DataUri);
  const std::string scene = dir.write(
      "scene.json", withCamera(R"("shapes": [{"type": "mesh", "file": ")" + model + R"("}])"));
  const CommandResult r = runTessera({"render", scene, "-o", dir.file("out.exr"), "--quiet"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("KHR_materials_sheen"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(model), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tessera::test
