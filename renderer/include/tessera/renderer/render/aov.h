// The AOV table: every arbitrary output variable the film records besides the beauty, one row
// each — its name in output.aovs and as the EXR layer, its channels, how many floats it takes
// and how a pixel's samples average. PathResult, the pixel sums, the Film and the EXR writer
// all iterate this table; each AOV's floats sit at the row's `offset` in their float arrays.
//
// Adding an AOV: a value in `Aov`, a row in kAovs (same position), and the line of
// PathIntegrator::recordFirstHit (render/path_integrator.cpp) that sets its first-hit value.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/materials/layering.h"

namespace tessera {

// The AOVs in table order (and the order of their floats in PathResult::aovs).
enum class Aov {
  Albedo,            // albedo.RGB: the first hit's BSDF albedo
  Normal,            // normal.XYZ: the first hit's final shading normal (world, viewer's side)
  Depth,             // depth.Z: camera-space depth of the first hit (0 = nothing hit)
  Mask,              // mask.layer0..: the first hit's layer masks, bottom to top (base = 1)
  AmbientOcclusion,  // ao.Y: the first hit's ambient-occlusion mask value (1 without one)
  Cavity,            // cavity.Y: the first hit's cavity/curvature mask value
  MipLevel,          // mip_level.Y: MIP level the filter uses at the first hit's first texture
  Anisotropy,        // anisotropy.Y: that footprint's anisotropy (0: no texture)
  Occlusion,  // occlusion.Y: the first hit's baked occlusion map, 1 + strength (t - 1) (1: none)
  Decal,      // decal.Y: the first hit's decal coverage, 1 - prod (1 - coverage_i) (0: none)
};

// How a pixel's samples make its value.
enum class AovMean {
  Plain,       // sum / spp, per channel
  UnitVector,  // the sum normalised to unit length (0 when the sum is 0); three channels
};

struct AovInfo {
  Aov id;
  std::string_view name;      // in output.aovs, and the EXR layer ("albedo" -> "albedo.R")
  std::string_view letters;   // one channel name letter per float ("RGB"), or empty:
  std::string_view numbered;  // ... channels numbered after this prefix ("layer" -> layer0, ...)
  int floats;
  AovMean mean;
  int offset = 0;  // first float of this AOV in PathResult::aovs, the pixel sums, Film::aovs
};

namespace aov_detail {
template <std::size_t N>
constexpr std::array<AovInfo, N> withOffsets(std::array<AovInfo, N> rows) {
  int offset = 0;
  for (AovInfo& r : rows) {
    r.offset = offset;
    offset += r.floats;
  }
  return rows;
}
}  // namespace aov_detail

inline constexpr auto kAovs = aov_detail::withOffsets(std::to_array<AovInfo>({
    {Aov::Albedo, "albedo", "RGB", "", 3, AovMean::Plain},
    {Aov::Normal, "normal", "XYZ", "", 3, AovMean::UnitVector},
    {Aov::Depth, "depth", "Z", "", 1, AovMean::Plain},
    {Aov::Mask, "mask", "", "layer", mat::kMaxLayers, AovMean::Plain},
    {Aov::AmbientOcclusion, "ao", "Y", "", 1, AovMean::Plain},
    {Aov::Cavity, "cavity", "Y", "", 1, AovMean::Plain},
    {Aov::MipLevel, "mip_level", "Y", "", 1, AovMean::Plain},
    {Aov::Anisotropy, "anisotropy", "Y", "", 1, AovMean::Plain},
    {Aov::Occlusion, "occlusion", "Y", "", 1, AovMean::Plain},
    {Aov::Decal, "decal", "Y", "", 1, AovMean::Plain},
}));

// All AOV floats of one sample or pixel.
inline constexpr int kAovFloats = kAovs.back().offset + kAovs.back().floats;

constexpr const AovInfo& aovInfo(Aov a) {
  return kAovs[static_cast<int>(a)];
}

namespace aov_detail {
constexpr bool wellFormed() {
  for (std::size_t i = 0; i < kAovs.size(); ++i) {
    const AovInfo& r = kAovs[i];
    if (static_cast<std::size_t>(r.id) != i || r.floats < 1) return false;
    if (!r.letters.empty() && r.letters.size() != static_cast<std::size_t>(r.floats)) return false;
    if (r.letters.empty() == r.numbered.empty()) return false;
    if (r.mean == AovMean::UnitVector && r.floats != 3) return false;
  }
  return true;
}
static_assert(wellFormed(), "kAovs: rows in Aov order, channel names for every float");
}  // namespace aov_detail

// The beauty: not an AOV row (radiance, dropped samples), but a name in output.aovs; the EXR's
// default layer (channels R, G, B).
inline constexpr std::string_view kBeautyName = "beauty";

// The row named `name`, or null.
const AovInfo* findAov(std::string_view name);
// "albedo.R", "mask.layer3", ...: the EXR channel of float `channel` of the AOV.
std::string exrChannel(const AovInfo& aov, int channel);
// Every name output.aovs accepts: the beauty, then the AOVs in table order.
std::vector<std::string> outputLayerNames();

}  // namespace tessera
