// Partial renders on disk: an OpenEXR file holding, for a rectangle of the frame (its data
// window; the display window is the frame), the exact sums of a range of every pixel's samples
// (render/pixel_sums.h) and what a merge or a resumed render needs to know about them.
//
// Channels (all UINT, so nothing is rounded): for every sum channel — the beauty's R, G, B and
// each AOV float under its EXR name (albedo.R, mask.layer0, ...) — four channels
// "partial.<name>.w0" .. ".w3", the 32-bit words of the 128-bit two's-complement sum, least
// significant first; and "partial.count", the samples each pixel holds (every AOV's mean divides
// by it: dropped non-finite samples are samples too). The counts are the same everywhere except
// in the state of a render cancelled in a pass: there the tiles that started the pass hold it
// too, and the count says so (tessera:sample_range then gives the fewest samples any pixel has).
// Every AOV is there whatever output.aovs asks for, so a merge or a resume can write any layer.
//
// Attributes: tessera:partial (int 1, the format version), tessera:version, tessera:scene_hash,
// tessera:settings (the render settings a merge requires to be equal, as text), tessera:spp,
// tessera:seed, tessera:sample_range "a:b" (the samples held), tessera:sample_range_requested
// (the samples the part was asked for: held when complete), tessera:region "x0,y0,x1,y1",
// tessera:aovs and tessera:half (the final image's layers and pixel type), tessera:args and
// tessera:cwd (the `tessera render` command line that made it, for --resume).
//
// Thread-safety: none shared; allocation: the sums of the file's rectangle when reading.
// Errors are InputError naming the file (not a partial EXR, a missing channel, a write failure).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer/render/pixel_rect.h"
#include "tessera/renderer/render/render_job.h"

namespace tessera {

inline constexpr int kPartialFormat = 1;

struct PartialInfo {
  std::string version;    // Tessera's
  std::string sceneHash;  // of the scene file and its inputs (chosen by the caller)
  std::string settings;   // the render settings that must agree between parts
  int spp = 0;            // the whole render's samples per pixel
  std::uint64_t seed = 0;
  int frameWidth = 0, frameHeight = 0;
  PixelRect region;               // the pixels held (the data window)
  SampleRange held;               // the samples every pixel holds
  SampleRange requested;          // the samples asked for
  std::vector<std::string> aovs;  // the final image's layers (output.aovs)
  bool half = false;              // output.half
  std::vector<std::string> args;  // the render command's arguments
  std::string cwd;                // its working directory

  bool complete() const { return held == requested; }
};

// Writes `sums` (of info.region, Film::index order) atomically (io/atomic_output.h).
void writePartialExr(const std::string& path, const FilmSums& sums, const PartialInfo& info);

// The header of a partial EXR (the sums are not read).
PartialInfo readPartialInfo(const std::string& path);

// The samples each pixel of a partial EXR holds (partial.count), Film::index order of its region.
std::vector<std::uint32_t> readPartialCounts(const std::string& path);

// The header and the sums of a partial EXR (FilmSums::ends set when the counts are uneven).
PartialInfo readPartialExr(const std::string& path, FilmSums& sums);

}  // namespace tessera
