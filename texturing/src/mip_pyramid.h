// MIP pyramid construction for any image size (no resampling to a power of two), in linear
// float, each level then stored in the texture's texel type.
#pragma once

#include <vector>

#include "texture_impl.h"

namespace tessera::tex::detail {

// Size of the level below one of `size` texels: floor(size / 2), at least 1.
inline int nextLevelSize(int size) {
  return size > 1 ? size / 2 : 1;
}

// Appends levels to `levels` (which holds at least level 0) until a 1x1 level is reached. One
// level down, every destination texel is the exact area average of the source texels it covers
// (a box filter of width src/dst; for odd sizes the footprint straddles 3 source texels with
// fractional weights), so the mean colour is preserved exactly. The first new level is computed
// from the last given level as lookups decode it, each further one from the float values of
// the one before (not from its rounded storage, so rounding never accumulates); each is stored
// rounded to `layout`'s type. Allocates the new levels, two float levels and four rows of
// doubles.
void completeMipPyramid(std::vector<MipLevel>& levels, const TexelLayout& layout);

}  // namespace tessera::tex::detail
