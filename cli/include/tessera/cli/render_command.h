#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tessera {

// `tessera render [SCENE.json] [options]`; returns the process exit code.
int runRenderCommand(const std::vector<std::string>& args);
void printRenderUsage(std::FILE* out);

}  // namespace tessera
