// The ycbcr420 map codec (map_codec.h): Y'CbCr of the file's R'G'B' code values (ITU-R BT.601-7
// and BT.709-6 matrices: Y' = Kr R' + (1 - Kr - Kb) G' + Kb B', Cb = (B' - Y') / (2 (1 - Kb)),
// Cr = (R' - Y') / (2 (1 - Kr))), full or limited ("studio") range, 4:2:0 chroma subsampling and
// quantisation to a chosen number of levels.
//
// Chroma: each sample is the box mean of its 2 x 2 luma block (fewer texels in the last column
// or row of an odd size) and is sited at the centre of the texels it averages (JPEG/JFIF,
// MPEG-1 siting; an odd size's last sample sits on its one column or row). Reconstruction is
// separable linear interpolation between sample centres, clamped at the borders.
//
// File layout (one grey channel, planar): rows 0 .. H-1 hold Y' (an odd width gets one column
// repeating the last), rows H .. H + ceil(H/2) - 1 hold Cb in columns 0 .. ceil(W/2) - 1 and Cr
// in the next ceil(W/2) columns; W and H are in the file's "TesseraCodec" text.
#include <cmath>

#include "map_codec_detail.h"

namespace tessera::tex::detail {

namespace {

struct Matrix {
  float kr, kb;
};

Matrix matrixOf(YCbCrMatrix m) {
  return m == YCbCrMatrix::Bt601 ? Matrix{0.299f, 0.114f} : Matrix{0.2126f, 0.0722f};
}

// The codes a component may take: offset .. offset + span.
struct CodeRange {
  int offset, span;
};

CodeRange rangeOf(const MapCodecParams& p, bool chroma) {
  if (p.range == YCbCrRange::Full) return {0, maxCode(p.bits)};
  const int s = 1 << (p.bits - 8);  // BT.601/709 limited range: Y' 16..235, C 16..240 (8-bit)
  return {16 * s, (chroma ? 224 : 219) * s};
}

int levelsOf(const MapCodecParams& p, bool chroma) {
  const int levels = chroma ? p.chromaLevels : p.lumaLevels;
  return levels == 0 ? rangeOf(p, chroma).span + 1 : levels;
}

// Quantiser of one component: level index q in [0, L-1] <-> code offset + round(q span / (L-1)).
// Luma value y = q / (L-1); chroma c = (q - floor(L/2)) / (L-1), so that c = 0 is a level.
struct Quantiser {
  CodeRange range;
  int levels;
  bool chroma;

  std::uint16_t encode(float v) const {
    const float steps = static_cast<float>(levels - 1);
    const long centre = chroma ? levels / 2 : 0;
    const float scaled = std::isfinite(v) ? v * steps : 0.0f;
    const long q = std::clamp(centre + std::lround(scaled), 0L, static_cast<long>(levels - 1));
    return static_cast<std::uint16_t>(
        range.offset + std::lround(static_cast<double>(q) * range.span / (levels - 1)));
  }
  float decode(std::uint16_t code) const {
    const double q0 = (static_cast<double>(code) - range.offset) * (levels - 1) / range.span;
    const long q = std::clamp(std::lround(q0), 0L, static_cast<long>(levels - 1));
    const long centre = chroma ? levels / 2 : 0;
    return static_cast<float>(q - centre) / static_cast<float>(levels - 1);
  }
};

Quantiser quantiser(const MapCodecParams& p, bool chroma) {
  return {rangeOf(p, chroma), levelsOf(p, chroma), chroma};
}

float clamp01(float v) {
  return v > 0.0f ? std::min(v, 1.0f) : 0.0f;
}

// Per luma coordinate along one axis of n texels: the two chroma samples around it and the
// weight of the second (linear interpolation between sample centres, clamped at the ends).
struct Tap {
  int j0, j1;
  float w1;
};

std::vector<Tap> upsamplingTaps(int n) {
  const int nc = (n + 1) / 2;
  const auto centre = [n](int j) {
    return 0.5f * static_cast<float>(2 * j + std::min(2 * j + 1, n - 1));
  };
  std::vector<Tap> taps(n);
  for (int x = 0; x < n; ++x) {
    const int j0 = static_cast<int>(std::floor((static_cast<float>(x) - 0.5f) / 2.0f));
    if (j0 < 0) {
      taps[x] = {0, 0, 0.0f};
    } else if (j0 >= nc - 1) {
      taps[x] = {nc - 1, nc - 1, 0.0f};
    } else {
      const float w = (static_cast<float>(x) - centre(j0)) / (centre(j0 + 1) - centre(j0));
      taps[x] = {j0, j0 + 1, std::clamp(w, 0.0f, 1.0f)};
    }
  }
  return taps;
}

}  // namespace

void checkYCbCrParams(const MapCodecParams& p) {
  for (const bool chroma : {false, true}) {
    const int levels = chroma ? p.chromaLevels : p.lumaLevels;
    const int most = rangeOf(p, chroma).span + 1;
    if (levels != 0 && (levels < 2 || levels > most))
      throw TextureError(std::string("ycbcr420: ") + (chroma ? "chroma" : "luma") +
                         " levels must be in 2.." + std::to_string(most) + " for " +
                         std::to_string(p.bits) + "-bit " +
                         (p.range == YCbCrRange::Full ? "full" : "limited") + " range, not " +
                         std::to_string(levels));
  }
}

EncodedMap encodeYCbCr420(const MapCodecParams& params, const MapImage& rgb) {
  const int w = rgb.width, h = rgb.height, cw = (w + 1) / 2, ch = (h + 1) / 2;
  const Matrix m = matrixOf(params.matrix);
  const Quantiser qy = quantiser(params, false), qc = quantiser(params, true);
  EncodedMap e;
  e.codec = MapCodec::YCbCr420;
  e.params = params;
  e.width = w;
  e.height = h;
  e.fileWidth = std::max(w, 2 * cw);
  e.fileHeight = h + ch;
  e.fileChannels = 1;
  e.codes.assign(static_cast<std::size_t>(e.fileWidth) * e.fileHeight, 0);
  // Full-resolution chroma, then its box means.
  std::vector<float> cb(static_cast<std::size_t>(w) * h), cr(cb.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float r = clamp01(rgb.at(x, y, 0)), g = clamp01(rgb.at(x, y, 1));
      const float b = clamp01(rgb.at(x, y, 2));
      const float luma = m.kr * r + (1.0f - m.kr - m.kb) * g + m.kb * b;
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      cb[i] = (b - luma) / (2.0f * (1.0f - m.kb));
      cr[i] = (r - luma) / (2.0f * (1.0f - m.kr));
      e.codes[static_cast<std::size_t>(y) * e.fileWidth + x] = qy.encode(luma);
    }
    for (int x = w; x < e.fileWidth; ++x)  // padding column of an odd width
      e.codes[static_cast<std::size_t>(y) * e.fileWidth + x] =
          e.codes[static_cast<std::size_t>(y) * e.fileWidth + w - 1];
  }
  for (int j = 0; j < ch; ++j) {
    for (int i = 0; i < cw; ++i) {
      float sb = 0.0f, sr = 0.0f;
      int count = 0;
      for (int y = 2 * j; y < std::min(2 * j + 2, h); ++y) {
        for (int x = 2 * i; x < std::min(2 * i + 2, w); ++x) {
          sb += cb[static_cast<std::size_t>(y) * w + x];
          sr += cr[static_cast<std::size_t>(y) * w + x];
          ++count;
        }
      }
      std::uint16_t* row = &e.codes[static_cast<std::size_t>(h + j) * e.fileWidth];
      row[i] = qc.encode(sb / static_cast<float>(count));
      row[cw + i] = qc.encode(sr / static_cast<float>(count));
    }
  }
  return e;
}

