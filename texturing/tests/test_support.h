// Helpers shared by the texturing tests: small seeded 8-bit textures, temporary paths and
// seeded garbage floats for the degenerate-input tests.
#pragma once

#include <bit>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex::testing {

// width x height x channels values k / 255, seeded uniform noise.
inline std::vector<float> noisePixels8(int width, int height, int channels, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * channels);
  for (float& p : pixels) p = static_cast<float>(rng() % 256) / 255.0f;
  return pixels;
}

// Modes from the filter-mode table, so every test that loops over them covers a new mode too.
// All modes, in table order:
inline std::vector<FilterMode> allModes() {
  std::vector<FilterMode> modes;
  for (const FilterModeInfo& m : allFilterModes()) modes.push_back(m.mode);
  return modes;
}
// The deterministic modes reading a Gaussian weight map (a stochastic mode without random
// numbers is one of these):
inline std::vector<FilterMode> weightMapModes() {
  std::vector<FilterMode> modes;
  for (const FilterModeInfo& m : allFilterModes())
    if (m.gaussianWeightMap && !m.stochastic) modes.push_back(m.mode);
  return modes;
}
// Exact EWA and the weight-map modes (same ellipse, levels and texel set):
inline std::vector<FilterMode> ewaModes() {
  std::vector<FilterMode> modes = weightMapModes();
  modes.insert(modes.begin(), FilterMode::Ewa);
  return modes;
}

inline std::shared_ptr<const Texture> makeTexture(int width, int height, int channels,
                                                  const std::vector<float>& pixels,
                                                  TextureDesc desc = {}) {
  return Texture::fromPixels(width, height, channels, pixels.data(), desc);
}

// A fresh, empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            (name + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// One seeded garbage float: any bit pattern (NaN payloads, infinities, denormals), a value in
// [-1, 1], a power of two of either sign from 2^-150 to 2^149, zero, or a small positive value.
inline float garbageFloat(std::mt19937& rng) {
  switch (rng() % 6) {
    case 0:
      return std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    case 1:
      return static_cast<float>(rng() % 2001) / 1000.0f - 1.0f;
    case 2:
      return std::ldexp(1.0f, static_cast<int>(rng() % 300) - 150);
    case 3:
      return -std::ldexp(1.0f, static_cast<int>(rng() % 300) - 150);
    case 4:
      return 0.0f;
    default:
      return 1e-3f * static_cast<float>(rng() % 100);
  }
}

inline bool finite(const Rgba& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

}  // namespace tessera::tex::testing
