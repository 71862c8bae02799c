// Parsing and validation of each texture source (texture_types.h).
#include "tessera/renderer/scene/texture_types.h"
#include "tessera/renderer/scene/scene_limits.h"

#include <filesystem>

namespace tessera {

ImageTexture ImageTexture::parse(JsonObject& o, const ParseContext& context) {
  ImageTexture t;
  t.file = context.resolve(requireFileName(o, "file"));
  const std::string ext = std::filesystem::path(t.file).extension().string();
  const bool floatFormat = ext == ".exr" || ext == ".hdr" || ext == ".EXR" || ext == ".HDR";
  const std::string cs =
      o.getChoice("color_space", floatFormat ? "linear" : "srgb", {"srgb", "linear"});
  t.colorSpace = cs == "srgb" ? tex::ColorSpace::Srgb : tex::ColorSpace::Linear;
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
