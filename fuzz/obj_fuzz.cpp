// Fuzz target: an OBJ file, read as a triangle mesh (loadObj: triangulation, deduplication,
// validation) and as a control mesh (loadControlMeshObj + validateControlMesh: polygons and
// subdivision tags). An InputError is the expected answer to bad input; any other exception, a
// crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input_file.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/geometry/control_mesh.h"
#include "tessera/geometry/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // Memory checks before allocation must answer well below libFuzzer's -malloc_limit_mb=2048.
  static const bool limited = (tessera::setMemoryLimit(std::uint64_t{1} << 30), true);
  (void)limited;
  static tessera::fuzz::InputFile file("input.obj");
  const std::string& path = file.write(data, size);
  std::vector<std::string> warnings;
  try {
    (void)tessera::loadObj(path, &warnings);
  } catch (const tessera::InputError&) {
  }
  try {
    const tessera::ControlMesh mesh = tessera::loadControlMeshObj(path);
    tessera::validateControlMesh(mesh, path);
  } catch (const tessera::InputError&) {
  }
  return 0;
}