MapImage decodeYCbCr420(const EncodedMap& e) {
  const int w = e.width, h = e.height, cw = (w + 1) / 2, ch = (h + 1) / 2;
  if (e.fileWidth != std::max(w, 2 * cw) || e.fileHeight != h + ch)
    throw TextureError("ycbcr420: the encoded image is " + std::to_string(e.fileWidth) + " x " +
                       std::to_string(e.fileHeight) + ", a " + std::to_string(w) + " x " +
                       std::to_string(h) + " map needs " + std::to_string(std::max(w, 2 * cw)) +
                       " x " + std::to_string(h + ch));
  checkYCbCrParams(e.params);
  const Matrix m = matrixOf(e.params.matrix);
  const Quantiser qy = quantiser(e.params, false), qc = quantiser(e.params, true);
  std::vector<float> cb(static_cast<std::size_t>(cw) * ch), cr(cb.size());
  for (int j = 0; j < ch; ++j) {
    const std::uint16_t* row = &e.codes[static_cast<std::size_t>(h + j) * e.fileWidth];
    for (int i = 0; i < cw; ++i) {
      cb[static_cast<std::size_t>(j) * cw + i] = qc.decode(row[i]);
      cr[static_cast<std::size_t>(j) * cw + i] = qc.decode(row[cw + i]);
    }
  }
  const std::vector<Tap> tx = upsamplingTaps(w), ty = upsamplingTaps(h);
  const auto bilinear = [&](const std::vector<float>& plane, const Tap& a, const Tap& b) {
    const auto at = [&](int i, int j) { return plane[static_cast<std::size_t>(j) * cw + i]; };
    const float top = (1.0f - a.w1) * at(a.j0, b.j0) + a.w1 * at(a.j1, b.j0);
    const float bottom = (1.0f - a.w1) * at(a.j0, b.j1) + a.w1 * at(a.j1, b.j1);
    return (1.0f - b.w1) * top + b.w1 * bottom;
  };
  MapImage out;
  out.width = w;
  out.height = h;
  out.channels = 3;
  out.values.resize(static_cast<std::size_t>(w) * h * 3);
  const float kg = 1.0f - m.kr - m.kb, scale = codeScale(e.params.bits);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float luma = qy.decode(e.codes[static_cast<std::size_t>(y) * e.fileWidth + x]);
      const float b = luma + 2.0f * (1.0f - m.kb) * bilinear(cb, tx[x], ty[y]);
      const float r = luma + 2.0f * (1.0f - m.kr) * bilinear(cr, tx[x], ty[y]);
      const float g = (luma - m.kr * r - m.kb * b) / kg;
      // Rounded to the file's precision, as the texture a renderer loads holds them.
      float* p = &out.values[(static_cast<std::size_t>(y) * w + x) * 3];
      p[0] = toCode(r, e.params.bits) * scale;
      p[1] = toCode(g, e.params.bits) * scale;
      p[2] = toCode(b, e.params.bits) * scale;
    }
  }
  return out;
}

}  // namespace tessera::tex::detail
