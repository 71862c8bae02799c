// Storage for texels: the allocator of MIP levels and of the float levels a pyramid is built
// from (namespace tessera::tex).
//
// Two things differ from std::allocator, both for the cost of loading large textures:
// - Large blocks (kLargeTexelBlock bytes and more) are mapped on their own, aligned to 2 MiB,
//   and offered to the kernel's transparent huge pages (madvise MADV_HUGEPAGE, Linux): filling
//   a 2048^2 level then takes a few page faults instead of thousands (page faults are
//   a large share of load time, especially in virtual machines). Where the kernel declines,
//   they are ordinary pages. Smaller blocks come from operator new.
// - Elements are default-initialised: resize() leaves bytes and floats unwritten (they are
//   overwritten by the decoder or the downsampler anyway), so no pass zeroes them first.
//   Whoever resizes writes every element (MIP levels: the texels, then the zeroed padding).
// Thread-safety: as operator new. Failure: std::bad_alloc.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>

namespace tessera::tex {

inline constexpr std::size_t kLargeTexelBlock = std::size_t(4) << 20;

// Offers the pages of [p, p + bytes) not yet written to the kernel's transparent huge pages
// (Linux MADV_HUGEPAGE; elsewhere, or where the kernel declines, nothing changes): for large
// buffers from any allocator, called before they are first written. Only the whole 2 MiB
// ranges inside get huge pages. Advice only: never fails.
void adviseHugePages(void* p, std::size_t bytes) noexcept;

// A block of `bytes` bytes (aligned for any texel type), and its release (the same `bytes` and
// `hugeFrom`): blocks of `hugeFrom` bytes and more are mapped on their own, aligned to 2 MiB and
// rounded up to whole huge pages, and offered to them; smaller ones come from operator new.
void* allocatePageBlock(std::size_t bytes, std::size_t hugeFrom);
void freePageBlock(void* block, std::size_t bytes, std::size_t hugeFrom) noexcept;

// The texel storage's blocks: huge pages from kLargeTexelBlock bytes.
inline void* allocateTexelBlock(std::size_t bytes) {
  return allocatePageBlock(bytes, kLargeTexelBlock);
}
inline void freeTexelBlock(void* block, std::size_t bytes) noexcept {
  freePageBlock(block, bytes, kLargeTexelBlock);
}

// std::allocator's interface over allocatePageBlock: blocks of HugeFrom bytes and more on huge
// pages of their own. Elements are value-initialised, as by std::allocator.
template <class T, std::size_t HugeFrom>
struct PageBlockAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = PageBlockAllocator<U, HugeFrom>;
  };
  PageBlockAllocator() = default;
  template <class U>
  PageBlockAllocator(const PageBlockAllocator<U, HugeFrom>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocatePageBlock(n * sizeof(T), HugeFrom));
  }
  void deallocate(T* p, std::size_t n) noexcept { freePageBlock(p, n * sizeof(T), HugeFrom); }
  friend bool operator==(const PageBlockAllocator&, const PageBlockAllocator&) { return true; }
};

// The texel storage's allocator: huge pages from kLargeTexelBlock bytes, and elements
// default-initialised (see the top of this file).
template <class T>
struct TexelAllocator : PageBlockAllocator<T, kLargeTexelBlock> {
  template <class U>
  struct rebind {
    using other = TexelAllocator<U>;
  };
  TexelAllocator() = default;
  template <class U>
  TexelAllocator(const TexelAllocator<U>&) noexcept {}
  // Default-initialisation: value-initialising construction (zeroing) is what this skips.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
};

}  // namespace tessera::tex
