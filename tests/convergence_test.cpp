// Convergence of the path tracer (label: convergence): on a closed room with direct and
// indirect light, the RMSE against a high-spp reference falls as spp^-1/2. The slope of
// log RMSE against log spp, fitted by least squares over five spp levels, must lie in
// [-0.6, -0.4]. The lamp is outside the view: a directly visible emitter edge makes a few
// pixels' error a rare-event (coverage) estimate whose RMSE fluctuates far more than the rest
// of the image. The rate is that of independent samples, so the test pins the "independent"
// sampler: the stratified default converges faster than N^-1/2 on the smooth parts of the
// image, by a scene-dependent amount. The reference uses another seed; its own noise (2048 spp)
// inflates the MSE at 64 spp by about 3 %, which moves the slope by less than 0.01.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_support.h"

namespace tessera::test {
namespace {

std::string room(int spp, int seed, const std::string& sampler = "independent") {
  return R"({
    "camera": {"position": [0, 0.7, 3.4], "look_at": [0, 0.7, 0], "fov_y": 36, "resolution": [48, 48]},
    "render": {"spp": )" +
         std::to_string(spp) + R"(, "max_depth": 6, "seed": )" + std::to_string(seed) +
         R"(, "sampler": ")" + sampler + R"("},
    "materials": {
      "white": {"base_color": 0.75}, "red": {"base_color": [0.7, 0.1, 0.1]},
      "green": {"base_color": [0.1, 0.6, 0.1]},
      "lamp": {"type": "emissive", "emission": [12, 11, 9]}
    },
    "shapes": [
      {"type": "quad", "material": "white", "transform": {"scale": 2}},
      {"type": "quad", "material": "white", "transform": {"position": [0, 2, 0], "rotation_deg": [180, 0, 0], "scale": 2}},
      {"type": "quad", "material": "white", "transform": {"position": [0, 1, -1], "rotation_deg": [90, 0, 0], "scale": 2}},
      {"type": "quad", "material": "red", "transform": {"position": [-1, 1, 0], "rotation_deg": [0, 0, -90], "scale": 2}},
      {"type": "quad", "material": "green", "transform": {"position": [1, 1, 0], "rotation_deg": [0, 0, 90], "scale": 2}},
      {"type": "sphere", "material": "white", "transform": {"position": [0.3, 0.35, -0.2], "scale": 0.35}},
      {"type": "quad", "material": "lamp", "transform": {"position": [0, 1.98, 0], "rotation_deg": [180, 0, 0], "scale": 0.5}}
    ]
  })";
}

double rmse(const Film& a, const Film& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    const glm::vec3 d = a.beauty[i] - b.beauty[i];
    sum += glm::dot(d, d);
  }
  return std::sqrt(sum / (3.0 * a.beauty.size()));
}

TEST(Convergence, RmseFallsAsInverseSquareRootOfSpp) {
  const Film reference = renderJson(room(2048, 1000));
  std::vector<double> logSpp, logError;
  for (int spp : {4, 8, 16, 32, 64}) {
    const double e = rmse(renderJson(room(spp, 1)), reference);
    ASSERT_GT(e, 0.0);
    logSpp.push_back(std::log(spp));
    logError.push_back(std::log(e));
    std::printf("spp %3d  rmse %.5f\n", spp, e);
  }
  // Least-squares slope of log error against log spp.
  const double n = static_cast<double>(logSpp.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < logSpp.size(); ++i) {
    sx += logSpp[i];
    sy += logError[i];
    sxx += logSpp[i] * logSpp[i];
    sxy += logSpp[i] * logError[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("fitted slope %.3f\n", slope);
  EXPECT_GE(slope, -0.6);
  EXPECT_LE(slope, -0.4);
}

}  // namespace
}  // namespace tessera::test
