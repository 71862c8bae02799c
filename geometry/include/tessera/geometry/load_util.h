// Internal helpers shared by the mesh loaders: file checks, asset path resolution, warnings.
// Not part of the public geometry interface.
#pragma once

#include <string>
#include <vector>

namespace tessera::geometry_detail {

// Throws InputError naming `path` if it does not exist, is not a regular file or cannot be
// opened. `kind` describes the file for the message ("OBJ", "glTF").
void requireReadableFile(const std::string& path, const std::string& kind);

// Resolves `uri` (as written inside `baseFile`) relative to the directory of `baseFile`.
// Absolute URIs are returned unchanged; Windows separators are converted to '/'.
std::string resolveAssetPath(const std::string& baseFile, const std::string& uri);

// Decodes %XX escapes of a URI reference ("my%20tex.png" -> "my tex.png").
std::string percentDecode(const std::string& uri);

// True for "data:" URIs (embedded payloads).
bool isDataUri(const std::string& uri);

// Splits a loader's multi-line warning text into lines, prefixes each with `path` and
// appends them to `sink`; prints them to stderr when `sink` is null.
void reportWarnings(const std::string& path, const std::string& text,
                    std::vector<std::string>* sink);

// Lower-cased file extension including the dot (".obj"), or "" if there is none.
std::string lowerExtension(const std::string& path);

}  // namespace tessera::geometry_detail
