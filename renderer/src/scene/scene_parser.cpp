#include "tessera/renderer/scene/scene_parser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene_texture_sets.h"
#include "tessera/core/error.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/kind_table.h"
#include "tessera/renderer/scene/material_parser.h"
#include "tessera/renderer/scene/scene_limits.h"
#include "tessera/renderer/scene/transform_parser.h"

namespace tessera {

namespace {

constexpr int kMaxResolution = 32768;

struct Parser {
  std::string file;
  std::string baseDir;

  ParseContext context() const { return ParseContext{file, baseDir}; }
  std::string resolve(const std::string& p) const { return context().resolve(p); }

  template <typename T>
  [[noreturn]] void failAt(const std::string& path, const T& message) const {
    throw InputError(file + ": " + pathForMessage(path) + ": " + message);
  }

  CameraDesc camera(JsonObject o) const {
    CameraDesc c;
    o.getChoice("type", "perspective", {"perspective"});
    if (o.has("gltf")) {
      gltfCamera(o, c);
    } else {
      c.position = o.getVec3("position", c.position);
      c.lookAt = o.getVec3("look_at", c.lookAt);
      c.up = o.getVec3("up", c.up);
      requireWithin(o, "position", c.position, kMaxSceneCoordinate);
      requireWithin(o, "look_at", c.lookAt, kMaxSceneCoordinate);
      requireWithin(o, "up", c.up, kMaxSceneCoordinate);
      c.fovYDegrees = o.getFloat("fov_y", c.fovYDegrees);
      if (c.fovYDegrees <= 0.0f || c.fovYDegrees >= 180.0f) o.fail("fov_y", "must be in (0, 180)");
      if (glm::length(c.lookAt - c.position) < 1e-8f) o.fail("look_at", "equals 'position'");
      if (glm::length(glm::cross(c.lookAt - c.position, c.up)) < 1e-8f) {
        o.fail("up", "is parallel to the viewing direction");
      }
    }
    if (o.has("resolution")) {
      const auto r = o.getNumbers("resolution", 2);
      for (int i = 0; i < 2; ++i) {
        // The range first: a double outside int's range has no int to compare with.
        if (!(r[i] >= 1 && r[i] <= kMaxResolution) || r[i] != std::floor(r[i])) {
          o.fail("resolution",
                 "each side must be an integer in 1.." + std::to_string(kMaxResolution));
        }
      }
      c.width = static_cast<int>(r[0]);
      c.height = static_cast<int>(r[1]);
    }
    if (o.has("shift")) {
      const auto s = o.getNumbers("shift", 2);
      for (int i = 0; i < 2; ++i) {
        if (!(std::abs(s[i]) <= kMaxCameraShift)) {
          o.fail("shift", "each component must be within ±" + boundText(kMaxCameraShift));
        }
      }
      c.shift = glm::vec2(static_cast<float>(s[0]), static_cast<float>(s[1]));
    }
    if (o.has("clip")) {
      const auto clip = o.getNumbers("clip", 2);
      if (!(clip[0] >= 0.0 && clip[0] < clip[1] && clip[1] <= kMaxCameraLength)) {
        o.fail("clip",
               "must be [near, far] with 0 <= near < far <= " + boundText(kMaxCameraLength));
      }
      c.clipNear = static_cast<float>(clip[0]);
      c.clipFar = static_cast<float>(clip[1]);
    }
    c.aperture = o.getFloat("aperture", 0.0f);
    c.focusDistance = o.getFloat("focus_distance", 0.0f);
    if (c.aperture < 0.0f || c.aperture > kMaxCameraLength)
      o.fail("aperture", "must be in 0.." + boundText(kMaxCameraLength));
    if (c.focusDistance < 0.0f || c.focusDistance > kMaxCameraLength)
      o.fail("focus_distance", "must be in 0.." + boundText(kMaxCameraLength));
    o.finish();
    return c;
  }

  // "gltf" (+ "camera": a name or an index): the file's camera places the view; the keys that
  // would place it too are refused rather than silently ignored.
  void gltfCamera(JsonObject& o, CameraDesc& c) const {
    for (const char* key : {"position", "look_at", "up", "fov_y"}) {
      if (o.has(key)) o.fail(key, "not allowed with \"gltf\" (the file's camera places the view)");
    }
    c.gltfFile = resolve(requireFileName(o, "gltf"));
    if (!o.has("camera")) return;
    const nlohmann::json& v = o.raw("camera");
    if (v.is_string() && !v.get<std::string>().empty()) {
      c.gltfCamera = v.get<std::string>();
    } else if (v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() < 1 << 30) {
      c.gltfCameraIndex = static_cast<int>(v.get<long long>());
    } else {
      o.fail("camera", "expected a camera name or a non-negative camera index");
    }
  }

