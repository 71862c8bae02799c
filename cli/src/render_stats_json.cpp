// The `--stats-json` report of `tessera render` (render_stats_json.h).
#include "tessera/cli/render_stats_json.h"

#include <sys/resource.h>

#include <nlohmann/json.hpp>
#include <variant>

#include "tessera/core/isa.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/render/sampler_kind.h"

namespace tessera {

namespace {

// The most memory the process has held so far (resident set), in bytes; 0 if unknown.
uint64_t peakResidentBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0 || usage.ru_maxrss < 0) return 0;
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

// One entry of the stats' "textures": what an image holds and the memory it takes as stored.
nlohmann::json textureStats(const std::string& name, const std::string& source,
                            const tex::Texture& t) {
  return {{"name", name},
          {"path", source},
          {"width", t.width()},
          {"height", t.height()},
          {"channels", t.channels()},
          {"type", tex::texelTypeName(t.texelType())},
          {"levels", t.levelCount()},
          {"bytes", t.memoryBytes()},
          {"streamed", t.streamed()}};
}

// Every texture of the scene (the environment map included) and their total memory.
void addTextureStats(nlohmann::json& j, const Scene& scene) {
  nlohmann::json list = nlohmann::json::array();
  std::uint64_t total = 0;
  for (const SceneTexture& t : scene.textures) {
    list.push_back(textureStats(t.name, t.source, *t.image));
    total += t.image->memoryBytes();
  }
  if (scene.environmentMap) {
    std::string file;
    for (const LightDecl& l : scene.lights)
      if (const auto* e = std::get_if<EnvironmentLightDesc>(&l.kind); e && !e->file.empty())
        file = e->file;
    list.push_back(textureStats("environment", file, *scene.environmentMap));
    total += scene.environmentMap->memoryBytes();
  }
  j["texture_bytes"] = total;
  j["textures"] = std::move(list);
  // The streamed textures' tile cache: its budget and what the render read through it.
  if (scene.textureCache) {
    const tex::TextureCache::Stats c = scene.textureCache->stats();
    j["texture_cache"] = {{"max_bytes", scene.textureCache->maxBytes()},
                          {"bytes", c.memoryBytes},
                          {"bytes_read", c.bytesRead},
                          {"tiles_read", c.tilesRead},
                          {"tiles_peak", c.tilesPeak},
                          {"files", c.files},
                          {"failed_lookups", c.failedLookups}};
  }
}

}  // namespace

void writeRenderStats(const std::string& path, const RenderStats& s, uint64_t memoryLimitBytes,
                      const Scene& scene) {
  nlohmann::json j = {{"seconds", s.seconds},
                      {"build_seconds", s.buildSeconds},
                      {"load_seconds", s.loadSeconds},
                      {"texture_load_seconds", s.textureLoadSeconds},
                      {"cpu_seconds", s.cpuSeconds},
                      {"paths_per_cpu_s", s.cpuSeconds > 0 ? s.paths / s.cpuSeconds : 0.0},
                      {"paths", s.paths},
                      {"rays", s.rays},
                      {"paths_per_s", s.seconds > 0 ? s.paths / s.seconds : 0.0},
                      {"rays_per_s", s.seconds > 0 ? s.rays / s.seconds : 0.0},
                      {"spp", s.spp},
                      {"spp_requested", s.sppRequested},
                      {"interrupted", s.interrupted},
                      {"threads", s.threads},
                      {"sampler", samplerKindName(scene.render.sampler)},
                      {"isa", isaClonesName()},
                      {"invalid_samples", s.invalidSamples},
                      {"triangles", s.triangles},
                      {"unique_triangles", s.uniqueTriangles},
                      {"instances", s.instances},
                      {"instanced_triangles", s.instancedTriangles},
                      {"memory_limit_bytes", memoryLimitBytes},
                      {"peak_rss_bytes", peakResidentBytes()}};
  if (const auto& r = scene.render.region) j["region"] = {r->x0, r->y0, r->x1, r->y1};
  addTextureStats(j, scene);
  writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace tessera
