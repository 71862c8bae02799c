// Scene hash, settings text, sample ranges and the time limit of partial and resumable renders
// (render_partial.h).
#include "tessera/cli/render_partial.h"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tessera/cli/default_scene.h"
#include "tessera/cli/version.h"

#include "tessera/cli/fnv1a.h"
#include "tessera/cli/scene_inputs.h"
#include "tessera/core/error.h"
#include "tessera/renderer/render/sampler_kind.h"

namespace tessera {

std::string sceneHash(const std::string& sceneText, const SceneDesc& desc) {
  std::uint64_t h = fnv1a(sceneText);
  for (const std::string& path : sceneInputFiles(desc)) {
    const InputFileStamp s = stampInputFile(path);
    const std::string stamp =
        s.exists ? std::to_string(s.size) + " " + std::to_string(s.contentHash) : "missing";
    h = fnv1a("\nfile " + stamp, h);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string renderSettingsText(const SceneDesc& desc, const std::string& camera,
                               const std::string& filter) {
  const nlohmann::json j = {{"spp", desc.render.spp},
                            {"seed", desc.render.seed},
                            {"sampler", samplerKindName(desc.render.sampler)},
                            {"max_depth", desc.render.maxDepth},
                            {"shadows", desc.render.shadows},
                            {"resolution", {desc.camera.width, desc.camera.height}},
                            {"camera", camera},
                            {"filter", filter},
                            {"aovs", desc.output.aovs},
                            {"half", desc.output.half}};
  return j.dump();
}

SampleRange parseSampleRange(const std::string& text, const std::string& source) {
  auto bad = [&]() {
    return InputError(source + ": expected A:B (samples A .. B-1, 0 <= A < B), got '" +
                      excerptForMessage(text) + "'");
  };
  SampleRange r;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, r.first);
  if (ec != std::errc() || p == text.data() || p == end || *p != ':') throw bad();
  const auto [q, ec2] = std::from_chars(p + 1, end, r.end);
  if (ec2 != std::errc() || q == p + 1 || q != end || r.first < 0 || r.end <= r.first) throw bad();
  return r;
}

RenderPart parseRenderPart(const std::string& text, const std::string& source) {
  RenderPart part;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, part.index);
  bool ok = ec == std::errc() && p != text.data() && p != end && *p == '/';
  if (ok) {
    const auto [q, ec2] = std::from_chars(p + 1, end, part.count);
    ok = ec2 == std::errc() && q == end && part.index >= 0 && part.index < part.count &&
         part.count <= 65536;
  }
  if (!ok)
    throw InputError(source + ": expected K/N (part K of N, 0 <= K < N <= 65536), got '" +
                     excerptForMessage(text) + "'");
  return part;
}

SampleRange requestedSamples(const std::optional<RenderPart>& part,
                             const std::optional<SampleRange>& range, int spp) {
  if (part) {
    const SampleRange r = part->of(0, spp);
    if (r.count() <= 0) throw InputError("--sample-part: more parts than samples per pixel");
    return r;
  }
  if (!range) return {0, spp};
  if (range->end > spp)
    throw InputError("--sample-range: " + std::to_string(range->first) + ":" +
                     std::to_string(range->end) + " goes past the " + std::to_string(spp) +
                     " samples per pixel of the render");
  return *range;
}

void printRenderStart(const Scene& scene, SampleRange requested, bool resumed) {
  const PixelRect rect = renderedRect(scene.camera, scene.render);
  const std::string what = scene.render.region
                               ? "region " + rectText(rect) + " (" + std::to_string(rect.width()) +
                                     "x" + std::to_string(rect.height()) + ") of "
                               : "";
  std::string samples = std::to_string(scene.render.spp) + " samples per pixel";
  if (requested.count() != scene.render.spp)
    samples = "samples " + std::to_string(requested.first) + ":" + std::to_string(requested.end) +
              " of " + samples;
  std::fprintf(stderr, "rendering %s%dx%d at %s%s\n", what.c_str(), scene.camera.width,
               scene.camera.height, samples.c_str(), resumed ? " (resumed)" : "");
}

std::string readSceneText(const std::string& scenePath) {
  if (scenePath.empty()) return kDefaultSceneJson;
  std::ifstream in(scenePath, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

PartialInfo describePart(const SceneDesc& desc, const Scene& scene, const std::string& sceneText,
                         const std::string& camera, const std::string& filter,
                         SampleRange requested, const std::vector<std::string>& args) {
  PartialInfo info;
  info.version = tesseraVersion();
  info.sceneHash = sceneHash(sceneText, desc);
  info.settings = renderSettingsText(desc, camera, filter);
  info.spp = desc.render.spp;
  info.seed = desc.render.seed;
  info.frameWidth = desc.camera.width;
  info.frameHeight = desc.camera.height;
  info.region = renderedRect(scene.camera, scene.render);
  info.requested = requested;
  info.aovs = desc.output.aovs;
  info.half = desc.output.half;
  info.args = args;
  info.cwd = std::filesystem::current_path().string();
  return info;
}

void loadResumeState(const std::string& path, const PartialInfo& expected, FilmSums& sums) {
  const PartialInfo state = readPartialExr(path, sums);
  const std::string name = excerptForMessage(path);
  if (state.sceneHash != expected.sceneHash)
    throw InputError(name +
                     ": the scene or one of its input files changed since the state was "
                     "written (scene hash " +
                     state.sceneHash + ", now " + expected.sceneHash + ")");
  if (state.settings != expected.settings || state.version != expected.version ||
      state.region != expected.region || state.requested != expected.requested)
    throw InputError(name + ": the state is of other render settings or another Tessera version");
}

std::string resumeStatePath(const std::string& output) {
  std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + ".resume.exr")).string();
}

TimeLimit::TimeLimit(double seconds, std::function<void()> stop) {
  thread_ = std::thread([this, seconds, stop = std::move(stop)] {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(seconds));
    if (!wake_.wait_until(lock, deadline, [this] { return done_; })) {
      reached_.store(true);
      stop();
    }
  });
}

TimeLimit::~TimeLimit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

}  // namespace tessera
