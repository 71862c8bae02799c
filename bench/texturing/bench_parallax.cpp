// Height-field tracing for parallax mapping: height texels read per ray and time per ray of the
// linear search, relief mapping and the max-MIP traversal, on 512 x 512 bricks, noise and a flat
// field, for view rays at elevations 10..80 degrees above the surface (depth range 0.05 in
// (u, v), i.e. 25.6 texels). Compared at equal accuracy: the max-MIP traversal is exact on the
// piecewise-constant surface, and the linear and relief searches get the smallest power-of-two
// step count (8 .. 8192) with which at least 99% of the rays hit within half a texel (laterally)
// of the exact hit; that count is the `steps` counter. Single thread.
// `parallax-blend/...`: the max-MIP traversal through height_blend.h on the same rays: the
// bricks as a one-layer blend, bricks under noise by a mask ramping along u, and bricks under a
// layer without a field (height 1) by the same mask; beside `parallax/bricks/maxmip`, the cost
// of blending.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "height_field_support.h"
#include "tessera/texturing/height_blend.h"
#include "tessera/texturing/height_field.h"

namespace {

using namespace tessera::tex;

constexpr int kSize = 512;
constexpr int kRays = 4096;
constexpr double kDepthScale = 0.05;

enum class Field { Bricks, Noise, Flat };
const char* fieldName(Field f) {
  return f == Field::Bricks ? "bricks" : f == Field::Noise ? "noise" : "flat";
}

const HeightField& field(Field f) {
  static const std::map<Field, HeightField> fields = [] {
    const auto make = [](const std::vector<float>& h) {
      return HeightField::fromHeights(kSize, kSize, h.data(), WrapMode::Repeat, WrapMode::Repeat);
    };
    return std::map<Field, HeightField>{
        {Field::Bricks, make(testing::brickHeights(kSize, kSize, 7, 4))},
        {Field::Noise, make(testing::noiseHeights(kSize, kSize))},
        {Field::Flat, make(testing::flatHeights(kSize, kSize))}};
  }();
  return fields.at(f);
}

std::vector<HeightRay> rays(double elevation) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<HeightRay> out;
  for (int i = 0; i < kRays; ++i) {
    const double u = unit(rng), v = unit(rng);
    out.push_back(testing::viewRay(u, v, elevation, 6.283185307179586 * unit(rng), kDepthScale));
  }
  return out;
}

// Fraction of rays whose hit lies within half a texel (Chebyshev, in (u, v)) of the exact one.
double accuracy(const HeightField& f, const std::vector<HeightRay>& rs,
                const HeightTraceOptions& o) {
  int good = 0;
  for (const HeightRay& r : rs) {
    const HeightHit exact = traceHeightField(f, r, {HeightTraceMethod::MaxMip});
    const HeightHit hit = traceHeightField(f, r, o);
    const double d = std::max(std::abs(hit.u - exact.u), std::abs(hit.v - exact.v)) * kSize;
    good += hit.outcome == exact.outcome && d <= 0.5;
  }
  return static_cast<double>(good) / static_cast<double>(rs.size());
}

int equalAccuracySteps(const HeightField& f, const std::vector<HeightRay>& rs,
                       HeightTraceMethod method) {
  int steps = 8;
  while (steps < 8192 && accuracy(f, rs, {method, steps, 8}) < 0.99) steps *= 2;
  return steps;
}

// The timed loop every case shares: each ray traced by `trace` (returning a HeightHit) once
// to count its fetches, then as often as Google Benchmark asks; fetches and time per ray.
template <class Trace>
void timeRays(benchmark::State& state, const std::vector<HeightRay>& rs, Trace trace) {
  long long fetches = 0;
  for (const HeightRay& r : rs) fetches += trace(r).fetches;
  double sink = 0;
  for (auto _ : state) {
    for (const HeightRay& r : rs) sink += trace(r).t;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * kRays);
  state.counters["fetches/ray"] = static_cast<double>(fetches) / kRays;
  state.counters["time/ray"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kRays,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void traceBenchmark(benchmark::State& state, Field which, HeightTraceMethod method,
                    double elevation) {
  const HeightField& f = field(which);
  const std::vector<HeightRay> rs = rays(elevation);
  HeightTraceOptions options{method, 32, 8};
  if (method != HeightTraceMethod::MaxMip) options.steps = equalAccuracySteps(f, rs, method);
  timeRays(state, rs, [&](const HeightRay& r) { return traceHeightField(f, r, options); });
  state.counters["steps"] = method == HeightTraceMethod::MaxMip ? 0 : options.steps;
  state.counters["accuracy"] = accuracy(f, rs, options);
}

// The top layer's coverage ramps from 0 to 1 across each period along u (over weights).
class RampWeights final : public HeightWeights {
 public:
  void weights(double u, double, float* w) const override {
    const auto m = static_cast<float>(u - std::floor(u));
    w[0] = 1.0f - m;
    w[1] = m;
  }
};

// One layer, all of it.
class OneWeight final : public HeightWeights {
 public:
  void weights(double, double, float* w) const override { w[0] = 1.0f; }
};

enum class Blend { BricksAlone, BricksNoise, BricksSurface };
const char* blendName(Blend b) {
  return b == Blend::BricksAlone   ? "bricks"
         : b == Blend::BricksNoise ? "bricks+noise"
                                   : "bricks+surface";
}

void blendBenchmark(benchmark::State& state, Blend which, double elevation) {
  static const RampWeights ramp;
  static const OneWeight one;
  HeightBlend blend;
  blend.count = 2;
  blend.weights = &ramp;
  blend.fields = {&field(Field::Bricks),
                  which == Blend::BricksSurface ? nullptr : &field(Field::Noise)};
  if (which == Blend::BricksAlone) {  // through the blend's code path, the single field's hits
    blend.count = 1;
    blend.weights = &one;
  }
  const std::vector<HeightRay> rs = rays(elevation);
  const HeightTraceOptions options{HeightTraceMethod::MaxMip};
  timeRays(state, rs,
           [&](const HeightRay& r) { return traceBlendedHeightField(blend, r, options); });
}

void registerAll() {
  for (Field which : {Field::Bricks, Field::Noise, Field::Flat}) {
    for (double elevation : {10.0, 20.0, 40.0, 60.0, 80.0}) {
      for (HeightTraceMethod method :
           {HeightTraceMethod::Linear, HeightTraceMethod::Relief, HeightTraceMethod::MaxMip}) {
        const std::string name = std::string("parallax/") + fieldName(which) + "/" +
                                 heightTraceMethodName(method) + "/" +
                                 std::to_string(static_cast<int>(elevation)) + "deg";
        benchmark::RegisterBenchmark(name.c_str(), traceBenchmark, which, method, elevation)
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  for (Blend which : {Blend::BricksAlone, Blend::BricksNoise, Blend::BricksSurface}) {
    for (double elevation : {10.0, 40.0, 80.0}) {
      const std::string name = std::string("parallax-blend/") + blendName(which) + "/maxmip/" +
                               std::to_string(static_cast<int>(elevation)) + "deg";
      benchmark::RegisterBenchmark(name.c_str(), blendBenchmark, which, elevation)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

const bool kRegistered = (registerAll(), true);

}  // namespace

BENCHMARK_MAIN();
