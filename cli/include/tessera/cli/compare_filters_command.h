#pragma once

#include <string>
#include <vector>

namespace tessera {

// `tessera compare-filters SCENE.json [--spp N] [--reference-spp M] [--json] [--out DIR]`;
// returns the process exit code.
int runCompareFiltersCommand(const std::vector<std::string>& args);

}  // namespace tessera
