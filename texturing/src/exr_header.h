// A check of an OpenEXR file's header attributes before its bytes reach OpenEXR: OpenEXR sizes an
// attribute's value (a string, say) from the size the attribute claims before reading it, so a
// few hundred corrupt bytes claiming a 2 GB string cost two gigabytes and, on a slow machine, most
// of half a minute per open. Each attribute's value must fit in the bytes that follow it.
#pragma once

#include <cstddef>
#include <string>

namespace tessera::tex::detail {

// Throws TextureError naming `name` and the attribute when the bytes start with the OpenEXR magic
// number and an attribute of a header claims a negative size or more bytes than the data has
// left, or its name or type name runs to the end of the data; anything else passes (OpenEXR checks
// the rest).
void checkExrHeader(const unsigned char* bytes, std::size_t size, const std::string& name);
// The same for a file, reading only the attribute names, type names and sizes. Unreadable files
// pass (the image reader reports them).
void checkExrFileHeader(const std::string& path);

}  // namespace tessera::tex::detail
