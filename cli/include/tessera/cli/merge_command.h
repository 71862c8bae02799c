// `tessera merge PART... -o OUT.exr`: adds the exact sums of partial renders (io/partial_exr.h)
// that together cover every pixel of the frame and every sample of the render exactly once,
// and writes the image `tessera render` would have written, bit for bit.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tessera {

void printMergeUsage(std::FILE* out);
// Exit status: 0 written, 2 bad input (parts of different renders, gaps, overlaps, a file that
// is not a partial render, a bad output path).
int runMergeCommand(const std::vector<std::string>& args);

}  // namespace tessera