  RenderSettings render(JsonObject o) const {
    RenderSettings r;
    r.spp = o.getInt("spp", r.spp);
    r.maxDepth = o.getInt("max_depth", r.maxDepth);
    if (o.has("seed")) r.seed = seed(o);
    r.threads = o.getInt("threads", r.threads);
    r.shadows = o.getBool("shadows", r.shadows);
    r.bendNormals = o.getBool("bend_normals", r.bendNormals);
    r.bumpShadowing = o.getBool("bump_shadowing", r.bumpShadowing);
    if (o.has("sampler")) {
      const std::string name = o.getString("sampler", "");
      if (!parseSamplerKind(name, r.sampler))
        o.fail("sampler", "unknown sampler '" + excerptForMessage(name) + "' (expected " +
                              samplerKindNames() + ")");
    }
    if (o.has("region")) r.region = region(o);
    const int cacheMb = o.getInt("texture_cache_mb", 0);
    if (cacheMb < 0 || cacheMb > 1 << 20) o.fail("texture_cache_mb", "must be in 0..1048576");
    r.textureCacheBytes = static_cast<std::uint64_t>(cacheMb) << 20;
    if (r.spp < 1 || r.spp > 1 << 20) o.fail("spp", "must be in 1..1048576");
    if (r.maxDepth < 1 || r.maxDepth > 1024) o.fail("max_depth", "must be in 1..1024");
    if (r.threads < 0 || r.threads > kMaxThreads)
      o.fail("threads", "must be in 0.." + std::to_string(kMaxThreads) + " (0 = all cores)");
    o.finish();
    return r;
  }

  // "region": [x0, y0, x1, y1], integer pixels, half-open, origin top-left; not empty. Whether
  // it lies inside the frame is checked once the camera is parsed too (parseScene).
  static PixelRect region(JsonObject& o) {
    const auto v = o.getNumbers("region", 4);
    for (double c : v) {
      if (!(c >= 0 && c <= kMaxResolution) || c != std::floor(c)) {
        o.fail("region", "expected [x0, y0, x1, y1], each an integer pixel coordinate in 0.." +
                             std::to_string(kMaxResolution));
      }
    }
    const PixelRect r{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                      static_cast<int>(v[3])};
    if (r.empty())
      o.fail("region", "the region " + rectText(r) + " is empty (expected x0 < x1 and y0 < y1)");
    return r;
  }

  // "seed": an integer in 0..2^64-1. An unsigned literal is taken exactly; any other number
  // is range-checked as a double before the conversion.
  static uint64_t seed(JsonObject& o) {
    const nlohmann::json& v = o.raw("seed");
    if (v.is_number_unsigned()) return v.get<uint64_t>();
    const double d = o.getNumber("seed", 0.0);
    if (!(d >= 0 && d < 18446744073709551616.0) || d != std::floor(d))
      o.fail("seed", "must be an integer in 0..18446744073709551615");
    return static_cast<uint64_t>(d);
  }

  OutputSettings output(JsonObject o) const {
    OutputSettings out;
    if (o.has("path")) out.path = resolve(requireFileName(o, "path"));
    if (o.has("aovs")) {
      const auto& a = o.raw("aovs");
      if (!a.is_array() || a.empty()) o.fail("aovs", "expected a non-empty array of layer names");
      out.aovs.clear();
      const std::vector<std::string> allowed = outputLayerNames();  // render/aov.h
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string p = o.childPath("aovs") + "[" + std::to_string(i) + "]";
        if (!a[i].is_string()) failAt(p, "expected a string");
        const std::string name = a[i].get<std::string>();
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
          std::string list;
          for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
          failAt(p, "unknown AOV '" + excerptForMessage(name) + "'; expected one of: " + list);
        }
        if (std::find(out.aovs.begin(), out.aovs.end(), name) == out.aovs.end()) {
          out.aovs.push_back(name);
        }
      }
    }
    out.half = o.getBool("half", false);
    o.finish();
    return out;
  }

  tex::WrapMode wrap(JsonObject& o) const {
    const std::string w = o.getChoice("wrap", "repeat", {"repeat", "clamp", "mirror", "black"});
    if (w == "clamp") return tex::WrapMode::Clamp;
    if (w == "mirror") return tex::WrapMode::Mirror;
    if (w == "black") return tex::WrapMode::Black;
    return tex::WrapMode::Repeat;
  }

  TextureDecl texture(const std::string& name, JsonObject o) const {
    TextureDecl t;
    t.name = name;
    t.jsonPath = o.path();
    t.source = KindTable<TextureSource>::parse(o, std::string(ImageTexture::kType), context());
    t.desc.wrapU = t.desc.wrapV = wrap(o);
    if (o.has("filter")) {
      t.filter = o.requireString("filter");
      tex::FilterMode mode;
      if (!tex::parseFilterMode(t.filter, mode))
        o.fail("filter", "unknown filter '" + excerptForMessage(t.filter) + "'");
    }
    o.finish();
    return t;
  }

