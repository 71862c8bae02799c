// `tessera texture make-tx`: an image made into a tiled, MIP-mapped file that the renderer
// streams through its tile cache (render.texture_cache_mb, --texture-cache): the texture
// library's own pyramid, linear, stored as half by default (tex::writeStreamableTexture).
#include <cctype>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tessera/cli/texture_codec_command.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/texturing/texture_cache.h"

namespace tessera {
namespace {

constexpr const char* kUsage =
    "usage: tessera texture make-tx IN -o OUT.tx [--color-space srgb|linear]\n"
    "                               [--type half|float|uint16|uint8]\n"
    "  Writes IN (any image the renderer reads) as a tiled (64 x 64), MIP-mapped texture for\n"
    "  streaming (render.texture_cache_mb / --texture-cache): the renderer's own MIP levels,\n"
    "  linear (sRGB decoded), so that the scene declares it \"color_space\": \"linear\".\n"
    "  --color-space  how IN's values are encoded (default: srgb; linear for .exr/.hdr)\n"
    "  --type         how the texels are stored (default: half for .exr, uint16 otherwise:\n"
    "                 TIFF / .tx files hold no half; uint8 loses the darks of sRGB data once\n"
    "                 linear)\n";

struct TxArgs {
  std::string input, output;
  std::string colorSpace;              // empty: by the input's extension
  std::optional<tex::TexelType> type;  // none: by the output's extension
  bool help = false;
};

TxArgs parseTxArgs(const std::vector<std::string>& args) {
  TxArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(s + ": missing value");
      return args[++i];
    };
    if (s == "-h" || s == "--help") {
      a.help = true;
    } else if (s == "-o" || s == "--output") {
      a.output = value();
    } else if (s == "--color-space") {
      a.colorSpace = value();
      if (a.colorSpace != "srgb" && a.colorSpace != "linear")
        throw InputError("--color-space: expected srgb or linear, got '" + a.colorSpace + "'");
    } else if (s == "--type") {
      const std::string t = value();
      if (t == "half")
        a.type = tex::TexelType::Half;
      else if (t == "float")
        a.type = tex::TexelType::Float;
      else if (t == "uint16")
        a.type = tex::TexelType::Uint16;
      else if (t == "uint8")
        a.type = tex::TexelType::Uint8;
      else
        throw InputError("--type: expected half, float, uint16 or uint8, got '" + t + "'");
    } else if (!s.empty() && s[0] == '-') {
      throw InputError("texture make-tx: unknown option '" + s + "'");
    } else if (a.input.empty()) {
      a.input = s;
    } else {
      throw InputError("texture make-tx: one input image, got '" + a.input + "' and '" + s + "'");
    }
  }
  return a;
}

std::string extension(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

int runTextureMakeTxCommand(const std::vector<std::string>& args) {
  const TxArgs a = parseTxArgs(args);
  if (a.help) {
    std::printf("%s", kUsage);
    return 0;
  }
  if (a.input.empty()) throw InputError("texture make-tx: no input image (see --help)");
  if (a.output.empty()) throw InputError("texture make-tx: -o OUT.tx missing");
  checkOutputPath(a.output);
  tex::TextureDesc desc;
  const std::string inputExt = extension(a.input);
  const bool linear =
      a.colorSpace.empty() ? inputExt == "exr" || inputExt == "hdr" : a.colorSpace == "linear";
  const tex::TexelType type =
      a.type.value_or(extension(a.output) == "exr" ? tex::TexelType::Half : tex::TexelType::Uint16);
  desc.colorSpace = linear ? tex::ColorSpace::Linear : tex::ColorSpace::Srgb;
  try {
    const auto texture = tex::loadTexture(a.input, desc);
    writeAtomically(a.output, [&](const std::string& temporary) {
      try {
        tex::writeStreamableTexture(*texture, temporary, type);
      } catch (const tex::TextureError& e) {
        throw InputError(a.output + ": " + e.what());
      }
    });
  } catch (const tex::TextureError& e) {
    throw InputError(e.what());
  }
  return 0;
}

}  // namespace tessera
