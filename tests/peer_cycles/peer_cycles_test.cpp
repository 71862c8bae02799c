// Peer test against Blender Cycles (label: peer-cycles). Each test model (a glTF built here)
// stands on a floor, lit by a sun and a uniform sky (and sometimes a point light or its own
// emission), and is rendered by Tessera (`tessera render`) and by Cycles (Debian's blender
// running tests/peer_cycles/render_cycles.py, which imports the same files with Blender's own
// glTF importer and reads the camera and lights from the same scene JSON). docs/peer-cycles.md
// says what is compared and why:
// - regions where both renderers evaluate the same model must agree within noise: the mean of
//   the per-pixel differences is within 4 standard errors of zero, per channel (pixels are
//   independent estimates in both renderers, so the spread of the differences gives the
//   standard error). These are the sky seen directly, the Lambertian floor (a Tessera
//   `diffuse` material, a Cycles Diffuse BSDF of roughness 0) away from the glTF objects,
//   whose light it would otherwise receive, and every pixel of the control model whose sphere
//   is Lambertian in both;
// - the glTF materials (Tessera's principled model, the glTF specification's BRDF, vs Cycles'
//   Principled BSDF, whose diffuse lobe is Disney's retro-reflective one and whose specular
//   lobe is added without taking energy from the diffuse) are compared through the image's
//   mean colour, which must agree within a few percent per channel; the object region's
//   difference is printed.
#include "peer_harness.h"

namespace tessera::test {
namespace {

// Control: the sphere is Lambertian in both renderers, so every pixel must agree within
// noise — camera, glTF geometry, sun, sky and bounces, without the BSDF models' differences.
TEST(PeerCycles, LambertControl) {
  PeerCase c;
  c.name = "lambert";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.lights = std::string(kSun) + "," + kSky;
  c.lambertOverride = "[0.8, 0.35, 0.2]";
  c.floorClearance = 0.0f;
  runPeer(c);
}

// (a) The glTF's own material: a rough dielectric (metallic 0, roughness 1), orange.
TEST(PeerCycles, DiffuseSphere) {
  PeerCase c;
  c.name = "diffuse";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {kOrange};
  c.lights = std::string(kSun) + "," + kSky;
  runPeer(c);
}

// (b) A rough gold metal (metallic 1, roughness 0.3) and a blue dielectric (roughness 0.5),
// with a point light as well.
TEST(PeerCycles, MetalAndRoughDielectric) {
  PeerCase c;
  c.name = "metal";
  c.addSphere({-0.6f, 0.5f, 0}, 0.5f, 0);
  c.addSphere({0.6f, 0.5f, 0}, 0.5f, 1);
  c.model.materials = {
      R"({"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.7, 0.35, 1],
          "metallicFactor": 1, "roughnessFactor": 0.3}})",
      R"({"name": "blue", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.35, 0.8, 1],
          "metallicFactor": 0, "roughnessFactor": 0.5}})"};
  c.lights = std::string(kSun) + "," + kSky +
             R"(, {"type": "point", "position": [1.5, 2.0, 2.0], "intensity": [3, 3, 3]})";
  runPeer(c);
}

// (c) A base colour texture (an embedded PNG, sRGB) times the factor, metallic 0 roughness 0.6.
// Nearest-texel lookups in both renderers (the glTF sampler's NEAREST filters, which Blender's
// importer turns into 'Closest' interpolation, and Tessera's `--filter point`): Cycles
// interpolates 8-bit sRGB images before decoding them to linear, Tessera after, so their
// bilinear blends between texels of different colours differ (by 30 % in red on this checker).
TEST(PeerCycles, TexturedBaseColour) {
  TempDir tmp;
  PeerCase c;
  c.name = "textured";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool odd = (x + y) % 2 != 0;
      rgb.insert(rgb.end(), {static_cast<unsigned char>(odd ? 230 : 40),
                             static_cast<unsigned char>(odd ? 200 : 120),
                             static_cast<unsigned char>(odd ? 60 : 180)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "checker", "pbrMetallicRoughness": {
      "baseColorFactor": [1, 0.9, 0.9, 1], "baseColorTexture": {"index": 0},
      "metallicFactor": 0, "roughnessFactor": 0.6}})"};
  c.lights = std::string(kSun) + "," + kSky;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (e) A metallic-roughness texture (linear: B metallic, G roughness) in vertical stripes of
// gold metal at roughness 0.3 and dielectric at roughness 0.7, nearest-texel as in (c).
TEST(PeerCycles, MetallicRoughnessTexture) {
  TempDir tmp;
  PeerCase c;
  c.name = "mr-tex";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool metal = x % 2 == 0;
      rgb.insert(rgb.end(), {0, static_cast<unsigned char>(metal ? 77 : 179),
                             static_cast<unsigned char>(metal ? 255 : 0)});
    }
  }
  c.model.images = {pngBytes(tmp, 8, 8, rgb)};
  c.model.samplers = {R"({"magFilter": 9728, "minFilter": 9728})"};
  c.model.textures = {R"({"source": 0, "sampler": 0})"};
  c.model.materials = {R"({"name": "striped", "pbrMetallicRoughness": {
      "baseColorFactor": [0.9, 0.6, 0.3, 1], "metallicRoughnessTexture": {"index": 0}}})"};
  c.lights = std::string(kSun) + "," + kSky;
  c.tesseraOptions = {"--filter", "point"};
  runPeer(c);
}

// (d) Emission (emissiveFactor x KHR_materials_emissive_strength) lighting the floor under a
// dim sky; the emitter's base colour is black, so its BSDFs barely matter and the whole floor
// is compared: next-event estimation towards emissive triangles against Cycles' light sampling.
TEST(PeerCycles, Emissive) {
  PeerCase c;
  c.name = "emissive";
  c.addSphere({0, 0.55f, 0}, 0.55f, 0);
  c.model.materials = {R"({"name": "lamp", "pbrMetallicRoughness": {
      "baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 1},
      "emissiveFactor": [1, 0.5, 0.2],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3}}})"};
  c.model.extensionsUsed = {"KHR_materials_emissive_strength"};
  c.lights = R"({"type": "environment", "radiance": [0.05, 0.06, 0.08]})";
  c.floorClearance = 0.0f;
  runPeer(c);
}

}  // namespace
}  // namespace tessera::test
