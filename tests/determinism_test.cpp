// Determinism (label: determinism): the same scene, spp, seed and sampler give bit-identical
// images at 1 and 2 threads (with each sampler kind), and a different seed or sampler gives a
// different image.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "tessera/cli/default_scene.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera::test {
namespace {

Film renderDefault(int threads, uint64_t seed, SamplerKind sampler = kDefaultSamplerKind) {
  SceneDesc desc = parseScene(parseJsonText(kDefaultSceneJson, "default"), "default", "");
  desc.camera.width = 96;
  desc.camera.height = 60;
  desc.render.spp = 8;
  desc.render.threads = threads;
  desc.render.seed = seed;
  desc.render.sampler = sampler;
  Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats stats;
  Film f = renderScene(scene, stats);
  EXPECT_EQ(stats.threads, threads);
  return f;
}

// A textured grazing plane with every texture filtered by `filter`.
Film renderGrazingPlane(int threads, const char* filter,
                        SamplerKind sampler = kDefaultSamplerKind) {
  SceneDesc desc = parseSceneFile("scenes/filtering/grazing-plane.json");
  for (TextureDecl& t : desc.textures) t.filter = filter;
  desc.camera.width = 80;
  desc.camera.height = 48;
  desc.render.spp = 4;
  desc.render.threads = threads;
  desc.render.sampler = sampler;
  tex::FilterOptions options;
  tex::parseFilterMode(filter, options.mode);
  Scene scene = buildScene(desc, options);
  RenderStats stats;
  return renderScene(scene, stats);
}

template <typename Planes>
bool sameBits(const Planes& a, const Planes& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(typename Planes::value_type)) == 0;
}

// Every test runs with each sampler kind (render/sampler_kind.h).
class DeterminismOfSampler : public ::testing::TestWithParam<SamplerKind> {};

TEST_P(DeterminismOfSampler, ThreadCountDoesNotChangeAnyBit) {
  const Film one = renderDefault(1, 5, GetParam());
  const Film two = renderDefault(2, 5, GetParam());
  EXPECT_TRUE(sameBits(one.beauty, two.beauty));
  EXPECT_TRUE(sameBits(one.aovs, two.aovs));  // every AOV
}

TEST_P(DeterminismOfSampler, SeedChangesTheNoise) {
  const Film a = renderDefault(2, 5, GetParam());
  const Film b = renderDefault(2, 6, GetParam());
  EXPECT_FALSE(sameBits(a.beauty, b.beauty));
}

TEST_P(DeterminismOfSampler, StochasticFilterThreadCountDoesNotChangeAnyBit) {
  const Film one = renderGrazingPlane(1, "ewa-stochastic", GetParam());
  const Film two = renderGrazingPlane(2, "ewa-stochastic", GetParam());
  EXPECT_TRUE(sameBits(one.beauty, two.beauty));
  EXPECT_TRUE(sameBits(one.aovs, two.aovs));
}

INSTANTIATE_TEST_SUITE_P(Samplers, DeterminismOfSampler,
                         ::testing::Values(SamplerKind::PaddedSobol, SamplerKind::Independent),
                         [](const auto& info) {
                           return info.param == SamplerKind::PaddedSobol ? "PaddedSobol"
                                                                         : "Independent";
                         });

// The sampler kind is part of what the image depends on.
TEST(Determinism, SamplerChangesTheNoise) {
  const Film a = renderDefault(2, 5, SamplerKind::PaddedSobol);
  const Film b = renderDefault(2, 5, SamplerKind::Independent);
  EXPECT_FALSE(sameBits(a.beauty, b.beauty));
}

// Stochastic texture filtering draws its random numbers from each sample's own sequence:
// still independent of the thread count, and they are used (the image is not the
// expectation's).
TEST(Determinism, StochasticFilterThreadCountDoesNotChangeAnyBit) {
  const Film one = renderGrazingPlane(1, "ewa-stochastic");
  const Film two = renderGrazingPlane(2, "ewa-stochastic");
  EXPECT_TRUE(sameBits(one.beauty, two.beauty));
  EXPECT_TRUE(sameBits(one.aovs, two.aovs));
  EXPECT_FALSE(sameBits(one.beauty, renderGrazingPlane(2, "ewa-weightmap-1d").beauty));
}

}  // namespace
}  // namespace tessera::test
