// `tessera texture compare`: every filter (and OpenImageIO's TextureSystem) on the same seeded
// footprints; speed (single thread, median of repetitions, warm caches) and error tables.
#pragma once

#include <cstdint>

namespace tessera::tex {

// argv[0] is "compare", the rest are the options:
//   [--texture FILE] [--lookups N] [--seed S] [--aspect A] [--json]
//   [--repeats R] [--reference-count K]
// `maxTextureBytes`: the memory budget of loading the texture (TextureDesc::maxBytes; 0 = none).
// Returns 0 on success, 2 on bad usage or an unreadable or too large texture (message on
// stderr), 1 on runtime failure.
int runTextureCompare(int argc, char** argv, std::uint64_t maxTextureBytes = 0);

}  // namespace tessera::tex
