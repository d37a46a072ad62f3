#pragma once
// The one row driver of the element-wise operations (point operations, look-up tables,
// thresholds): calls fn(const T* s, T* d, Index n) over all elements of src/dst, split
// between threads (for_each_span_streamed adds the streaming-store flag). When both views are
// contiguous (stride == width × channels × size, no padding) the image is one long row cut into
// fixed chunks, so the SIMD kernels run long loops and short rows cost nothing extra; otherwise
// each row is one call. The split does not change any result: every element depends on its own
// source element alone.
#include <hwy/cache_control.h>

#include <algorithm>

#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {

// Destinations of at least this many bytes are written by streaming (non-temporal) stores
// (for_each_span_streamed): they go to memory without first reading each destination line
// into the cache, and leave the cache to the source. Smaller images stay in the cache
// between calls, where ordinary stores are as fast or faster. Measured on one core (u8
// negate in 1 MiB chunks, noisy host): 4096² 0.65–0.71 → 0.55–0.58 ms (cv::bitwise_not
// 0.63–0.72), 1920 × 3240 (6 MiB) 0.17 either way.
constexpr Index kStreamBytes = Index(16) << 20;
template <class T>
bool use_stream_stores(ImageView<T> dst) {
  return double(dst.height()) * double(dst.row_elements() * Index(sizeof(T))) >=
         double(kStreamBytes);
}

template <class T, class F>
void for_each_span_as(ImageView<const T> src, ImageView<T> dst, bool stream, const F& fn) {
  const Index n = src.row_elements();
  // 64 KiB-ish chunks: large enough to amortise the scheduling, small enough to share.
  // Streamed, 1 MiB: each chunk ends with a store fence (the streaming stores made visible
  // before the chunk counts as done), which costs about a microsecond.
  const Index chunk_bytes = stream ? Index(1) << 20 : Index(1) << 16;
  const auto done = [stream] {
    if (stream) hwy::FlushStream();
  };
  if (src.is_contiguous() && dst.is_contiguous()) {
    const Index total = n * src.height();
    const T* s = src.data();
    T* d = dst.data();
    const Index grain = std::max<Index>(chunk_bytes / Index(sizeof(T)), 1);
    parallel_for(0, total, grain, [&](Index b, Index e) {
      fn(s + b, d + b, e - b, stream);
      done();
    });
    return;
  }
  const Index rows_per_chunk = stream ? std::max<Index>(chunk_bytes / Index(sizeof(T)) / n, 1) : 0;
  const auto rows = [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) fn(src.row(y), dst.row(y), n, stream);
    done();
  };
  if (stream)
    parallel_for(0, src.height(), rows_per_chunk, rows);
  else
    parallel_rows(src.height(), n, rows);
}

// fn(s, d, n) over every span.
template <class T, class F>
void for_each_span(ImageView<const T> src, ImageView<T> dst, const F& fn) {
  for_each_span_as<T>(src, dst, false, [&](const T* s, T* d, Index n, bool) { fn(s, d, n); });
}

// fn(s, d, n, stream) over every span, stream = use_stream_stores(dst): the kernel writes
// its vectors by streaming stores and does not fence (the driver does, per chunk).
template <class T, class F>
void for_each_span_streamed(ImageView<const T> src, ImageView<T> dst, const F& fn) {
  for_each_span_as<T>(src, dst, use_stream_stores(dst), fn);
}

}  // namespace vc::imgproc::detail
