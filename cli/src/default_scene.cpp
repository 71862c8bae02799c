#include "tessera/cli/default_scene.h"

namespace tessera {

// A checkerboard floor, three diffuse spheres, a warm area light and a dim blue sky.
const char* const kDefaultSceneJson = R"json({
  "camera": {"type": "perspective", "position": [0, 1.6, 5.5], "look_at": [0, 0.6, 0],
             "fov_y": 38, "resolution": [640, 400]},
  "render": {"spp": 64, "max_depth": 8, "seed": 1},
  "output": {"aovs": ["beauty", "albedo", "normal", "depth"]},
  "textures": {
    "checker": {"type": "checker", "color0": [0.15, 0.15, 0.17], "color1": [0.75, 0.74, 0.7],
                "checks": 16, "resolution": 1024}
  },
  "materials": {
    "floor": {"type": "diffuse", "base_color": "checker"},
    "red": {"type": "diffuse", "base_color": [0.75, 0.12, 0.1]},
    "white": {"type": "diffuse", "base_color": [0.8, 0.8, 0.8]},
    "teal": {"type": "diffuse", "base_color": [0.1, 0.5, 0.45]},
    "lamp": {"type": "emissive", "emission": [1.0, 0.85, 0.7], "emission_strength": 5}
  },
  "shapes": [
    {"type": "quad", "material": "floor", "transform": {"scale": [12, 1, 12]}},
    {"type": "sphere", "material": "red", "transform": {"position": [-1.3, 0.6, 0], "scale": 0.6}},
    {"type": "sphere", "material": "white", "transform": {"position": [0, 0.8, -0.6], "scale": 0.8}},
    {"type": "sphere", "material": "teal", "transform": {"position": [1.3, 0.5, 0.4], "scale": 0.5}},
    {"type": "quad", "material": "lamp",
     "transform": {"position": [1.5, 4, 2], "rotation_deg": [180, 0, 0], "scale": [2.5, 1, 2.5]}}
  ],
  "lights": [
    {"type": "environment", "radiance": [0.08, 0.1, 0.14]}
  ]
})json";

}  // namespace tessera
