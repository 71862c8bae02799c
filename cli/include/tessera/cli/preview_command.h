// `tessera preview`: a rasterized first-hit image of a scene (docs/raster.md).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "tessera/raster/raster_types.h"
#include "tessera/renderer/render/film.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

enum class PreviewTraversal { Scanline, ConstantDepth };

// The preview of a built scene: a film of the camera's resolution with the beauty (albedo x
// (unshadowed N.L of the lights and emitters + ambient) + emission) and the albedo, normal and
// depth AOVs of each pixel's rasterized first hit (zero where nothing is drawn). Counts the
// rasterizer's operations into `counters` when given. Single-threaded; reads the scene only.
Film renderPreview(const Scene& scene, PreviewTraversal traversal, float ambient = 0.05f,
                   raster::OpCounters* counters = nullptr);

// `tessera preview SCENE.json -o OUT [options]`; returns the process exit code.
int runPreviewCommand(const std::vector<std::string>& args);
void printPreviewUsage(std::FILE* out);

}  // namespace tessera
