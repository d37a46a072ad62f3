#pragma once
// The memory behind Image<T>: 64-byte-aligned blocks, and a bounded cache of large ones.
//
// A block of at least kImageCacheMinBytes (256 KiB) is rounded up to a size class (1/8 of
// its power of two, so at most 12.5 % more) and, when the image that owned it is destroyed,
// kept in a process-wide cache instead of going back to the C library. The next image of the
// same class takes it back with its pages already mapped: a loop that calls a returning form
// (`auto out = negate(view);`) pays the page faults of its output once, not on every call.
// (glibc returns large blocks to the kernel or cannot reuse them when small allocations lie
// between them, so every such call page-faulted its whole output.) New large blocks are
// mapped with transparent huge pages where the kernel offers them (Linux madvise), so a
// first touch takes 512 times fewer faults.
//
// Bounds: the cache holds at most image_cache_limit() bytes (default 256 MiB) and
// kImageCacheMaxBlocks blocks; beyond that the least recently cached blocks are released
// first. trim_image_cache() releases them all; a limit of 0 turns the cache off. All of it is
// thread-safe. Reused pixels are uninitialised, as a fresh Image's are.

#include <cstddef>

namespace vc {

inline constexpr std::size_t kImageCacheMinBytes = std::size_t(256) << 10;
inline constexpr std::size_t kImageCacheMaxBlocks = 64;
inline constexpr std::size_t kDefaultImageCacheLimitBytes = std::size_t(256) << 20;

struct ImageCacheStats {
  std::size_t cached_bytes = 0;   // capacity of the blocks held now
  std::size_t cached_blocks = 0;  // blocks held now
  std::size_t hits = 0;           // large allocations served from the cache, since start
  std::size_t misses = 0;         // large allocations that took new memory, since start
};

// Sets the most bytes the cache may hold (releasing blocks beyond it now); 0 disables it.
void set_image_cache_limit(std::size_t bytes);
std::size_t image_cache_limit();
// Releases every cached block to the operating system.
void trim_image_cache();
ImageCacheStats image_cache_stats();

namespace detail {
// The capacity a request of `bytes` is given (its size class; small requests unchanged).
std::size_t image_block_capacity(std::size_t bytes);
// A 64-byte-aligned block of at least `bytes` (> 0); throws std::bad_alloc when out of memory.
std::byte* allocate_image_bytes(std::size_t bytes);
// Gives back a block from allocate_image_bytes(bytes) (same `bytes`); p may be null.
void free_image_bytes(std::byte* p, std::size_t bytes) noexcept;
}  // namespace detail

}  // namespace vc
