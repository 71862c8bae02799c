// `tessera texture encode` and `tessera texture decode`: texture maps to and from the map codecs
// of the texturing library (tessera/texturing/map_codec.h), with a quality/size report.
#pragma once

#include <string>
#include <vector>

namespace tessera {

// `tessera texture encode --codec NAME [--bits 8|16] [--matrix bt601|bt709]
// [--range full|limited] [--luma-levels N] [--chroma-levels N] IN... -o OUT.png [--report]
// [--json]`; returns the exit code (bad input or usage: InputError, exit 2).
int runTextureEncodeCommand(const std::vector<std::string>& args);

// `tessera texture decode [--codec NAME] IN.png -o OUT.png [-o OUT2.png ...]` (one output per
// decoded map: pack44 two, orm three); returns the exit code.
int runTextureDecodeCommand(const std::vector<std::string>& args);

// `tessera texture make-tx IN -o OUT.tx [--color-space srgb|linear] [--type ...]`: IN as a
// tiled, MIP-mapped, linear texture for streaming (cli/src/texture_tx_command.cpp).
int runTextureMakeTxCommand(const std::vector<std::string>& args);

}  // namespace tessera
