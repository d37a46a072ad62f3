// Per-thread working memory kept between calls (scratch.hpp).
#include "scratch.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <new>

namespace vc::imgproc::detail {

namespace {
struct Buffer {
  struct Free {
    void operator()(std::byte* p) const { ::operator delete[](p, std::align_val_t{64}); }
  };
  std::unique_ptr<std::byte[], Free> data;
  std::size_t bytes = 0;
};
thread_local Buffer buffers[kScratchSlots];
}  // namespace

void* thread_scratch(ScratchSlot slot, std::size_t bytes) {
  Buffer& b = buffers[slot];
  if (bytes > b.bytes) {
    b.data.reset();
    const std::size_t grown = std::max(bytes, b.bytes + b.bytes / 2);
    b.data.reset(static_cast<std::byte*>(::operator new[](grown, std::align_val_t{64})));
    b.bytes = grown;
  }
  return b.data.get();
}

void trim_thread_scratch() {
  for (Buffer& b : buffers)
    if (b.bytes > kScratchKeepBytes) {
      b.data.reset();
      b.bytes = 0;
    }
}

}  // namespace vc::imgproc::detail
