// HeightField: level 0 from a texture channel or raw heights, the maximum-MIP pyramid, and the
// point and gradient lookups with the field's wrap modes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "tessera/texturing/height_field.h"

namespace tessera::tex {
namespace {

// Texel index along one axis for texel coordinate x (texels, unwrapped) under `wrap`; -1 for
// Black outside the image.
int wrapIndex(long long x, int size, WrapMode wrap) {
  switch (wrap) {
    case WrapMode::Repeat: {
      const long long m = x % size;
      return static_cast<int>(m < 0 ? m + size : m);
    }
    case WrapMode::Mirror: {
      const long long period = 2LL * size;
      long long m = x % period;
      if (m < 0) m += period;
      return static_cast<int>(m < size ? m : period - 1 - m);
    }
    case WrapMode::Clamp:
      return static_cast<int>(std::clamp<long long>(x, 0, size - 1));
    case WrapMode::Black:
      return x < 0 || x >= size ? -1 : static_cast<int>(x);
  }
  return 0;
}

// floor() of a texel coordinate, kept within what wrapIndex's arithmetic takes.
long long texelFloor(double x) {
  return static_cast<long long>(std::floor(std::clamp(x, -1.0e15, 1.0e15)));
}

// The bilinear interpolation of w x h heights at texel coordinates (x, y) (texel centres at
// half-integers), with the wrap modes; Black reads 0 outside.
double bilinearAt(const float* heights, int w, int h, WrapMode wrapU, WrapMode wrapV, double x,
                  double y) {
  const double fx = x - 0.5, fy = y - 0.5;
  const long long x0 = texelFloor(fx), y0 = texelFloor(fy);
  const double ax = fx - static_cast<double>(x0), ay = fy - static_cast<double>(y0);
  const auto at = [&](long long tx, long long ty) {
    const int ix = wrapIndex(tx, w, wrapU), iy = wrapIndex(ty, h, wrapV);
    return ix < 0 || iy < 0 ? 0.0
                            : static_cast<double>(heights[static_cast<std::size_t>(iy) * w + ix]);
  };
  return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
         ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
}

}  // namespace

const char* heightTraceMethodName(HeightTraceMethod method) {
  switch (method) {
    case HeightTraceMethod::Linear:
      return "linear";
    case HeightTraceMethod::Relief:
      return "relief";
    case HeightTraceMethod::MaxMip:
      return "maxmip";
  }
  return "unknown";
}

bool heightTraceMethodFromName(const char* name, HeightTraceMethod& method) {
  for (HeightTraceMethod m :
       {HeightTraceMethod::Linear, HeightTraceMethod::Relief, HeightTraceMethod::MaxMip}) {
    if (name != nullptr && std::strcmp(name, heightTraceMethodName(m)) == 0) {
      method = m;
      return true;
    }
  }
  return false;
}

HeightField HeightField::fromHeights(int width, int height, const float* heights, WrapMode wrapU,
                                     WrapMode wrapV) {
  if (width <= 0 || height <= 0 || width > kMaxTextureSide || height > kMaxTextureSide ||
      static_cast<long long>(width) * height > kMaxTexturePixels) {
    throw TextureError("height field: bad size " + std::to_string(width) + " x " +
                       std::to_string(height));
  }
  if (heights == nullptr) throw TextureError("height field: no heights");
  HeightField field;
  field.width_ = width;
  field.height_ = height;
  field.wrapU_ = wrapU;
  field.wrapV_ = wrapV;
  Level base;
  base.width = width;
  base.height = height;
  base.heights.assign(heights, heights + static_cast<std::size_t>(width) * height);
  for (float& h : base.heights) {
    if (!std::isfinite(h)) throw TextureError("height field: non-finite height");
    h = std::clamp(h, 0.0f, 1.0f);
  }
  field.levels_.push_back(std::move(base));
  field.buildPyramid();
  return field;
}

HeightField HeightField::fromTexture(const Texture& texture, int channel, int upsample) {
  if (channel < 0 || channel > 3) {
    throw TextureError("height field: channel " + std::to_string(channel) + " outside 0..3");
  }
  if (upsample < 1 || upsample > 16 ||
      static_cast<long long>(texture.width()) * upsample > kMaxTextureSide ||
      static_cast<long long>(texture.height()) * upsample > kMaxTextureSide) {
    throw TextureError("height field: upsampling factor " + std::to_string(upsample) +
                       " outside 1..16 or beyond the largest texture");
  }
  const std::vector<float> rgba = texture.levelRgba(0);
  std::vector<float> heights(rgba.size() / 4);
  for (std::size_t i = 0; i < heights.size(); ++i) heights[i] = rgba[4 * i + channel];
  const TextureDesc& desc = texture.desc();
  if (upsample == 1) {
    return fromHeights(texture.width(), texture.height(), heights.data(), desc.wrapU, desc.wrapV);
  }
  // Each texel of the finer grid: the bilinear height at its centre.
  const int w = texture.width() * upsample, h = texture.height() * upsample;
  std::vector<float> fine(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      fine[static_cast<std::size_t>(y) * w + x] = static_cast<float>(
          bilinearAt(heights.data(), texture.width(), texture.height(), desc.wrapU, desc.wrapV,
                     (x + 0.5) / upsample, (y + 0.5) / upsample));
    }
  }
  return fromHeights(w, h, fine.data(), desc.wrapU, desc.wrapV);
}

