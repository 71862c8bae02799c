// Internal to the scene builder: images decoded ahead of the builder's serial pass, several at
// a time. The builder visits textures one after another (its messages, indices and memory
// accounting depend on that order); decoding a scene's images one after another leaves all but
// one core idle for what is often most of the scene's load time. So the builder first names
// the images it is about to load (ImageRequest), decode() reads them concurrently, and the
// serial pass then take()s each decoded image where it would have loaded it.
//
// The cache never changes a result: an image is used only where its serial load would have
// succeeded with the same pixels (the same file or bytes, colour space and wrap modes), and
// every failure -- unreadable file, budget exceeded -- is left to the serial load, which then
// reports it exactly as without the cache.
//
// Memory: the images decoded at the same time share what is left of the budget (each load
// gets an equal part of it as its limit, tex::TextureDesc::maxBytes), decoded images count
// against it until taken, so the cache never holds or allocates more than the budget.
// Thread-safety: one builder uses it from one thread; decode() runs its loads on `threads`
// worker threads of its own task arena. Allocation: the decoded images until taken.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::scene_detail {

// An image the builder will load: a file, or encoded bytes held by the caller (which must
// outlive decode()), with the texture description it will be loaded with (maxBytes unused).
struct ImageRequest {
  std::string key;  // how the builder will ask for it: imageKey()
  std::string file;
  const std::vector<unsigned char>* bytes = nullptr;  // instead of file
  std::string name;                                   // bytes: the name for messages
  tex::TextureDesc desc;
};

// The cache key of an image source ("file:<path>" or "embedded:<name>") loaded with `desc`.
std::string imageKey(const std::string& source, const tex::TextureDesc& desc);

class ImagePrefetch {
 public:
  // Decodes the requests not already held (the first of duplicate keys), at most `threads` at
  // a time, within `budget` bytes (what the scene's images may still use; 0: no image is
  // decoded ahead). Adds the wall time spent to `seconds`.
  void decode(const std::vector<ImageRequest>& requests, std::size_t budget, int threads,
              double& seconds);
  // The image decoded for `key`, removed from the cache, when its load needed at most `budget`
  // bytes (so that the serial load would have succeeded); null otherwise.
  std::shared_ptr<const tex::Texture> take(const std::string& key, std::size_t budget);

 private:
  struct Decoded {
    std::shared_ptr<const tex::Texture> image;
    std::size_t limit = 0;  // the maxBytes it was loaded with
  };
  std::map<std::string, Decoded> decoded_;
};

}  // namespace tessera::scene_detail
