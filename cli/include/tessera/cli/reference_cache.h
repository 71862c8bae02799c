// The cache of `tessera compare-filters`' point-sampled reference image: the key (everything the
// image depends on), the file it names, and reading a cached image back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "tessera/renderer/render/film.h"
#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

// The key's text, one item per line: a format tag, the Tessera version, the scene file's text,
// the resolution, maximum depth, reference spp and seed, then every input file of the scene
// (sceneInputFiles) with its size and content hash, or "missing". `desc` is the parsed scene
// with the command-line overrides applied. Reads (and hashes) every input file.
std::string referenceCacheKey(const std::string& sceneText, const SceneDesc& desc, int spp,
                              std::uint64_t seed);

// <outDir>/reference-<16 hex digits of the key's hash>.exr
std::string referenceCachePath(const std::string& outDir, const std::string& key);

// The beauty (R, G, B) of a cached reference; nullopt if missing, unreadable or of another size.
std::optional<Film> readReferenceImage(const std::string& path, int width, int height);

}  // namespace tessera
