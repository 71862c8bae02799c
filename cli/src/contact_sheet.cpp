#include "tessera/cli/contact_sheet.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "tessera/core/error.h"
#include "tessera/renderer/io/image_output.h"
#include "tessera/texturing/color_space.h"

namespace tessera {

namespace {

// A 5 x 7 bitmap font: 7 rows top to bottom, bit 4 = leftmost column.
struct Glyph {
  char c;
  std::array<unsigned char, 7> rows;
};

constexpr Glyph kFont[] = {
    {' ', {0, 0, 0, 0, 0, 0, 0}},
    {'-', {0, 0, 0, 0x1F, 0, 0, 0}},
    {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},
    {',', {0, 0, 0, 0, 0x0C, 0x04, 0x08}},
    {':', {0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}},
    {'=', {0, 0, 0x1F, 0, 0x1F, 0, 0}},
    {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},
    {'_', {0, 0, 0, 0, 0, 0, 0x1F}},
    {'|', {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'a', {0, 0, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},
    {'b', {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E}},
    {'c', {0, 0, 0x0E, 0x10, 0x10, 0x11, 0x0E}},
    {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},
    {'e', {0, 0, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'f', {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},
    {'g', {0, 0, 0x0F, 0x11, 0x0F, 0x01, 0x0E}},
    {'h', {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}},
    {'i', {0x04, 0, 0x0C, 0x04, 0x04, 0x04, 0x0E}},
    {'j', {0x02, 0, 0x06, 0x02, 0x02, 0x12, 0x0C}},
    {'k', {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}},
    {'l', {0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'m', {0, 0, 0x1A, 0x15, 0x15, 0x11, 0x11}},
    {'n', {0, 0, 0x16, 0x19, 0x11, 0x11, 0x11}},
    {'o', {0, 0, 0x0E, 0x11, 0x11, 0x11, 0x0E}},
    {'p', {0, 0, 0x1E, 0x11, 0x1E, 0x10, 0x10}},
    {'q', {0, 0, 0x0D, 0x13, 0x0F, 0x01, 0x01}},
    {'r', {0, 0, 0x16, 0x19, 0x10, 0x10, 0x10}},
    {'s', {0, 0, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},
    {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},
    {'u', {0, 0, 0x11, 0x11, 0x11, 0x13, 0x0D}},
    {'v', {0, 0, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'w', {0, 0, 0x11, 0x11, 0x15, 0x15, 0x0A}},
    {'x', {0, 0, 0x11, 0x0A, 0x04, 0x0A, 0x11}},
    {'y', {0, 0, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
    {'z', {0, 0, 0x1F, 0x02, 0x04, 0x08, 0x1F}},
};

const Glyph& glyphFor(char c) {
  const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const Glyph& g : kFont) {
    if (g.c == lower) return g;
  }
  for (const Glyph& g : kFont) {
    if (g.c == '?') return g;
  }
  return kFont[0];
}

// A display-referred RGB raster in [0, 1].
class Canvas {
 public:
  Canvas(int w, int h, glm::vec3 background)
      : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h, background) {}
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, glm::vec3 c) {
    if (x >= 0 && y >= 0 && x < w_ && y < h_) px_[static_cast<std::size_t>(y) * w_ + x] = c;
  }
  glm::vec3 get(int x, int y) const { return px_[static_cast<std::size_t>(y) * w_ + x]; }

  // Text with its top-left corner at (x, y); each font pixel becomes scale x scale pixels.
  void text(int x, int y, const std::string& s, int scale, glm::vec3 color) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Glyph& g = glyphFor(s[i]);
      const int gx = x + static_cast<int>(i) * 6 * scale;
      for (int row = 0; row < 7; ++row) {
        for (int col = 0; col < 5; ++col) {
          if (!(g.rows[row] & (0x10 >> col))) continue;
          for (int sy = 0; sy < scale; ++sy)
            for (int sx = 0; sx < scale; ++sx)
              set(gx + col * scale + sx, y + row * scale + sy, color);
        }
      }
    }
  }

  void outline(int x, int y, int w, int h, glm::vec3 color) {
    for (int i = 0; i < w; ++i) {
      set(x + i, y, color);
      set(x + i, y + h - 1, color);
    }
    for (int j = 0; j < h; ++j) {
      set(x, y + j, color);
      set(x + w - 1, y + j, color);
    }
  }

  std::vector<unsigned char> bytes() const {
    std::vector<unsigned char> out(px_.size() * 3);
    for (std::size_t i = 0; i < px_.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        out[i * 3 + c] =
            static_cast<unsigned char>(std::lround(std::clamp(px_[i][c], 0.0f, 1.0f) * 255.0f));
      }
    }
    return out;
  }

 private:
  int w_, h_;
  std::vector<glm::vec3> px_;
};

glm::vec3 displayColor(const glm::vec3& linear) {
  if (!std::isfinite(linear.x) || !std::isfinite(linear.y) || !std::isfinite(linear.z)) {
    return glm::vec3(1.0f, 0.0f, 1.0f);
  }
  return {tex::linearToSrgb(linear.x), tex::linearToSrgb(linear.y), tex::linearToSrgb(linear.z)};
}

constexpr int kMargin = 6;
constexpr int kGap = 4;

struct Layout {
  int tileW, tileH, scale, labelH, titleH;
  int rowH() const { return labelH + tileH + kGap; }
  int tileX(int column) const { return kMargin + column * (tileW + kGap); }
};

void drawRow(Canvas& canvas, const ContactSheet& sheet, const SheetRow& row, const Layout& L,
             int top) {
  canvas.text(L.tileX(0), top + 2, row.label, L.scale, glm::vec3(0.95f));
  const int y0 = top + L.labelH;
  const Film& film = *row.film;
  const CropRect& crop = sheet.crop;
  for (int y = 0; y < L.tileH; ++y) {
    for (int x = 0; x < L.tileW; ++x) {
      canvas.set(L.tileX(0) + x, y0 + y, displayColor(film.beauty[film.index(x, y)]));
      const int cx = std::min(crop.x + x / sheet.zoom, film.width - 1);
      const int cy = std::min(crop.y + y / sheet.zoom, film.height - 1);
      canvas.set(L.tileX(1) + x, y0 + y, displayColor(film.beauty[film.index(cx, cy)]));
      const glm::vec3 heat =
          row.error ? heatColor(row.error->at(x, y) / std::max(sheet.errorScale, 1e-12f))
                    : glm::vec3(0.0f);
      canvas.set(L.tileX(2) + x, y0 + y, heat);
    }
  }
  canvas.outline(L.tileX(0) + crop.x - 1, y0 + crop.y - 1, crop.width + 2, crop.height + 2,
                 glm::vec3(1.0f, 0.85f, 0.1f));
  if (!row.error) canvas.text(L.tileX(2) + 4, y0 + 4, "(reference)", L.scale, glm::vec3(0.6f));
}

}  // namespace

glm::vec3 heatColor(float t) {
  static const glm::vec3 stops[] = {{0.0f, 0.0f, 0.0f},
                                    {0.35f, 0.05f, 0.55f},
                                    {0.85f, 0.15f, 0.15f},
                                    {1.0f, 0.85f, 0.1f},
                                    {1.0f, 1.0f, 1.0f}};
  const float s = std::clamp(std::isfinite(t) ? t : 1.0f, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(3, static_cast<int>(s));
  const float f = s - static_cast<float>(i);
  return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

CropRect chooseCrop(const Plane& score, int zoom) {
  if (zoom < 1) throw std::invalid_argument("chooseCrop: zoom must be >= 1");
  const int W = score.width, H = score.height;
  CropRect best{0, 0, std::max(1, W / zoom), std::max(1, H / zoom)};
  // Summed-area table with a zero first row and column.
  std::vector<double> sat(static_cast<std::size_t>(W + 1) * (H + 1), 0.0);
  auto S = [&](int x, int y) -> double& { return sat[static_cast<std::size_t>(y) * (W + 1) + x]; };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      S(x + 1, y + 1) = score.at(x, y) + S(x, y + 1) + S(x + 1, y) - S(x, y);
  double bestSum = -1.0;
  for (int y = 0; y + best.height <= H; ++y) {
    for (int x = 0; x + best.width <= W; ++x) {
      const int x1 = x + best.width, y1 = y + best.height;
      const double sum = S(x1, y1) - S(x, y1) - S(x1, y) + S(x, y);
      if (sum > bestSum + 1e-12 * std::abs(bestSum)) {
        bestSum = sum;
        best.x = x;
        best.y = y;
      }
    }
  }
  return best;
}

std::vector<unsigned char> drawContactSheet(const ContactSheet& sheet, int& width, int& height) {
  if (sheet.rows.empty() || !sheet.rows[0].film)
    throw std::invalid_argument("contact sheet: no rows");
  Layout L{};
  L.tileW = sheet.rows[0].film->width;
  L.tileH = sheet.rows[0].film->height;
  width = 2 * kMargin + 3 * L.tileW + 2 * kGap;
  L.scale = width >= 560 ? 2 : 1;
  L.labelH = 7 * L.scale + 6;
  L.titleH = 2 * L.labelH;
  height = kMargin + L.titleH + static_cast<int>(sheet.rows.size()) * L.rowH() + kMargin;
  Canvas canvas(width, height, glm::vec3(0.12f));
  canvas.text(kMargin, kMargin, sheet.title, L.scale, glm::vec3(1.0f));
  const std::string columns = "render | crop x" + std::to_string(sheet.zoom) + " | error heat map";
  canvas.text(kMargin, kMargin + L.labelH, columns, L.scale, glm::vec3(0.7f));
  for (std::size_t r = 0; r < sheet.rows.size(); ++r) {
    const SheetRow& row = sheet.rows[r];
    if (!row.film || row.film->width != L.tileW || row.film->height != L.tileH) {
      throw std::invalid_argument("contact sheet: rows differ in size");
    }
    drawRow(canvas, sheet, row, L, kMargin + L.titleH + static_cast<int>(r) * L.rowH());
  }
  return canvas.bytes();
}

void writeContactSheet(const std::string& path, const ContactSheet& sheet) {
  int w = 0, h = 0;
  const std::vector<unsigned char> pixels = drawContactSheet(sheet, w, h);
  writeRgb8Png(path, w, h, pixels);
}

}  // namespace tessera
