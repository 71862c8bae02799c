// `tessera texture-set` (texture_set_command.h): a thin layer over scanTextureSet.
#include "tessera/cli/texture_set_command.h"

#include <cstdio>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/texture_set.h"

namespace tessera {

namespace {

constexpr const char* kUsage =
    "usage: tessera texture-set DIR[/PREFIX] [--json] [--normal-convention opengl|directx]\n"
    "  lists the maps recognised in a texture folder by their file names (a material's\n"
    "  \"texture_set\" fills its inputs from them): map, file, colour space, notes;\n"
    "  unrecognised files last, warnings (several candidates for one map) on stderr.\n"
    "  --json                JSON instead of the table\n"
    "  --normal-convention   the normal map wanted when the set has both (default opengl)\n";

}  // namespace

int runTextureSetCommand(const std::vector<std::string>& args) {
  std::string path;
  bool json = false;
  NormalConvention convention = NormalConvention::OpenGl;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--json") {
      json = true;
    } else if (a == "--normal-convention") {
      if (i + 1 >= args.size()) throw InputError("--normal-convention: missing value");
      const std::string& v = args[++i];
      if (v != "opengl" && v != "directx")
        throw InputError("--normal-convention: expected opengl or directx, not '" +
                         excerptForMessage(v) + "'");
      convention = v == "directx" ? NormalConvention::DirectX : NormalConvention::OpenGl;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("texture-set: unknown option '" + excerptForMessage(a) + "'\n" + kUsage);
    } else if (path.empty()) {
      path = a;
    } else {
      throw InputError("texture-set: one folder expected, got also '" + excerptForMessage(a) + "'");
    }
  }
  if (path.empty()) throw InputError(std::string("texture-set: missing DIR\n") + kUsage);
  const TextureSet set = scanTextureSet(path, convention);
  for (const std::string& w : set.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const std::string text = json ? textureSetJson(set) : textureSetTable(set);
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace tessera
