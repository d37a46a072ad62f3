#pragma once
// Threads. parallel_for splits [begin, end) into fixed chunks of `grain` items, whatever the
// thread count, so any reduction done per chunk and combined in chunk order gives the same
// result at 1, 2 or N threads. Work runs on a oneTBB arena of threads() workers; with one
// thread the chunks run inline on the caller, in order.
//
// The thread count is process-wide (as cv::setNumThreads): set_threads(n), or the VC_THREADS
// environment variable read at first use; 0 or unset means all hardware threads.

#include <type_traits>

#include "vc/core/pixel.hpp"

namespace vc {

void set_threads(int n);
int threads();

namespace detail {
using ChunkFn = void (*)(const void* ctx, Index begin, Index end);
void parallel_for_chunks(Index begin, Index end, Index grain, ChunkFn fn, const void* ctx);
}  // namespace detail

// Calls fn(chunk_begin, chunk_end) for each chunk of [begin, end). fn must be safe to call
// concurrently on disjoint chunks. Exceptions thrown by fn propagate to the caller.
template <class F>
void parallel_for(Index begin, Index end, Index grain, const F& fn) {
  static_assert(std::is_invocable_v<const F&, Index, Index>);
  detail::parallel_for_chunks(
      begin, end, grain,
      [](const void* ctx, Index b, Index e) { (*static_cast<const F*>(ctx))(b, e); }, &fn);
}

// Rows of an image: chunks of rows sized so each holds about `pixels_per_chunk` pixels.
template <class F>
void parallel_rows(Index height, Index width, const F& fn, Index pixels_per_chunk = 1 << 15) {
  Index grain = width > 0 ? pixels_per_chunk / width : height;
  if (grain < 1) grain = 1;
  parallel_for(0, height, grain, fn);
}

}  // namespace vc
