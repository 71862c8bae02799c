// `tessera texture-set`: what a texture folder's file names are recognised as (the table the
// scene's "texture_set" key fills a material from), for users to check a download.
#pragma once

#include <string>
#include <vector>

namespace tessera {

// `tessera texture-set DIR[/PREFIX] [--json] [--normal-convention opengl|directx]`: prints the
// table (map, file, colour space, notes; unrecognised files last) to stdout and the warnings to
// stderr; returns the exit code (nothing recognised or bad usage: InputError, exit 2).
int runTextureSetCommand(const std::vector<std::string>& args);

}  // namespace tessera
