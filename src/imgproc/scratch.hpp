#pragma once
// Working memory that a thread keeps between calls. Large buffers freed at the end of a call
// go back to the kernel (glibc unmaps them), and the next call page-faults them in again:
// 30 % of a labelling of 1080p noise, and most of a 21 × 21 erosion's time. A slot holds one
// buffer per thread; its contents are undefined on return, and it stays valid until the same
// thread asks for the same slot again. Slots grown past kScratchKeepBytes are freed by
// trim_thread_scratch(). Results never depend on it.
#include <cstddef>

namespace vc::imgproc::detail {

enum ScratchSlot : int {
  kScratchMorphBand,   // a morphology band's rows (worker threads)
  kScratchMorphTemp1,  // morphologyEx's intermediate images (the calling thread)
  kScratchMorphTemp2,
  kScratchMorphIterate,  // the ping-pong image of iterated passes
  kScratchSlots
};
inline constexpr std::size_t kScratchKeepBytes = std::size_t(64) << 20;

// 64-byte aligned room for `bytes` bytes.
void* thread_scratch(ScratchSlot slot, std::size_t bytes);
template <class T>
T* thread_scratch(ScratchSlot slot, std::size_t count) {
  return static_cast<T*>(thread_scratch(slot, count * sizeof(T)));
}
// Frees the calling thread's slots that hold more than kScratchKeepBytes.
void trim_thread_scratch();

}  // namespace vc::imgproc::detail
