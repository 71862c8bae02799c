// `tessera preview`: a rasterized first-hit image of a scene (docs/raster.md).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tessera {

// `tessera preview SCENE.json -o OUT [options]`; returns the process exit code.
int runPreviewCommand(const std::vector<std::string>& args);
void printPreviewUsage(std::FILE* out);

}  // namespace tessera