// Level k + 1 texel (x, y) = max of level k texels 2x, 2x + 1 (those inside level k) by
// 2y, 2y + 1: by induction the maximum of level 0 over [x 2^(k+1), (x + 1) 2^(k+1)) clipped to
// the image, since ceil(ceil(W / 2^k) / 2) = ceil(W / 2^(k+1)).
void HeightField::buildPyramid() {
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& fine = levels_.back();
    Level coarse;
    coarse.width = (fine.width + 1) / 2;
    coarse.height = (fine.height + 1) / 2;
    coarse.heights.resize(static_cast<std::size_t>(coarse.width) * coarse.height);
    for (int y = 0; y < coarse.height; ++y) {
      const int y1 = std::min(2 * y + 1, fine.height - 1);
      for (int x = 0; x < coarse.width; ++x) {
        const int x1 = std::min(2 * x + 1, fine.width - 1);
        const auto at = [&](int fx, int fy) {
          return fine.heights[static_cast<std::size_t>(fy) * fine.width + fx];
        };
        coarse.heights[static_cast<std::size_t>(y) * coarse.width + x] = std::max(
            std::max(at(2 * x, 2 * y), at(x1, 2 * y)), std::max(at(2 * x, y1), at(x1, y1)));
      }
    }
    levels_.push_back(std::move(coarse));
  }
}

float HeightField::heightAt(float u, float v) const {
  if (levels_.empty() || !std::isfinite(u) || !std::isfinite(v)) return 0.0f;
  const int x = wrapIndex(texelFloor(static_cast<double>(u) * width_), width_, wrapU_);
  const int y = wrapIndex(texelFloor(static_cast<double>(v) * height_), height_, wrapV_);
  return x < 0 || y < 0 ? 0.0f : texel(0, x, y);
}

void HeightField::gradient(float u, float v, float& dhdu, float& dhdv) const {
  dhdu = 0.0f;
  dhdv = 0.0f;
  if (levels_.empty() || !std::isfinite(u) || !std::isfinite(v)) return;
  const std::vector<float>& h = levels_[0].heights;
  const double x = static_cast<double>(u) * width_, y = static_cast<double>(v) * height_;
  const auto at = [&](double px, double py) {
    return bilinearAt(h.data(), width_, height_, wrapU_, wrapV_, px, py);
  };
  // Central differences one texel apart, converted from per-texel to per-unit-(u, v).
  dhdu = static_cast<float>((at(x + 0.5, y) - at(x - 0.5, y)) * width_);
  dhdv = static_cast<float>((at(x, y + 0.5) - at(x, y - 0.5)) * height_);
}

double HeightField::bilinearHeight(double x, double y) const {
  if (levels_.empty() || !std::isfinite(x) || !std::isfinite(y)) return 0.0;
  return bilinearAt(levels_[0].heights.data(), width_, height_, wrapU_, wrapV_, x, y);
}

}  // namespace tessera::tex
