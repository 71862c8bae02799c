// What a render allocates per pixel, estimated from the SceneDesc before anything is loaded,
// so that a resolution the memory limit (tessera/core/memory_budget.h, `--max-memory`) cannot
// hold fails at once with an InputError saying how much it needs, instead of in std::bad_alloc
// after the whole scene has been built.
//
// Counted: the Film (the beauty and every AOV of render/aov.h, whichever are written), and the
// largest of the buffers the output step converts it into (half-float copies of the EXR layers
// written, the 8-bit preview PNG, the --lod-png image; they are made one after the other).
// Not counted: per-thread tile state (a few KiB a thread), OpenEXR's and OpenImageIO's line
// buffers, and everything the scene itself loads (meshes, textures: checked where they load).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

// Bytes of a Film of width x height: 12 bytes of beauty and 4 per AOV float, a pixel.
std::uint64_t filmBytes(int width, int height);

// The images the output step makes from the film.
struct OutputImages {
  std::vector<std::string> exrLayers;  // output.aovs when an EXR is written; empty: none
  bool half = false;                   // EXR channels as half floats (converted copies)
  bool previewPng = false;             // an sRGB PNG of the beauty (-o *.png or --preview)
  bool lodPng = false;                 // --lod-png
};

// The largest buffer the output step allocates besides the film.
std::uint64_t outputImageBytes(int width, int height, const OutputImages& outputs);

// Film + the largest output buffer for the pixels rendered (desc.render.region, else
// desc.camera's resolution), against memoryLimit(): throws
// InputError "<desc.fileName>: <resolutionSource>: rendering W x H pixels (...) needs X, more
// than the memory limit of Y (set with --max-memory)". `resolutionSource` names where the
// resolution came from: "camera.resolution", or "--resolution" for the command line (or the
// region's: "render.region", "--region").
void requireRenderMemory(const SceneDesc& desc, const OutputImages& outputs,
                         const std::string& resolutionSource = "camera.resolution");

}  // namespace tessera
