// Public entry points of type conversion, fill and copy; the scalar reference kernels.
#include "vc/core/convert.hpp"

#include <algorithm>
#include <cstring>

#include "convert_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc {

template <PixelType S, PixelType D>
static void convert_rows_reference(ImageView<const S> src, ImageView<D> dst, float scale,
                                   float offset, Index y0, Index y1) {
  const Index n = src.row_elements();
  const bool identity = scale == 1.f && offset == 0.f;
  for (Index y = y0; y < y1; ++y) {
    const S* s = src.row(y);
    D* d = dst.row(y);
    if (identity && std::is_integral_v<S> && std::is_integral_v<D>) {
      for (Index i = 0; i < n; ++i) d[i] = saturate<D>(int(s[i]));
    } else {
      for (Index i = 0; i < n; ++i) d[i] = saturate<D>(float(s[i]) * scale + offset);
    }
  }
}

template <PixelType S, PixelType D>
void convert_reference(ImageView<const S> src, ImageView<D> dst, float scale, float offset) {
  check_same_shape("convert", src, dst);
  convert_rows_reference(src, dst, scale, offset, 0, src.height());
}

template <PixelType S, PixelType D>
void convert(ImageView<const S> src, ImageView<D> dst, float scale, float offset) {
  check_same_shape("convert", src, dst);
  const Index n = src.row_elements();
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    if constexpr (std::is_same_v<S, u8> && std::is_same_v<D, f32>) {
      for (Index y = y0; y < y1; ++y)
        detail::convert_u8_f32_row(src.row(y), dst.row(y), n, scale, offset);
    } else if constexpr (std::is_same_v<S, f32> && std::is_same_v<D, u8>) {
      for (Index y = y0; y < y1; ++y)
        detail::convert_f32_u8_row(src.row(y), dst.row(y), n, scale, offset);
    } else {
      convert_rows_reference(src, dst, scale, offset, y0, y1);
    }
  });
}

template <PixelType T>
void fill(ImageView<T> dst, const double* value) {
  const int ch = dst.channels();
  T v[4] = {};
  for (int c = 0; c < ch; ++c) v[c] = saturate<T>(value[c]);
  parallel_rows(dst.height(), dst.row_elements(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      T* d = dst.row(y);
      for (Index x = 0; x < dst.width(); ++x)
        for (int c = 0; c < ch; ++c) d[x * ch + c] = v[c];
    }
  });
}

template <PixelType T>
void fill(ImageView<T> dst, double value) {
  const double v[4] = {value, value, value, value};
  fill(dst, v);
}

template <PixelType T>
void copy(ImageView<const T> src, ImageView<T> dst) {
  check_same_shape("copy", src, dst);
  const Index bytes = src.row_elements() * Index(sizeof(T));
  // A copy is memory-bound: chunks of about 1 MiB keep the task overhead negligible.
  constexpr Index kChunkBytes = Index(1) << 20;
  if (src.height() > 1 && src.is_contiguous() && dst.is_contiguous()) {
    // Both views are one block of rows (as cv::Mat::copyTo's continuous case): copy it whole,
    // one memcpy per thread. Not 1 MiB pieces: glibc's memcpy switches to non-temporal stores
    // only for large sizes, and a 16 MiB copy in 1 MiB calls ran 1.14x cv::Mat::copyTo's
    // single call at one thread.
    const auto* s = reinterpret_cast<const unsigned char*>(src.data());
    auto* d = reinterpret_cast<unsigned char*>(dst.data());
    const Index total = bytes * src.height();
    parallel_for(0, total, std::max(kChunkBytes, (total + threads() - 1) / threads()),
                 [&](Index b0, Index b1) { std::memcpy(d + b0, s + b0, std::size_t(b1 - b0)); });
    return;
  }
  parallel_rows(
      src.height(), src.row_elements(),
      [&](Index y0, Index y1) {
        for (Index y = y0; y < y1; ++y) std::memcpy(dst.row(y), src.row(y), std::size_t(bytes));
      },
      std::max<Index>(1, kChunkBytes / Index(sizeof(T))));
}

#define VC_INSTANTIATE_CONVERT(S, D)                                           \
  template void convert<S, D>(ImageView<const S>, ImageView<D>, float, float); \
  template void convert_reference<S, D>(ImageView<const S>, ImageView<D>, float, float);
#define VC_INSTANTIATE_CONVERT_FROM(S) \
  VC_INSTANTIATE_CONVERT(S, u8)        \
  VC_INSTANTIATE_CONVERT(S, u16)       \
  VC_INSTANTIATE_CONVERT(S, s16)       \
  VC_INSTANTIATE_CONVERT(S, s32)       \
  VC_INSTANTIATE_CONVERT(S, f32)
VC_INSTANTIATE_CONVERT_FROM(u8)
VC_INSTANTIATE_CONVERT_FROM(u16)
VC_INSTANTIATE_CONVERT_FROM(s16)
VC_INSTANTIATE_CONVERT_FROM(s32)
VC_INSTANTIATE_CONVERT_FROM(f32)

#define VC_INSTANTIATE_PLAIN(T)                       \
  template void fill<T>(ImageView<T>, const double*); \
  template void fill<T>(ImageView<T>, double);        \
  template void copy<T>(ImageView<const T>, ImageView<T>);
VC_INSTANTIATE_PLAIN(u8)
VC_INSTANTIATE_PLAIN(u16)
VC_INSTANTIATE_PLAIN(s16)
VC_INSTANTIATE_PLAIN(s32)
VC_INSTANTIATE_PLAIN(f32)

}  // namespace vc
