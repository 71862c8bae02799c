// Writing baked maps: one image per map, 8- or 16-bit PNG (colour maps sRGB-encoded, data maps
// linear, values clamped to [0, 1]) or 32-bit float EXR (linear, unclamped), each written
// atomically (renderer io/atomic_output.h).
//
// Thread-safety: none shared. Allocation: one encoded copy of the map.
// Errors: an unwritable path is an InputError naming it.
#pragma once

#include <string>
#include <string_view>

#include "tessera/bake/bake.h"

namespace tessera::bake {

enum class MapFileFormat { Png8, Png16, Exr };

// "png" (8-bit), "png16" or "exr"; false for anything else.
bool parseMapFileFormat(std::string_view name, MapFileFormat& out);
// The file name of a map: "<map>.png" or "<map>.exr".
std::string mapFileName(BakeMapKind kind, MapFileFormat format);

void writeBakedMap(const std::string& path, const BakedMap& map, int resolution,
                   MapFileFormat format);

}  // namespace tessera::bake
