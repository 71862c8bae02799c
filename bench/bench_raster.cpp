// Time per triangle and per texel of tessera::raster's two traversals — scanline (a division per
// pixel) and constant-depth lines (a division per line; exact at pixel centres, and the
// thesis' "on-line" form sampled on the iso-depth line) — over triangle sizes of 16 to 100 000
// pixels and five orientations of their iso-depth lines (horizontal, 3 degrees off horizontal,
// diagonal, vertical, and a triangle parallel to the image plane), with the fragment either
// storing its UV (the interpolation's cost alone) or filtering a 512^2 texture by EWA with a
// weight map over the analytic footprint (tex::sample, about one texel per pixel). One triangle set
// up and drawn per iteration; operation counters compiled out (NoCounters). Ratios:
// bench/raster-ratios.py.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tessera/raster/constant_depth.h"
#include "tessera/raster/scanline.h"
#include "tessera/raster/texture_lookup.h"
#include "tessera/raster/triangle_setup.h"

namespace {

using namespace tessera;
using namespace tessera::raster;

constexpr int kW = 1024, kH = 768;
const Projection kProj{900.0, 900.0, kW / 2.0, kH / 2.0};
const Viewport kVp{kW, kH};
constexpr double kNear = 0.01;
constexpr double kSizes[] = {16, 250, 4000, 100000};

struct Orientation {
  const char* name;
  double tiltDegrees, phiDegrees;  // plane turned from facing the camera, about this image axis
};
// phi: direction of the depth gradient in the image (0 = along x: vertical iso-depth lines).
constexpr Orientation kOrientations[] = {
    {"horizontal", 60, 90}, {"near-horizontal", 60, 87}, {"diagonal", 60, 45},
    {"vertical", 60, 0},    {"face-on", 0, 0},
};

using Tri = std::array<ViewVertex<2>, 3>;

// uvScale: the texture's repeats across the triangle's circumcircle.
Tri makeTriangle(double radius, const Orientation& o, double uvScale = 1.0) {
  const double tilt = o.tiltDegrees * M_PI / 180, phi = o.phiDegrees * M_PI / 180;
  const glm::dvec3 axis(std::cos(phi), std::sin(phi), 0.0);  // the depth changes along it
  const glm::dvec3 n = std::cos(tilt) * glm::dvec3(0, 0, -1) + std::sin(tilt) * axis;
  const glm::dvec3 t1 = glm::normalize(glm::cross(n, glm::dvec3(-axis.y, axis.x, 0.0)));
  const glm::dvec3 t2 = glm::normalize(glm::cross(n, t1));
  const glm::dvec3 c(0, 0, 4);
  Tri t;
  for (int k = 0; k < 3; ++k) {
    const double a = M_PI / 2 + k * 2 * M_PI / 3;
    t[k].position = c + radius * (std::cos(a) * t1 + std::sin(a) * t2);
    t[k].attributes = {0.5 + uvScale * std::cos(a), 0.5 + uvScale * std::sin(a)};
  }
  return t;
}

double pixelCount(const Tri& t) {
  NoCounters none;
  double n = 0;
  clipAndSetup<2>(t, kProj, kVp, kNear, none, [&](const TriangleSetup<2>& s) {
    rasterizeScanline(s, none, [&](const Fragment<2>&) { n += 1; });
  });
  return n;
}

// The triangle of about `pixels` covered pixels (radius found by bisection on the count).
Tri sizedTriangle(double pixels, const Orientation& o) {
  double lo = 1e-4, hi = 3.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    (pixelCount(makeTriangle(mid, o)) < pixels ? lo : hi) = mid;
  }
  // About one texel of the 512^2 texture per pixel: the circumradius is ~0.88 sqrt(pixels).
  return makeTriangle(hi, o, 0.88 * std::sqrt(pixels) / 512.0);
}

