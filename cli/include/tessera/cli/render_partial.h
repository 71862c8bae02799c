// What `tessera render` needs for partial renders (--sample-range, --partial), checkpoints and
// --resume, and `tessera merge` for checking parts: the scene hash, the settings text parts
// must agree on, sample-range parsing, and the --time-limit timer.
//
// Thread-safety: the functions are pure or read files; TimeLimit runs one timer thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tessera/renderer/io/partial_exr.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

// FNV-1a (cli/fnv1a.h) of the scene file's bytes (`sceneText`), then of the size and content
// hash of every file the image depends on (sceneInputFiles, in its sorted order; a missing one
// as "missing"): two parts agree when the scene and its textures and meshes have the same
// bytes, wherever they are stored. 16 hex digits.
std::string sceneHash(const std::string& sceneText, const SceneDesc& desc);

// The settings a part's samples depend on besides the scene's bytes, after the command line's
// overrides, as one line of JSON: spp, seed, sampler, max depth, shadows, resolution, camera,
// texture filter, and the final image's layers and pixel type. Not the region, the sample range
// or the thread count: those differ between parts without changing any sample.
std::string renderSettingsText(const SceneDesc& desc, const std::string& camera,
                               const std::string& filter);

// "A:B" (0 <= A < B): samples A .. B-1. Throws InputError naming `source`.
SampleRange parseSampleRange(const std::string& text, const std::string& source);

// Part K of N equal parts of a range (--sample-part, --region-part "K/N").
struct RenderPart {
  int index = 0, count = 1;
  // Part `index` of [first, end): first + index (end - first) / count .. (index + 1) ...
  SampleRange of(int first, int end) const {
    const long long n = end - first;
    return {first + static_cast<int>(n * index / count),
            first + static_cast<int>(n * (index + 1) / count)};
  }
};
// "K/N" with 0 <= K < N <= 65536. Throws InputError naming `source`.
RenderPart parseRenderPart(const std::string& text, const std::string& source);

// The samples a render asks for: --sample-part, else --sample-range (checked against spp),
// else all of them.
SampleRange requestedSamples(const std::optional<RenderPart>& part,
                             const std::optional<SampleRange>& range, int spp);

// The "rendering ..." line: the frame or region, the samples, whether resumed.
void printRenderStart(const Scene& scene, SampleRange requested, bool resumed);

// The scene file's bytes (the embedded default scene's text for an empty path).
std::string readSceneText(const std::string& scenePath);

// The header of a part or state of this render: the scene hash and settings text above, the
// frame, the rendered rectangle, the samples requested, the output layers, `args` (the command
// line that decides the image) and the working directory.
PartialInfo describePart(const SceneDesc& desc, const Scene& scene, const std::string& sceneText,
                         const std::string& camera, const std::string& filter,
                         SampleRange requested, const std::vector<std::string>& args);

// Reads the sums of the state `path` into `sums` after checking that it belongs to the render
// `expected` describes (scene hash, settings, version, region, samples requested): InputError
// saying what differs otherwise.
void loadResumeState(const std::string& path, const PartialInfo& expected, FilmSums& sums);

// "<stem>.resume.exr" beside `output`: the state an interrupted full render leaves.
std::string resumeStatePath(const std::string& output);

// Calls `stop` once `seconds` have passed, unless destroyed first (joins its thread).
class TimeLimit {
 public:
  TimeLimit(double seconds, std::function<void()> stop);
  ~TimeLimit();
  TimeLimit(const TimeLimit&) = delete;
  TimeLimit& operator=(const TimeLimit&) = delete;
  bool reached() const { return reached_.load(); }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::atomic<bool> reached_{false};
  std::thread thread_;
};

}  // namespace tessera
