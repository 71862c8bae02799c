// render_displacement_doc SCENE OUT.png [SPP]: renders scenes/displacement.json before the
// scene parser knows "subdivision"/"displacement": the keys are read here, stripped, the rest
// goes through the normal parser and builder, and each such shape's mesh is replaced by
// tessera::tessellate() of its control mesh (OBJ read with polygons kept).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "tessera/geometry/subdivision.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/scene_parser.h"

using namespace tessera;

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const std::string path = argv[1];
  nlohmann::json root = nlohmann::json::parse(std::ifstream(path));
  if (argc > 3) root["render"]["spp"] = std::atoi(argv[3]);
  const nlohmann::json shapes = root["shapes"];
  for (auto& s : root["shapes"]) {
    s.erase("subdivision");
    s.erase("displacement");
  }
  const SceneDesc desc = parseScene(root, path, path.substr(0, path.find_last_of('/') + 1));
  Scene scene = buildScene(desc, tex::FilterOptions{});
  const CameraProjection camera{desc.camera.position, desc.camera.fovYDegrees, desc.camera.height};
  for (size_t i = 0; i < shapes.size(); ++i) {
    const nlohmann::json& s = shapes[i];
    if (!s.contains("subdivision")) continue;
    SubdivisionDesc sd;
    sd.adaptive = s["subdivision"].contains("max_edge_pixels");
    sd.maxEdgePixels = s["subdivision"].value("max_edge_pixels", 1.0f);
    sd.maxLevel = s["subdivision"].value("max_level", 8);
    sd.level = s["subdivision"].value("level", 0);
    sd.triangleBudget = s["subdivision"].value("triangle_budget", size_t(20'000'000));
    std::vector<DisplacementLayer> layers;
    for (const auto& l : s.value("displacement", nlohmann::json::array())) {
      for (const SceneTexture& t : scene.textures) {
        if (t.name == l["texture"].get<std::string>()) {
          layers.push_back(
              {t.image, 0, l.value("scale", 1.0f), l.value("midlevel", 0.5f), t.filter});
        }
      }
    }
    const ControlMesh control = loadControlMeshObj(std::get<MeshFile>(desc.shapes[i].source).file);
    TessellationStats stats;
    Shape& shape = scene.shapes[i];
    const int material = shape.triangleMaterial.empty() ? 0 : shape.triangleMaterial[0];
    shape.mesh = tessellate(control, desc.shapes[i].transform, sd, layers, &camera,
                            desc.shapes[i].jsonPath, &stats);
    shape.triangleMaterial.assign(shape.mesh.triangles.size(), material);
    std::printf("%s: %zu triangles, edge rates %d..%d\n", desc.shapes[i].jsonPath.c_str(),
                stats.triangles, stats.minEdgeRate, stats.maxEdgeRate);
  }
  assignEmitters(scene);  // the meshes changed
  RenderStats stats;
  const Film film = renderScene(scene, stats);
  writePreviewPng(argv[2], film);
  std::printf("rendered in %.1f s (BVH %.1f s)\n", stats.seconds, stats.buildSeconds);
  return 0;
}
