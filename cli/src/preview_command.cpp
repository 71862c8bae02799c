// `tessera preview SCENE.json -o preview.png|exr`: a rasterized first-hit image of a scene
// (tessera::raster, either traversal) with the render command's camera, resolution and AOV
// layout. Shading: the renderer's own surface evaluation (shadeSurface: texture lookups with
// the rasterizer's analytic footprints, normal maps, layer masks and blends; no ambient-occlusion
// rays), its BSDF albedo (the albedo AOV's mat::albedoOf) times an unshadowed N.L from the
// scene's lights and emitters, plus an ambient term.
#include "tessera/cli/preview_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <variant>

#include "preview_gbuffer.h"
#include "tessera/cli/cli_args.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/render/surface_hit.h"
#include "tessera/renderer/scene/gltf_scene_import.h"
#include "tessera/renderer/scene/scene_limits.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {

namespace {

struct PreviewOptions {
  std::string scenePath, output;
  PreviewTraversal traversal = PreviewTraversal::ConstantDepth;
  std::vector<std::string> aovs;  // empty: beauty, albedo, normal, depth
  float ambient = 0.05f;
  bool quiet = false;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    if (comma > start) out.push_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

PreviewOptions parsePreviewOptions(const std::vector<std::string>& args) {
  PreviewOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "-o" || a == "--output") {
      o.output = value();
    } else if (a == "--raster") {
      const std::string v = value();
      if (!parsePreviewTraversal(v, o.traversal))
        throw InputError("--raster: expected scanline or constant-depth, got '" +
                         excerptForMessage(v) + "'");
    } else if (a == "--aov" || a == "--aovs") {
      for (const std::string& name : splitList(value())) {
        if (name != "beauty" && name != "albedo" && name != "normal" && name != "depth")
          throw InputError(a + ": the preview writes beauty, albedo, normal and depth, not '" +
                           excerptForMessage(name) + "'");
        o.aovs.push_back(name);
      }
    } else if (a == "--ambient") {
      o.ambient = std::stof(value());
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option '" + excerptForMessage(a) + "' (tessera preview --help)");
    } else if (o.scenePath.empty()) {
      o.scenePath = a;
    } else {
      throw InputError("more than one scene given");
    }
  }
  if (o.scenePath.empty()) throw InputError("tessera preview: no scene given");
  if (o.output.empty()) throw InputError("tessera preview: no output given (-o FILE)");
  if (o.aovs.empty()) o.aovs = {"beauty", "albedo", "normal", "depth"};
  return o;
}

SceneDesc loadPreviewDesc(const std::string& path) {
  std::error_code ec;
  if (path.size() > kMaxPathBytes || !std::filesystem::exists(path, ec))
    throw InputError(excerptForMessage(path) + ": scene file not found");
  if (isGltfPath(path)) return gltfViewerScene(path);
  return parseSceneFile(path);
}

// Irradiance-like light arriving at p with normal n from the scene's lights and emitters,
// without shadows: sum of E cos; the environment adds its radiance (a constant one, or the
// image's mean times the multiplier) as uniform light over the hemisphere (pi L cos-weighted,
// divided by pi for the albedo's Lambert factor: L).
glm::vec3 lightAt(const Scene& scene, const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 e(0.0f);
  for (const LightDecl& decl : scene.lights) {
    std::visit(
        [&](const auto& l) {
          using L = std::decay_t<decltype(l)>;
          if constexpr (std::is_same_v<L, PointLight> || std::is_same_v<L, SpotLight>) {
            const glm::vec3 d = l.position - p;
            const float d2 = glm::dot(d, d);
            if (d2 <= 0.0f) return;
            const glm::vec3 wi = d / std::sqrt(d2);
            float falloff = 1.0f;
            if constexpr (std::is_same_v<L, SpotLight>) {
              const float t = std::clamp(
                  -glm::dot(wi, l.direction) * l.angleScale() + l.angleOffset(), 0.0f, 1.0f);
              falloff = t * t;
            }
            e += l.intensity * (falloff * std::max(0.0f, glm::dot(n, wi)) / d2);
          } else if constexpr (std::is_same_v<L, DirectionalLight>) {
            e += l.irradiance * std::max(0.0f, -glm::dot(n, l.direction));
          } else {
            glm::vec3 radiance = l.radiance;
            if (scene.environmentMap) {
              const tex::Texture& m = *scene.environmentMap;
              const tex::Rgba mean = m.texel(m.levelCount() - 1, 0, 0);
              radiance *= glm::vec3(mean.r, mean.g, mean.b);
            }
            e += radiance * kPi;
          }
        },
        decl.kind);
  }
  for (const AreaEmitter& a : scene.emitters) {  // each emissive triangle as a point at its centre
    const glm::vec3 c = a.p0 + (a.e1 + a.e2) * (1.0f / 3.0f);
    const glm::vec3 d = c - p;
    const float d2 = glm::dot(d, d);
    if (d2 <= 0.0f) continue;
    const glm::vec3 wi = d / std::sqrt(d2);
    const float cosLight = std::max(0.0f, -glm::dot(a.normal, wi));
    e += a.emission * (a.area * cosLight * std::max(0.0f, glm::dot(n, wi)) / d2);
  }
  return e * (1.0f / kPi);
}