  ShapeDecl shape(JsonObject o, const std::vector<Material>& materials) const {
    ShapeDecl s;
    s.jsonPath = o.path();
    s.source = KindTable<ShapeSource>::parse(o, "", context());
    s.name = o.getString("name", "");
    if (o.has("material")) {
      s.material = o.requireString("material");
      requireMaterial(o, "material", s.material, materials);
    }
    s.flipNormals = o.getBool("flip_normals", false);
    meshFileOptions(o, s, materials);
    subdivision(o, s);
    if (o.has("transform")) {
      JsonObject t = o.getObject("transform");
      s.transform = parseTransform(t);
    }
    o.finish();
    return s;
  }

  // A scene material name that must exist (else an error at `key` with a suggestion).
  void requireMaterial(JsonObject& o, const std::string& key, const std::string& name,
                       const std::vector<Material>& materials) const {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    if (std::find(names.begin(), names.end(), name) != names.end()) return;
    std::string message = "unknown material '" + excerptForMessage(name) + "'";
    const std::string sug = closestMatch(name, names);
    if (!sug.empty()) message += " (did you mean '" + excerptForMessage(sug) + "'?)";
    o.fail(key, message);
  }

  // "materials" (file material name -> scene material) and "import_lights" of a mesh file.
  void meshFileOptions(JsonObject& o, ShapeDecl& s, const std::vector<Material>& materials) const {
    const auto* mesh = std::get_if<MeshFile>(&s.source);
    if (o.has("materials")) {
      if (!mesh) o.fail("materials", "only mesh shapes have file materials to replace");
      if (!s.material.empty()) o.fail("materials", "not allowed with \"material\"");
      JsonObject table = o.getObject("materials");
      const auto& raw = o.raw("materials");
      for (auto it = raw.begin(); it != raw.end(); ++it) {
        if (!it.value().is_string()) table.fail(it.key(), "expected the name of a scene material");
        const std::string target = it.value().get<std::string>();
        requireMaterial(table, it.key(), target, materials);
        s.materialOverrides.emplace_back(it.key(), target);
      }
    }
    s.importLights = o.getBool("import_lights", false);
    if (s.importLights) {
      const std::string ext = mesh ? std::filesystem::path(mesh->file).extension().string() : "";
      if (ext != ".gltf" && ext != ".glb" && ext != ".GLTF" && ext != ".GLB")
        o.fail("import_lights", "only glTF (.gltf, .glb) mesh shapes have lights");
    }
  }

  // "subdivision" and "displacement" (docs/scene-format.md, "Subdivision and displacement").
  void subdivision(JsonObject& o, ShapeDecl& s) const {
    const bool builtin = isBuiltinSubdivision(s.source);
    s.subdivided = builtin || o.has("subdivision");
    if (builtin) s.subdivision.level = 3;
    if (o.has("subdivision")) {
      if (!std::holds_alternative<MeshFile>(s.source) && !builtin)
        o.fail("subdivision", "only mesh and subdiv-* shapes can be subdivided");
      JsonObject d = o.getObject("subdivision");
      const std::string scheme =
          d.getChoice("scheme", "catmull-clark", {"catmull-clark", "loop", "bilinear"});
      parseSubdivisionScheme(scheme, s.subdivision.scheme);
      s.subdivision.level = d.getInt("level", s.subdivision.level);
      if (d.has("max_edge_pixels")) {
        s.subdivision.adaptive = true;
        s.subdivision.maxEdgePixels = d.getFloat("max_edge_pixels", 1.0);
        if (!(s.subdivision.maxEdgePixels > 0.0f)) d.fail("max_edge_pixels", "must be > 0");
      }
      s.subdivision.maxLevel = d.getInt("max_level", s.subdivision.maxLevel);
      const double budget =
          d.getNumber("triangle_budget", static_cast<double>(s.subdivision.triangleBudget));
      if (budget < 1 || budget > 2e9) d.fail("triangle_budget", "must be in 1..2e9");
      s.subdivision.triangleBudget = static_cast<std::size_t>(budget);
      if (s.subdivision.level < 0 || s.subdivision.level > 12) d.fail("level", "must be in 0..12");
      if (s.subdivision.maxLevel < 0 || s.subdivision.maxLevel > 12)
        d.fail("max_level", "must be in 0..12");
      d.finish();
    }
    if (!o.has("displacement")) return;
    if (!s.subdivided) o.fail("displacement", "needs a subdivided shape (add \"subdivision\")");
    const auto& arr = o.raw("displacement");
    if (!arr.is_array()) o.fail("displacement", "expected an array of layers");
    if (arr.size() > 5)
      o.fail("displacement", "at most 5 layers, got " + std::to_string(arr.size()));
    for (std::size_t i = 0; i < arr.size(); ++i) {
      JsonObject l(arr[i], o.childPath("displacement") + "[" + std::to_string(i) + "]", file);
      DisplacementDecl d;
      d.texture = l.requireString("texture");
      const std::string channel = l.getString("channel", "r");
      const std::string names = "rgba";
      if (channel.size() != 1 || names.find(channel[0]) == std::string::npos)
        l.fail("channel", "expected r, g, b or a");
      d.channel = static_cast<int>(names.find(channel[0]));
      d.scale = l.getFloat("scale", 1.0);
      d.midlevel = l.getFloat("midlevel", 0.5);
      l.finish();
      s.displacement.push_back(d);
    }
  }

