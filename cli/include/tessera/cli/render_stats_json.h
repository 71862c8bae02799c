// The `--stats-json` report of `tessera render`: timings, path and ray counts and rates, the
// scene's size, the memory limit and peak, and every texture as stored (README, "Command line").
#pragma once

#include <cstdint>
#include <string>

#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

// Writes the report to `path` atomically (io/atomic_output.h); throws what that throws.
void writeRenderStats(const std::string& path, const RenderStats& stats, uint64_t memoryLimitBytes,
                      const Scene& scene);

}  // namespace tessera
