// OpenImageIO's TextureSystem through the texturing library's OpenImageIO module
// (image_io_abi.h), so that the tools need not link OpenImageIO themselves.
#include "oiio_filter.h"

#include "image_io_module.h"

namespace tessera::tex {

void writeTxFile(const std::string& path, int width, int height, int channels,
                 const float* pixels) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  if (!t.writeTiledTexture(path.c_str(), width, height, channels, pixels))
    throw TextureError(path + ": make_texture failed: " + detail::imageIoError(t));
}

struct OiioTextureFilter::State {
  const TesseraImageIoTable& table;
  TesseraTextureSystem* system;
  ~State() { table.closeTextureSystem(system); }
};

OiioTextureFilter::OiioTextureFilter(const std::string& txPath) {
  const TesseraImageIoTable& t = detail::imageIoTable();
  TesseraTextureSystem* system = t.openTextureSystem(txPath.c_str());
  if (system == nullptr)
    throw TextureError(txPath + ": OpenImageIO cannot open texture: " + detail::imageIoError(t));
  state_.reset(new State{t, system});
}

OiioTextureFilter::~OiioTextureFilter() = default;

Rgba OiioTextureFilter::lookup(const Footprint& fp) {
  const float footprint[6] = {fp.u, fp.v, fp.dudx, fp.dvdx, fp.dudy, fp.dvdy};
  float result[3];
  state_->table.textureLookup(state_->system, footprint, result);
  return {result[0], result[1], result[2], 1.0f};
}

}  // namespace tessera::tex