  LightDecl light(JsonObject o) const {
    LightDecl l;
    l.jsonPath = o.path();
    l.kind = KindTable<LightKind>::parse(o, "", context());
    o.finish();
    return l;
  }

  template <typename F>
  void eachNamed(JsonObject& root, const std::string& key, F&& f) const {
    if (!root.has(key)) return;
    JsonObject table = root.getObject(key);
    const auto& raw = root.raw(key);
    for (auto it = raw.begin(); it != raw.end(); ++it) {
      if (it.key().empty()) table.fail("", "names must be non-empty");
      f(it.key(), JsonObject(it.value(), table.childPath(it.key()), file));
    }
  }

  template <typename F>
  void eachListed(JsonObject& root, const std::string& key, F&& f) const {
    if (!root.has(key)) return;
    const auto& arr = root.raw(key);
    if (!arr.is_array()) root.fail(key, std::string("expected an array, got ") + arr.type_name());
    for (std::size_t i = 0; i < arr.size(); ++i) {
      f(JsonObject(arr[i], key + "[" + std::to_string(i) + "]", file));
    }
  }
};

}  // namespace

// The top-level "decals" list (scene/decal.h), after the shapes their "targets" name.
static void parseDecals(JsonObject& root, const std::vector<std::string>& textureNames,
                        SceneDesc& s) {
  const auto& list = root.raw("decals");
  if (!list.is_array()) root.fail("decals", "expected an array of decals");
  std::vector<std::string> shapeNames;
  for (const ShapeDecl& shape : s.shapes)
    if (!shape.name.empty()) shapeNames.push_back(shape.name);
  for (std::size_t i = 0; i < list.size(); ++i) {
    s.decals.push_back(parseDecal(list[i], "decals[" + std::to_string(i) + "]", textureNames,
                                  shapeNames, s.fileName));
  }
}

SceneDesc parseScene(const nlohmann::json& json, const std::string& fileName,
                     const std::string& baseDir) {
  Parser p{fileName, baseDir};
  SceneDesc s;
  s.fileName = fileName;
  s.baseDir = baseDir;
  JsonObject root(json, "", fileName);
  if (root.has("camera")) s.camera = p.camera(root.getObject("camera"));
  if (root.has("render")) s.render = p.render(root.getObject("render"));
  if (root.has("output")) s.output = p.output(root.getObject("output"));
  p.eachNamed(root, "textures", [&](const std::string& n, JsonObject o) {
    s.textures.push_back(p.texture(n, std::move(o)));
  });
  const SceneTextureSets sets =
      json.is_object() && json.contains("materials")
          ? declareTextureSets(json.at("materials"), p.context(), s.textures)
          : SceneTextureSets{};
  std::vector<std::string> textureNames;
  for (const auto& t : s.textures) textureNames.push_back(t.name);
  p.eachNamed(root, "materials", [&](const std::string& n, JsonObject o) {
    s.materials.push_back(parseMaterial(n, std::move(o), textureNames, fileName, &sets));
  });
  p.eachListed(root, "shapes",
               [&](JsonObject o) { s.shapes.push_back(p.shape(std::move(o), s.materials)); });
  p.eachListed(root, "lights", [&](JsonObject o) { s.lights.push_back(p.light(std::move(o))); });
  if (root.has("decals")) parseDecals(root, textureNames, s);
  root.finish();
  if (s.render.region) {
    checkRegionInFrame(*s.render.region, s.camera.width, s.camera.height,
                       fileName + ": render.region", "camera.resolution");
  }
  int environments = 0;
  for (const auto& l : s.lights)
    environments += std::holds_alternative<EnvironmentLightDesc>(l.kind);
  if (environments > 1) throw InputError(fileName + ": lights: at most one environment light");
  return s;
}

SceneDesc parseSceneFile(const std::string& path) {
  const nlohmann::json json = parseJsonFile(path);
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parseScene(json, path, dir);
}

}  // namespace tessera
