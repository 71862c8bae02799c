// Where a texture's pixels come from (docs/scene-format.md, "textures"): one struct per JSON
// `type`, with its parameters and its parse + validation. The common keys (wrap, filter) stay
// in TextureDecl (scene_desc.h); the builder (scene_builder.cpp) loads or rasterises each.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "tessera/renderer/scene/kind_table.h"
#include "tessera/texturing/map_codec.h"
#include "tessera/texturing/texture.h"

namespace tessera {

// "image" (the default type): an image file, mip-mapped at load.
struct ImageTexture {
  static constexpr std::string_view kType = "image";
  std::string file;  // "file", required: resolved path
  // "color_space": "srgb" | "linear"; default linear for .exr/.hdr, else srgb.
  tex::ColorSpace colorSpace = tex::ColorSpace::Srgb;
  // "encoding": a map codec's file (tessera/texturing/map_codec.h), decoded at load: a codec name
  // or {"codec", "nibble": "high"|"low" (pack44, required), "map": "occlusion"|"roughness"|
  // "metal" (orm, optional: the RGB texture without it)}. Encoded normals, pack44 and orm are
  // data (linear whatever color_space says); ycbcr420's parameters are in its file.
  std::optional<tex::TextureEncoding> encoding;

  static ImageTexture parse(JsonObject& o, const ParseContext& context);
};

// "checker": a procedural checkerboard over the unit UV square, rasterised at load (linear).
struct CheckerTexture {
  static constexpr std::string_view kType = "checker";
  glm::vec3 color0{0.1f}, color1{0.9f};  // "color0", "color1": the two colours
  int checks = 8;                        // "checks", 1..4096: checks per side
  int resolution = 512;                  // "resolution", 2..8192: raster size

  static CheckerTexture parse(JsonObject& o, const ParseContext& context);
};

// Adding a texture source: a struct above, an alternative here, and its image in
// scene_builder.cpp's imageOf() (the compiler points at it).
using TextureSource = std::variant<ImageTexture, CheckerTexture>;

}  // namespace tessera
