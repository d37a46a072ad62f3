// Image memory (image_memory.hpp): large blocks from the kernel (mmap, huge pages advised),
// kept in a bounded cache when their image is destroyed. Under AddressSanitizer the blocks
// come from operator new instead and are poisoned while cached, and beyond the requested
// size while in use, so ASan still sees every overflow and use after free of an image.
#include "vc/core/image_memory.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <mutex>
#include <new>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define VC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VC_ASAN 1
#endif
#endif

#if defined(VC_ASAN)
#include <sanitizer/asan_interface.h>
#elif defined(__linux__)
#include <sys/mman.h>
#define VC_MMAP 1
#endif

namespace vc {
namespace {

constexpr std::align_val_t kAlign{64};

struct Block {
  std::byte* p = nullptr;
  std::size_t capacity = 0;
};

// Blocks are kept oldest first; the limit and the counters are guarded by the same mutex.
struct Cache {
  std::mutex mutex;
  std::vector<Block> blocks;
  std::size_t bytes = 0;
  std::size_t limit = kDefaultImageCacheLimitBytes;
  std::size_t hits = 0, misses = 0;
  Cache() { blocks.reserve(kImageCacheMaxBlocks + 1); }  // so that caching never allocates
};

// Never destroyed: an Image with static storage may be freed after any static destructor.
Cache& cache() {
  static Cache* c = new Cache;
  return *c;
}

#if defined(VC_MMAP)
constexpr std::size_t kHugePage = std::size_t(2) << 20;

// A mapping of `capacity` bytes; from 2 MiB up it starts on a 2 MiB boundary and is
// advised for transparent huge pages.
std::byte* system_allocate(std::size_t capacity) {
  const bool huge = capacity >= kHugePage;
  const std::size_t span = capacity + (huge ? kHugePage : 0);
  void* m = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) return nullptr;
  auto* p = static_cast<std::byte*>(m);
  if (huge) {
    const auto addr = reinterpret_cast<std::uintptr_t>(p);
    const std::size_t head = (kHugePage - addr % kHugePage) % kHugePage;
    if (head) munmap(p, head);
    if (kHugePage - head) munmap(p + head + capacity, kHugePage - head);
    p += head;
#if defined(MADV_HUGEPAGE)
    madvise(p, capacity, MADV_HUGEPAGE);  // advice only: without THP, small pages
#endif
  }
  return p;
}
void system_free(Block b) {
  munmap(b.p, b.capacity);
}
void mark_in_use(Block, std::size_t) {}
void mark_cached(Block) {}
#else
std::byte* system_allocate(std::size_t capacity) {
  return static_cast<std::byte*>(::operator new(capacity, kAlign, std::nothrow));
}
void system_free(Block b) {
  ::operator delete(b.p, kAlign);
}
#if defined(VC_ASAN)
void mark_in_use(Block b, std::size_t bytes) {
  ASAN_UNPOISON_MEMORY_REGION(b.p, bytes);
  ASAN_POISON_MEMORY_REGION(b.p + bytes, b.capacity - bytes);
}
void mark_cached(Block b) {
  ASAN_POISON_MEMORY_REGION(b.p, b.capacity);
}
#else
void mark_in_use(Block, std::size_t) {}
void mark_cached(Block) {}
#endif
#endif

// Drops the oldest blocks until the cache is within its bounds; returns them in `out`.
std::size_t evict(Cache& c, std::array<Block, kImageCacheMaxBlocks + 1>& out) {
  std::size_t n = 0, k = 0;
  while (k < c.blocks.size() && (c.bytes > c.limit || c.blocks.size() - k > kImageCacheMaxBlocks)) {
    c.bytes -= c.blocks[k].capacity;
    out[n++] = c.blocks[k++];
  }
  c.blocks.erase(c.blocks.begin(), c.blocks.begin() + std::ptrdiff_t(k));
  return n;
}

void release(const std::array<Block, kImageCacheMaxBlocks + 1>& out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    mark_in_use(out[i], out[i].capacity);  // ASan: give it back addressable
    system_free(out[i]);
  }
}

}  // namespace

void set_image_cache_limit(std::size_t bytes) {
  auto& c = cache();
  std::array<Block, kImageCacheMaxBlocks + 1> out;
  std::size_t n = 0;
  {
    std::lock_guard lock(c.mutex);
    c.limit = bytes;
    n = evict(c, out);
  }
  release(out, n);
}

std::size_t image_cache_limit() {
  auto& c = cache();
  std::lock_guard lock(c.mutex);
  return c.limit;
}

void trim_image_cache() {
  auto& c = cache();
  std::vector<Block> all;
  {
    std::lock_guard lock(c.mutex);
    all.swap(c.blocks);
    c.blocks.reserve(kImageCacheMaxBlocks + 1);
    c.bytes = 0;
  }
  for (const Block& b : all) {
    mark_in_use(b, b.capacity);
    system_free(b);
  }
}

ImageCacheStats image_cache_stats() {
  auto& c = cache();
  std::lock_guard lock(c.mutex);
  return {c.bytes, c.blocks.size(), c.hits, c.misses};
}

namespace detail {

std::size_t image_block_capacity(std::size_t bytes) {
  if (bytes < kImageCacheMinBytes) return bytes;
  const std::size_t grain = std::size_t(1) << (std::bit_width(bytes) - 4);
  if (bytes > std::size_t(-1) - grain) throw std::bad_alloc();
  return (bytes + grain - 1) / grain * grain;
}

std::byte* allocate_image_bytes(std::size_t bytes) {
  const std::size_t capacity = image_block_capacity(bytes);
  if (capacity < kImageCacheMinBytes)
    return static_cast<std::byte*>(::operator new(capacity, kAlign));
  auto& c = cache();
  {
    std::lock_guard lock(c.mutex);
    // The most recently cached block of the class: its pages are the likeliest in cache.
    for (std::size_t i = c.blocks.size(); i-- > 0;)
      if (c.blocks[i].capacity == capacity) {
        const Block b = c.blocks[i];
        c.blocks.erase(c.blocks.begin() + std::ptrdiff_t(i));
        c.bytes -= capacity;
        ++c.hits;
        mark_in_use(b, bytes);
        return b.p;
      }
    ++c.misses;
  }
  std::byte* p = system_allocate(capacity);
  if (!p) {  // out of address space or memory: give back what the cache holds, once
    trim_image_cache();
    p = system_allocate(capacity);
    if (!p) throw std::bad_alloc();
  }
  mark_in_use({p, capacity}, bytes);
  return p;
}

void free_image_bytes(std::byte* p, std::size_t bytes) noexcept {
  if (!p) return;
  const std::size_t capacity = image_block_capacity(bytes);
  if (capacity < kImageCacheMinBytes) return ::operator delete(p, kAlign);
  auto& c = cache();
  std::array<Block, kImageCacheMaxBlocks + 1> out;
  std::size_t n = 0;
  {
    std::lock_guard lock(c.mutex);
    if (capacity <= c.limit) {
      mark_cached({p, capacity});
      c.blocks.push_back({p, capacity});  // within the reserved capacity: never allocates
      c.bytes += capacity;
      n = evict(c, out);
    } else {
      out[n++] = {p, capacity};
    }
  }
  release(out, n);
}

}  // namespace detail
}  // namespace vc
