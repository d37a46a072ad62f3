#pragma once
// The one row driver of the element-wise operations (point operations, look-up tables,
// thresholds): calls fn(const T* s, T* d, Index n) over all elements of src/dst, split
// between threads. When both views are contiguous (stride == width × channels × size, no
// padding) the image is one long row cut into fixed chunks, so the SIMD kernels run long
// loops and short rows cost nothing extra; otherwise each row is one call. The split does
// not change any result: every element depends on its own source element alone.
#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {

template <class T, class F>
void for_each_span(ImageView<const T> src, ImageView<T> dst, const F& fn) {
  const Index n = src.row_elements();
  if (src.is_contiguous() && dst.is_contiguous()) {
    const Index total = n * src.height();
    const T* s = src.data();
    T* d = dst.data();
    // 64 KiB-ish chunks: large enough to amortise the scheduling, small enough to share.
    const Index grain = std::max<Index>(Index(1 << 16) / Index(sizeof(T)), 1);
    parallel_for(0, total, grain, [&](Index b, Index e) { fn(s + b, d + b, e - b); });
    return;
  }
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) fn(src.row(y), dst.row(y), n);
  });
}

}  // namespace vc::imgproc::detail
