// `tessera bake SCENE.json --shape NAME --maps LIST --resolution N -o DIR ...`: texture maps
// baked from a shape's surface (docs/baking.md), over tessera::bake.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tessera {

void printBakeUsage(std::FILE* out);
// Exit status: 0 written, 2 bad input or output path (InputError, thrown to main), 1 internal.
int runBakeCommand(const std::vector<std::string>& args);

}  // namespace tessera
