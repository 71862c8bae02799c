// Texel storage blocks: large ones mapped on their own and offered to transparent huge pages
// (texel_memory.h).
#include "tessera/texturing/texel_memory.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tessera::tex {

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

constexpr std::size_t roundUp(std::size_t n, std::size_t to) {
  return (n + to - 1) / to * to;
}

}  // namespace

void adviseHugePages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // madvise takes whole pages: the range shrinks to the pages it covers entirely.
  static const auto kPage = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = roundUp(start, kPage);
  if (bytes < kHugePage || first >= start + bytes) return;
  madvise(reinterpret_cast<void*>(first), (start + bytes - first) / kPage * kPage, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void* allocatePageBlock(std::size_t bytes, [[maybe_unused]] std::size_t hugeFrom) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= hugeFrom && bytes > 0) {
    // Map one huge page more than needed, then unmap the ends, so that the block starts on a
    // huge-page boundary (the kernel backs only aligned 2 MiB ranges with huge pages).
    const std::size_t size = roundUp(bytes, kHugePage);
    void* mapped =
        mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t aligned = roundUp(start, kHugePage);
    if (aligned > start) munmap(mapped, aligned - start);
    const std::size_t tail = start + size + kHugePage - (aligned + size);
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + size), tail);
    void* block = reinterpret_cast<void*>(aligned);
    adviseHugePages(block, size);
    return block;
  }
#endif
  return ::operator new(bytes);
}

void freePageBlock(void* block, std::size_t bytes, [[maybe_unused]] std::size_t hugeFrom) noexcept {
  if (!block) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= hugeFrom && bytes > 0) {
    munmap(block, roundUp(bytes, kHugePage));
    return;
  }
#endif
  ::operator delete(block);
}

}  // namespace tessera::tex