const tex::Texture& benchTexture() {
  static const std::shared_ptr<const tex::Texture> texture = [] {
    const int n = 512;
    std::vector<float> px(static_cast<std::size_t>(n) * n * 3);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int c = 0; c < 3; ++c)
          px[(static_cast<std::size_t>(y) * n + x) * 3 + c] =
              0.5f + 0.5f * std::sin(0.37f * x * (c + 1) + 0.23f * y);
    return tex::Texture::fromPixels(n, n, 3, px.data(), tex::TextureDesc{});
  }();
  return *texture;
}

enum class Walk { Scanline, ConstantDepth, OnLine };

template <Walk kWalk, bool kTextured>
void drawTriangle(benchmark::State& state) {
  const Orientation& o = kOrientations[state.range(1)];
  const Tri tri = sizedTriangle(kSizes[state.range(0)], o);
  std::vector<glm::vec4> color(static_cast<std::size_t>(kW) * kH);
  const tex::FilterOptions filter;  // EWA with the 2D weight map
  tex::prepareFilter(filter);
  const tex::Texture& texture = benchTexture();
  NoCounters none;
  double pixels = 0;
  for (auto _ : state) {
    clipAndSetup<2>(tri, kProj, kVp, kNear, none, [&](const TriangleSetup<2>& s) {
      auto fragment = [&](const Fragment<2>& f) {
        glm::vec4& out = color[static_cast<std::size_t>(f.y) * kW + f.x];
        if constexpr (kTextured) {
          const tex::Rgba c = sampleAt(texture, s, f, 0, filter);
          out = glm::vec4(c.r, c.g, c.b, static_cast<float>(f.invW));
        } else {
          out = glm::vec4(f.attributes[0], f.attributes[1], 0.0f, f.invW);
        }
      };
      if constexpr (kWalk == Walk::ConstantDepth) {
        rasterizeConstantDepth(s, none, fragment);
      } else if constexpr (kWalk == Walk::OnLine) {
        rasterizeConstantDepth<LineSampling::OnLine>(s, none, fragment);
      } else {
        rasterizeScanline(s, none, fragment);
      }
    });
    benchmark::DoNotOptimize(color.data());
    benchmark::ClobberMemory();
  }
  const double texels = pixelCount(tri);
  OpCounters c;
  clipAndSetup<2>(tri, kProj, kVp, kNear, c, [&](const TriangleSetup<2>& s) {
    if constexpr (kWalk == Walk::ConstantDepth) {
      rasterizeConstantDepth(s, c, [](const Fragment<2>&) {});
    } else if constexpr (kWalk == Walk::OnLine) {
      rasterizeConstantDepth<LineSampling::OnLine>(s, c, [](const Fragment<2>&) {});
    } else {
      rasterizeScanline(s, c, [](const Fragment<2>&) {});
    }
  });
  pixels = texels * static_cast<double>(state.iterations());
  state.counters["texels"] = texels;
  state.counters["lines"] = static_cast<double>(c.linesWalked);
  state.counters["divisions"] = static_cast<double>(c.divisions);
  state.counters["visited"] = static_cast<double>(c.pixelsVisited);
  state.counters["ns_per_texel"] =
      benchmark::Counter(pixels * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(o.name);
}

}  // namespace

// Registered interleaved (each size and orientation: both traversals next to each other), so
// that a loaded machine disturbs the two sides of each ratio alike.
int main(int argc, char** argv) {
  for (int s = 0; s < 4; ++s) {
    for (int o = 0; o < 5; ++o) {
      const std::string suffix =
          "/size:" + std::to_string(static_cast<int>(kSizes[s])) + "/" + kOrientations[o].name;
      auto add = [&](const std::string& name, void (*fn)(benchmark::State&)) {
        benchmark::RegisterBenchmark((name + suffix).c_str(), fn)->Args({s, o});
      };
      add("scanline/uv", drawTriangle<Walk::Scanline, false>);
      add("constant-depth/uv", drawTriangle<Walk::ConstantDepth, false>);
      add("on-line/uv", drawTriangle<Walk::OnLine, false>);
      add("scanline/ewa", drawTriangle<Walk::Scanline, true>);
      add("constant-depth/ewa", drawTriangle<Walk::ConstantDepth, true>);
      add("on-line/ewa", drawTriangle<Walk::OnLine, true>);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
