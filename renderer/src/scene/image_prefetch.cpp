// Concurrent decoding of the images a scene builder is about to load (image_prefetch.h).
#include "image_prefetch.h"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>

namespace tessera::scene_detail {

std::string imageKey(const std::string& source, const tex::TextureDesc& desc) {
  return source + (desc.colorSpace == tex::ColorSpace::Srgb ? "|srgb|" : "|linear|") +
         std::to_string(static_cast<int>(desc.wrapU)) + "," +
         std::to_string(static_cast<int>(desc.wrapV));
}

void ImagePrefetch::decode(const std::vector<ImageRequest>& requests, std::size_t budget,
                           int threads, double& seconds) {
  std::vector<const ImageRequest*> todo;
  std::set<std::string> seen;
  for (const ImageRequest& r : requests) {
    if (!decoded_.count(r.key) && seen.insert(r.key).second) todo.push_back(&r);
  }
  threads = std::max(1, threads);
  // One image alone gains nothing from being decoded ahead; no budget means no limit to share.
  if (todo.size() < 2 || threads < 2 || budget == 0) return;
  const auto start = std::chrono::steady_clock::now();

  // The budget as reservations: a load in flight reserves its limit, a decoded image its
  // memory, so reserved <= budget at all times (a load's limit is a share of what is free, and
  // a decoded image's memory is at most the limit it was loaded with).
  std::uint64_t reserved = 0;
  for (const auto& [key, d] : decoded_) reserved += d.image->memoryBytes();
  std::mutex mutex;
  std::vector<Decoded> results(todo.size());
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      const ImageRequest& r = *todo[i];
      tex::TextureDesc desc = r.desc;
      {
        const std::lock_guard lock(mutex);
        const std::uint64_t free = budget > reserved ? budget - reserved : 0;
        desc.maxBytes = static_cast<std::size_t>(free / static_cast<std::uint64_t>(threads));
        reserved += desc.maxBytes;
      }
      if (desc.maxBytes == 0) return;  // nothing left: 0 would mean "no limit"
      std::shared_ptr<const tex::Texture> image;
      try {
        image = r.bytes ? tex::loadTextureFromMemory(r.bytes->data(), r.bytes->size(), r.name, desc)
                        : tex::loadTexture(r.file, desc);
      } catch (const tex::TextureError&) {
        // Left to the serial load, which reports it.
      }
      const std::lock_guard lock(mutex);
      reserved -= desc.maxBytes;
      if (image) {
        reserved += image->memoryBytes();
        results[i] = {std::move(image), desc.maxBytes};
      }
    });
  });
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (results[i].image) decoded_.emplace(todo[i]->key, std::move(results[i]));
  }
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::shared_ptr<const tex::Texture> ImagePrefetch::take(const std::string& key,
                                                        std::size_t budget) {
  const auto it = decoded_.find(key);
  if (it == decoded_.end()) return nullptr;
  Decoded d = std::move(it->second);
  decoded_.erase(it);
  // Loaded within d.limit, so its load needed at most that: within `budget` too when
  // d.limit <= budget (budget 0: no limit).
  if (budget != 0 && d.limit > budget) return nullptr;
  return d.image;
}

}  // namespace tessera::scene_detail
