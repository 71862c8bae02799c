// Fuzz target: a glTF file (JSON or GLB, recognised from the content as `tessera render` does),
// read as meshes with instancing (loadGltfInstanced: node hierarchy, accessors, materials) and
// as cameras and lights (loadGltfSceneParts). Images stay encoded (the image target decodes).
// An InputError is the expected answer to bad input; any other exception, a crash or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input_file.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/geometry/gltf_loader.h"
#include "tessera/geometry/gltf_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // Memory checks before allocation must answer well below libFuzzer's -malloc_limit_mb=2048.
  static const bool limited = (tessera::setMemoryLimit(std::uint64_t{1} << 30), true);
  (void)limited;
  static tessera::fuzz::InputFile file("input.gltf");
  const std::string& path = file.write(data, size);
  std::vector<std::string> warnings;
  try {
    (void)tessera::loadGltfInstanced(path, &warnings);
  } catch (const tessera::InputError&) {
  }
  try {
    (void)tessera::loadGltfSceneParts(path, &warnings);
  } catch (const tessera::InputError&) {
  }
  return 0;
}
