// Texture sets (docs/scene-format.md, "Texture sets"): the maps of a downloaded texture folder
// recognised from their file names, and which material input each one fills. The one table of
// map kinds and their name tokens is kTextureMapKinds; everything else (the scene's
// "texture_set" key, `tessera texture-set`) reads the result of scanTextureSet.
//
// Recognition of a file name: the name (without its extension) is split into tokens at `_`,
// `-`, `.`, spaces and camelCase boundaries and lower-cased; the last run of tokens that spells
// one of a kind's phrases (longest phrase first, scanning from the end of the name) gives the
// map kind, and the text before it is the set's name. Tokens after it may give the normal
// convention (`gl`, `opengl`, `dx`, `directx`) and a resolution (`1k` .. `16k`, `256` ..
// `16384`), which is otherwise ignored. Files without an image extension OpenImageIO reads, and
// image files without a map phrase, are listed as unrecognised.
//
// Thread-safety: pure functions over their arguments (scanTextureSet reads the file system).
// Allocation: the result's strings and vectors. Degenerate input: an empty or unreadable folder,
// or one with nothing recognised, is an InputError naming the path.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera {

enum class TextureMapKind {
  BaseColor,
  Roughness,
  Gloss,
  Metallic,
  Normal,
  Height,
  Occlusion,
  Opacity,
  Emission,
  Orm
};
inline constexpr int kTextureMapKindCount = 10;

enum class NormalConvention { Unnamed, OpenGl, DirectX };
const char* normalConventionName(NormalConvention c);  // "", "opengl", "directx"

struct TextureMapKindInfo {
  TextureMapKind kind;
  std::string_view name;     // in tables and messages
  bool srgb;                 // colour data (sRGB unless the file is EXR/HDR); else linear data
  std::string_view phrases;  // '|'-separated, tokens of a phrase separated by spaces
  std::string_view fills;    // the material input it fills
};

// Indexed by the enum. Preference between kinds filling one input: roughness over gloss over
// the ORM file's G; occlusion over its R; metallic over its B.
inline constexpr std::array<TextureMapKindInfo, kTextureMapKindCount> kTextureMapKinds{{
    {TextureMapKind::BaseColor, "base_color", true,
     "albedo|basecolor|base color|base colour|diffuse|diff|col|color|colour", "base_color"},
    {TextureMapKind::Roughness, "roughness", false, "rough|roughness|rgh", "roughness"},
    {TextureMapKind::Gloss, "gloss", false, "gloss|glossiness|glossy",
     "roughness (inverted: 1 - gloss)"},
    {TextureMapKind::Metallic, "metallic", false, "metal|metallic|metalness|mtl", "metallic"},
    {TextureMapKind::Normal, "normal", false, "normal|normals|nrm|nor|norm|nml|normalgl|normaldx",
     "normal_map"},
    {TextureMapKind::Height, "height", false, "height|heightmap|disp|displace|displacement|bump",
     "bump_map (or parallax)"},
    {TextureMapKind::Occlusion, "occlusion", false,
     "ao|occlusion|ambientocclusion|ambient occlusion", "occlusion"},
    {TextureMapKind::Opacity, "opacity", false, "opacity|alpha|mask|transparency", "alpha (mask)"},
    {TextureMapKind::Emission, "emission", true, "emissive|emission|emit", "emission_texture"},
    {TextureMapKind::Orm, "orm", false,
     "orm|arm|occlusion roughness metallic|occlusion roughness metalness|ao roughness metallic",
     "occlusion R, roughness G, metallic B"},
}};

const TextureMapKindInfo& textureMapKindInfo(TextureMapKind kind);

// One file name's reading (fileName without a directory).
struct TextureFileName {
  TextureMapKind kind = TextureMapKind::BaseColor;
  NormalConvention convention = NormalConvention::Unnamed;  // normal maps only
  int resolution = 0;  // from a `2k` / `2048` token, 0 without one
  std::string prefix;  // the text before the map phrase, trailing separators removed
};
// nullopt: not an image extension, or no map phrase.
std::optional<TextureFileName> classifyTextureFileName(std::string_view fileName);
// Whether the extension (with or without the dot, any case) is an image format OpenImageIO
// reads: exr, hdr, png, jpg/jpeg, tif/tiff, tga, tx, bmp, webp, psd, dpx, jp2, ppm/pgm/pnm,
// gif, sgi/rgb, iff, dds, avif, heic.
bool isTextureSetImageExtension(std::string_view extension);

struct TextureSetFile {
  std::string path;  // full path
  std::string name;  // file name
  TextureFileName id;
  bool used = false;  // the chosen file of its kind, and its kind fills an input
  std::string note;   // why it is not used, or how (the convention, an inversion)
};

struct TextureSet {
  std::string path;                              // as given
  std::string prefix;                            // the set's common name (the most frequent prefix)
  std::vector<TextureSetFile> files;             // recognised, in kind order, preferred first
  std::vector<std::string> unrecognised;         // file names, sorted
  std::vector<std::string> warnings;             // several candidates for one map, several sets
  std::array<int, kTextureMapKindCount> chosen;  // index into files per kind, -1: none
  const TextureSetFile* map(TextureMapKind kind) const;
  std::string colorSpace(const TextureSetFile& f) const;  // "srgb" or "linear"
};

// Lists `path` — a folder, or a folder and a file-name prefix (`dir/brick_` takes the files of
// dir whose names start with "brick_", any case) — and recognises its maps. Several candidates
// for one kind: the preferred is chosen and a warning names it and the others. Preference:
// for normal maps first the file in `convention` (a file whose name gives no convention next,
// the other convention last, which is then no competitor); then by format: EXR, TIFF, PNG,
// other lossless formats, lossy formats (JPEG, WebP); then the higher resolution token; then the
// file name. Throws InputError naming `path` if it does not exist or nothing is recognised.
TextureSet scanTextureSet(const std::string& path,
                          NormalConvention convention = NormalConvention::OpenGl);

// The set as a table (map, file, colour space, notes), unrecognised files last; or as JSON.
std::string textureSetTable(const TextureSet& set);
std::string textureSetJson(const TextureSet& set);

}  // namespace tessera
