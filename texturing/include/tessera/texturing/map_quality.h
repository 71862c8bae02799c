// Public API of the Tessera texturing library: how far a map codec's decoded maps are from the
// maps it encoded (map_codec.h), for reports and tests.
//
//   psnrDb, rmse, maxError  over every value the codec stores, in units of the map's range [0, 1]
//                           (PSNR = 10 log10(1 / MSE); +inf when exact). normal-xy compares the
//                           unit normal as (n + 1) / 2, ycbcr420 the R'G'B' code values, pack44
//                           and orm each map's first channel.
//   angle (normal-xy)       mean and max angle in degrees between each source texel's unit
//                           normal and the decoded normal.
//   deltaE (ycbcr420)       mean and max CIE76 colour difference (Euclidean distance in CIELAB,
//                           CIE 15:2004; sRGB code values, IEC 61966-2-1, D65 white).
//
// Thread-safety: pure functions. Allocation: none beyond the result. Degenerate input: maps of
// other sizes or counts than the codec's throw TextureError.
#pragma once

#include <optional>
#include <vector>

#include "tessera/texturing/map_codec.h"

namespace tessera::tex {

struct MapQuality {
  double psnrDb = 0, rmse = 0, maxError = 0;
  std::optional<double> meanAngleDeg, maxAngleDeg;
  std::optional<double> meanDeltaE, maxDeltaE;
};

MapQuality compareDecodedMaps(MapCodec codec, const std::vector<MapImage>& sources,
                              const std::vector<MapImage>& decoded);

// CIELAB of an sRGB-encoded colour in [0, 1] (D65 white, L* in 0..100).
struct Lab {
  double l = 0, a = 0, b = 0;
};
Lab srgbToLab(double r, double g, double b);

}  // namespace tessera::tex