// The first hit of pixel i shaded into the film: albedo, normal, depth and the beauty.
void shadePixel(const Scene& scene, const PreviewView& view, const PixelHit& px,
                const std::vector<std::optional<mat::Bsdf>>& constant, float ambient, Film& film,
                std::size_t i) {
  RayHit rh;
  rh.t = px.depth;
  rh.shape = px.shape;
  rh.triangle = px.triangle;
  rh.instance = px.instance;
  rh.b1 = px.b1;
  rh.b2 = px.b2;
  const SurfaceHit hit = makeSurfaceHit(scene, rh);
  const Material& material = scene.materials[hit.material];
  const glm::vec3 wo = glm::normalize(glm::vec3(view.eye) - hit.position);
  const bool flip = glm::dot(hit.geometricNormal, wo) < 0.0f && !material.transmissive;
  const glm::vec3 ng = flip ? -hit.geometricNormal : hit.geometricNormal;
  const glm::vec3 ns = flip ? -hit.shadingNormal : hit.shadingNormal;
  ShadedSurface s;
  if (constant[hit.material]) {
    s = shadeConstant(*constant[hit.material], hit.vertexColor, ns);
  } else {
    // The footprint: dp/dx, dp/dy by the chain rule through the exact barycentric derivatives
    // (mesh corner order), then the renderer's attribute differentials on that triangle.
    const Shape& shape = scene.shapes[hit.shape];
    const glm::uvec3 c = shape.mesh.triangles[hit.triangle];
    const MeshPlacement* place = hit.instance >= 0 ? &shape.instances[hit.instance] : nullptr;
    auto corner = [&](unsigned k) {
      return place ? place->point(shape.mesh.positions[k]) : shape.mesh.positions[k];
    };
    const glm::vec3 p0 = corner(c.x), e1 = corner(c.y) - p0, e2 = corner(c.z) - p0;
    const glm::vec3 dpdx = e1 * px.db1.x + e2 * px.db2.x, dpdy = e1 * px.db1.y + e2 * px.db2.y;
    const HitTriangle tri = hitTriangle(scene, hit);
    const glm::vec3 n =
        tri.hasNormals() ? tri.interpolatedNormal(hit.barycentrics) : hit.shadingNormal;
    const SurfaceDifferentials sd = attributeDifferentials(tri, dpdx, dpdy, n);
    const ShadingContext ctx{scene,   hit, ns,
                             ng,      &sd, nullptr,
                             nullptr, {},  material.parallax.active() ? wo : glm::vec3(0.0f)};
    s = shadeSurface(material, ctx);
  }
  const glm::vec3 albedo = mat::albedoOf(s.bsdf);
  const glm::vec3 facing = glm::dot(s.normal, wo) >= 0.0f ? s.normal : -s.normal;
  film.beauty[i] = albedo * (lightAt(scene, hit.position, facing) + ambient) + material.emission;
  film.setVec3(Aov::Albedo, i, albedo);
  film.setVec3(Aov::Normal, i, s.normal);
  film.plane(Aov::Depth)[i] = px.depth;
}

}  // namespace

Film renderPreview(const Scene& scene, PreviewTraversal traversal, float ambient,
                   raster::OpCounters* counters) {
  const PreviewView view = previewView(scene);
  const PreviewGBuffer g = rasterizeScene(scene, view, traversal);
  if (counters) *counters += g.counters;
  std::vector<std::optional<mat::Bsdf>> constant(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    mat::Bsdf b;
    if (constantBsdf(scene.materials[m], b)) constant[m] = b;
  }
  Film film(view.viewport.width, view.viewport.height);
  for (std::size_t i = 0; i < g.hits.size(); ++i)
    if (g.hits[i].shape >= 0) shadePixel(scene, view, g.hits[i], constant, ambient, film, i);
  return film;
}

void printPreviewUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: tessera preview SCENE.json -o OUT.png|OUT.exr [options]\n"
      "  A rasterized first-hit image (no path tracing): the camera and resolution of\n"
      "  `tessera render`, base colour x unshadowed N.L of the scene's lights + ambient.\n"
      "  --raster MODE        scanline (a division per pixel) or constant-depth (the\n"
      "                       default: a division per line of constant depth)\n"
      "  --aov LIST           EXR layers, comma-separated, of beauty, albedo, normal, depth\n"
      "                       (default: all four)\n"
      "  --ambient A          ambient light added to the lights' N.L (default 0.05)\n"
      "  -q, --quiet          no statistics line\n");
}

int runPreviewCommand(const std::vector<std::string>& args) {
  if (asksForHelp(args)) {
    printPreviewUsage(stdout);
    return 0;
  }
  const PreviewOptions o = parsePreviewOptions(args);
  applyMemoryLimit(std::nullopt);
  // An EXR is written by OpenEXR; only other formats need OpenImageIO (loaded on first use).
  const bool exr = extensionOf(o.output) == ".exr";
  if (exr) {
    checkOutputPath(o.output);
  } else {
    checkImageOutputPath(o.output);
  }
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = buildScene(loadPreviewDesc(o.scenePath), tex::FilterOptions{});
  const auto built = std::chrono::steady_clock::now();
  raster::OpCounters c;
  const Film film = renderPreview(scene, o.traversal, o.ambient, &c);
  const auto shaded = std::chrono::steady_clock::now();
  if (exr) {
    writeExr(o.output, film, o.aovs, scene.output.half);
  } else {
    writePreviewPng(o.output, film);
  }
  if (!o.quiet) {
    auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    std::fprintf(stderr,
                 "preview %dx%d (%s): %llu pixels written, %llu divisions over %llu lines; load "
                 "%.1f ms, raster and shade %.1f ms\n",
                 film.width, film.height,
                 o.traversal == PreviewTraversal::Scanline ? "scanline" : "constant-depth",
                 static_cast<unsigned long long>(c.pixelsWritten),
                 static_cast<unsigned long long>(c.divisions),
                 static_cast<unsigned long long>(c.linesWalked), ms(start, built),
                 ms(built, shaded));
  }
  return 0;
}

}  // namespace tessera
