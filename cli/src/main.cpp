// tessera: command-line entry point. Exit codes: 0 ok, 2 bad input or usage, 1 internal error,
// 130 / 143 a render interrupted by SIGINT / SIGTERM (docs/robustness.md).
#if defined(__linux__)
#include <malloc.h>
#endif

#include <cstdint>
#include <cstdio>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "tessera/cli/bake_command.h"
#include "tessera/cli/cli_args.h"
#include "tessera/cli/compare_filters_command.h"
#include "tessera/cli/merge_command.h"
#include "tessera/cli/preview_command.h"
#include "tessera/cli/render_command.h"
#include "tessera/cli/texture_codec_command.h"
#include "tessera/cli/texture_set_command.h"
#include "tessera/cli/version.h"
#include "tessera/core/error.h"
#include "texture_compare.h"

namespace {

// glibc's allocator serves blocks above its mmap threshold (128 KiB at first) with mappings of
// their own and returns freed memory at the heap's top beyond its trim threshold to the kernel.
// The program allocates and frees such blocks over and over (zlib's 260 KiB of compressor
// state for each block of an EXR), each time paying a page fault per 4 KiB on first touch:
// 500 of a 256^2 render's 1,300 page faults. Blocks up to 4 MiB come from the heap instead
// and up to 64 MiB of free heap is kept for reuse. The large buffers (film, sums, texels) are
// mapped on their own either way (texturing/texel_memory.h). Values chosen for the program
// only: the libraries leave the embedding application's allocator alone.
void tuneAllocator() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 4 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

void printUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: tessera <command> [options]\n"
      "commands:\n"
      "  render [SCENE.json] [options]   render a scene to EXR (tessera render --help)\n"
      "  bake SCENE.json [options]       bake texture maps of a shape (tessera bake --help)\n"
      "  preview SCENE.json -o OUT       rasterized first-hit preview (tessera preview --help)\n"
      "  merge PART.exr... -o OUT.exr    merge partial renders (tessera merge --help)\n"
      "  texture compare [options]       compare texture filters (tessera texture compare --help)\n"
      "  texture encode|decode [options] map codecs (tessera texture encode --help)\n"
      "  texture make-tx IN -o OUT.tx    a tiled, MIP-mapped texture for streaming\n"
      "  texture-set DIR [--json]        the maps a texture folder's file names give\n"
      "  compare-filters SCENE.json      render a scene with every texture filter against a "
      "reference\n"
      "  --help, --version\n");
}

// `texture compare` with the memory limit: `--max-memory SIZE` is taken out of its options
// here (the texturing tool does not depend on Tessera's core) and the limit passed on as the
// budget of the texture it loads.
int textureCompare(int argc, char** argv) {
  std::vector<char*> rest;
  std::optional<std::string> maxMemory;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::string(argv[i]) == "--max-memory") {
      if (i + 1 >= argc) throw tessera::InputError("--max-memory: missing value");
      maxMemory = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  const std::uint64_t limit = tessera::applyMemoryLimit(maxMemory);
  return tessera::tex::runTextureCompare(static_cast<int>(rest.size()), rest.data(), limit);
}

int dispatch(const std::vector<std::string>& args, int argc, char** argv) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("tessera %s\n", tessera::tesseraVersion());
    return 0;
  }
  if (args[0] == "render") return tessera::runRenderCommand({args.begin() + 1, args.end()});
  if (args[0] == "merge") return tessera::runMergeCommand({args.begin() + 1, args.end()});
  if (args[0] == "bake") return tessera::runBakeCommand({args.begin() + 1, args.end()});
  if (args[0] == "preview") return tessera::runPreviewCommand({args.begin() + 1, args.end()});
  if (args[0] == "compare-filters")
    return tessera::runCompareFiltersCommand({args.begin() + 1, args.end()});
  if (args[0] == "texture-set")
    return tessera::runTextureSetCommand({args.begin() + 1, args.end()});
  if (args[0] == "texture") {
    if (args.size() >= 2 && args[1] == "compare") return textureCompare(argc - 2, argv + 2);
    if (args.size() >= 2 && args[1] == "encode")
      return tessera::runTextureEncodeCommand({args.begin() + 2, args.end()});
    if (args.size() >= 2 && args[1] == "decode")
      return tessera::runTextureDecodeCommand({args.begin() + 2, args.end()});
    if (args.size() >= 2 && args[1] == "make-tx")
      return tessera::runTextureMakeTxCommand({args.begin() + 2, args.end()});
    std::fprintf(stderr, "tessera texture: expected 'compare', 'encode', 'decode' or 'make-tx'\n");
    return 2;
  }
  std::fprintf(stderr, "tessera: unknown command '%s'\n", args[0].c_str());
  printUsage(stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  tuneAllocator();
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return dispatch(args, argc, argv);
  } catch (const tessera::InputError& e) {
    std::fprintf(stderr, "tessera: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    // Inputs too large for the memory limit are refused before allocation (InputError); this
    // is an allocation those estimates did not foresee, or a machine with less memory free.
    std::fprintf(stderr,
                 "tessera: out of memory: an allocation failed that the checks against the "
                 "memory limit (--max-memory) did not foresee; please report the input\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tessera: internal error: %s\n", e.what());
    return 1;
  }
}
