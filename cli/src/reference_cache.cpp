// compare-filters' reference cache: key text (scene, settings, version, input file contents),
// file name from its hash, and reading a cached EXR back.
#include "tessera/cli/reference_cache.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "tessera/cli/fnv1a.h"
#include "tessera/cli/scene_inputs.h"
#include "tessera/cli/version.h"
#include "tessera/texturing/image_io.h"

namespace tessera {
namespace {

// Bump when the key's layout or the meaning of a cached image changes.
constexpr const char* kCacheTag = "tessera-compare-filters-reference-v2";

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string referenceCacheKey(const std::string& sceneText, const SceneDesc& desc, int spp,
                              std::uint64_t seed) {
  std::ostringstream key;
  key << kCacheTag << '\n'
      << "tessera " << tesseraVersion() << '\n'
      << "scene " << sceneText.size() << " bytes\n"
      << sceneText << '\n'
      << "resolution " << desc.camera.width << 'x' << desc.camera.height << '\n'
      << "max_depth " << desc.render.maxDepth << '\n'
      << "spp " << spp << '\n'
      << "seed " << seed << '\n'
      << "sampler " << samplerKindName(desc.render.sampler) << '\n';
  for (const std::string& path : sceneInputFiles(desc)) {
    const InputFileStamp s = stampInputFile(path);
    key << "file " << s.path << ' ';
    if (s.exists) {
      key << s.size << " bytes fnv1a " << hex64(s.contentHash) << '\n';
    } else {
      key << "missing\n";
    }
  }
  return key.str();
}

std::string referenceCachePath(const std::string& outDir, const std::string& key) {
  return (std::filesystem::path(outDir) / ("reference-" + hex64(fnv1a(key)) + ".exr")).string();
}

std::optional<Film> readReferenceImage(const std::string& path, int width, int height) {
  std::string error;
  const std::unique_ptr<tex::ImageReader> in = tex::ImageReader::openFile(path, error);
  if (!in) return std::nullopt;
  const tex::ImageInfo info = in->info();
  const int r = in->channelIndex("R"), g = in->channelIndex("G"), b = in->channelIndex("B");
  if (info.width != width || info.height != height || r < 0 || g < 0 || b < 0) return std::nullopt;
  std::vector<float> data(static_cast<std::size_t>(width) * height * info.channels);
  if (!in->readLevel(0, info.channels, tex::PixelFormat::Float, data.data(), error))
    return std::nullopt;
  Film film(width, height);
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    const float* p = &data[i * info.channels];
    film.beauty[i] = glm::vec3(p[r], p[g], p[b]);
  }
  return film;
}

}  // namespace tessera
