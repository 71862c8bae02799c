// Parsing and validation of each texture source (texture_types.h).
#include "tessera/renderer/scene/texture_types.h"
#include "tessera/renderer/scene/scene_limits.h"

#include <filesystem>
#include <string>
#include <vector>

#include "tessera/renderer/scene/json_reader.h"

namespace tessera {

namespace {

// "encoding": a codec name, or an object with the codec and which of its maps the texture is.
tex::TextureEncoding parseEncoding(JsonObject& o) {
  const nlohmann::json& raw = o.raw("encoding");
  std::vector<std::string> names;
  for (const tex::MapCodecInfo& info : tex::kMapCodecTable) names.push_back(info.name);
  tex::TextureEncoding e;
  const auto codecOf = [&](JsonObject& owner, const std::string& key) {
    return *tex::parseMapCodec(owner.getChoice(key, "", names));
  };
  if (raw.is_string()) {
    e.codec = codecOf(o, "encoding");
    if (e.codec == tex::MapCodec::Pack44)
      o.fail("encoding",
             "pack44 holds two maps: give {\"codec\": \"pack44\", \"nibble\": "
             "\"high\" or \"low\"}");
    return e;
  }
  if (!raw.is_object()) o.fail("encoding", "must be a codec name or an object");
  JsonObject eo = o.getObject("encoding");
  if (!eo.has("codec")) eo.fail("codec", "is required (" + tex::mapCodecNames() + ")");
  e.codec = codecOf(eo, "codec");
  if (e.codec == tex::MapCodec::Pack44) {
    if (!eo.has("nibble")) eo.fail("nibble", "is required for pack44: high or low");
    e.map = eo.getChoice("nibble", "high", {"high", "low"}) == "high" ? 0 : 1;
  } else if (e.codec == tex::MapCodec::Orm && eo.has("map")) {
    const std::string m = eo.getChoice("map", "occlusion", {"occlusion", "roughness", "metal"});
    e.map = m == "occlusion" ? 0 : m == "roughness" ? 1 : 2;
  }
  eo.finish();
  return e;
}

}  // namespace

ImageTexture ImageTexture::parse(JsonObject& o, const ParseContext& context) {
  ImageTexture t;
  t.file = context.resolve(requireFileName(o, "file"));
  const std::string ext = std::filesystem::path(t.file).extension().string();
  const bool floatFormat = ext == ".exr" || ext == ".hdr" || ext == ".EXR" || ext == ".HDR";
  const std::string cs =
      o.getChoice("color_space", floatFormat ? "linear" : "srgb", {"srgb", "linear"});
  t.colorSpace = cs == "srgb" ? tex::ColorSpace::Srgb : tex::ColorSpace::Linear;
  if (o.has("encoding")) t.encoding = parseEncoding(o);
  return t;
}

CheckerTexture CheckerTexture::parse(JsonObject& o, const ParseContext&) {
  CheckerTexture t;
  t.color0 = o.getVec3("color0", t.color0);
  t.color1 = o.getVec3("color1", t.color1);
  t.checks = o.getInt("checks", t.checks);
  t.resolution = o.getInt("resolution", t.resolution);
  if (t.checks < 1 || t.checks > 4096) o.fail("checks", "must be in 1..4096");
  if (t.resolution < 2 || t.resolution > 8192) o.fail("resolution", "must be in 2..8192");
  return t;
}

}  // namespace tessera
