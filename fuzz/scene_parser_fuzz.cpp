// Fuzz target: scene JSON text -> SceneDesc (parseJsonText + parseScene), without building or
// rendering the scene, so no file is read. An InputError is the expected answer to bad input;
// any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json root = tessera::parseJsonText(text, "fuzz.json");
    // Relative paths resolve against a folder that does not exist: nothing is opened anyway.
    (void)tessera::parseScene(root, "fuzz.json", "/nonexistent-fuzz-dir");
  } catch (const tessera::InputError&) {
  }
  return 0;
}
