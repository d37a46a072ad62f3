// Nearest-neighbour resize: dst(x, y) = src(floor(x sw / dw), floor(y sh / dh)), as
// cv::INTER_NEAREST. The fast path copies whole pixels (a fixed-size copy per pixel size)
// from precomputed byte offsets, and a destination row that reads the same source row as
// the row above it is a copy of that row.
#include <cmath>
#include <cstring>
#include <vector>

#include "resize_plan.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {
namespace {

// The source index of each destination index along one axis.
std::vector<Index> nearest_index(Index src_n, Index dst_n) {
  const double f = 1.0 / (double(dst_n) / double(src_n));
  std::vector<Index> s(static_cast<std::size_t>(dst_n));
  for (Index d = 0; d < dst_n; ++d)
    s[std::size_t(d)] = std::min<Index>(Index(std::floor(double(d) * f)), src_n - 1);
  return s;
}

template <std::size_t P>
void copy_pixels(const std::byte* s, const Index* offsets, Index dw, std::byte* d) {
  for (Index x = 0; x < dw; ++x) std::memcpy(d + x * Index(P), s + offsets[x], P);
}

void copy_row(const std::byte* s, const Index* offsets, Index dw, std::size_t pixel, std::byte* d) {
  switch (pixel) {
    case 1:
      return copy_pixels<1>(s, offsets, dw, d);
    case 2:
      return copy_pixels<2>(s, offsets, dw, d);
    case 3:
      return copy_pixels<3>(s, offsets, dw, d);
    case 4:
      return copy_pixels<4>(s, offsets, dw, d);
    case 6:
      return copy_pixels<6>(s, offsets, dw, d);
    case 8:
      return copy_pixels<8>(s, offsets, dw, d);
    case 12:
      return copy_pixels<12>(s, offsets, dw, d);
    default:
      return copy_pixels<16>(s, offsets, dw, d);
  }
}

}  // namespace

template <class T>
void resize_nearest(ImageView<const T> src, ImageView<T> dst, bool simd) {
  const Index dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  const auto xs = nearest_index(src.width(), dw), ys = nearest_index(src.height(), dh);
  if (!simd) {
    for (Index y = 0; y < dh; ++y) {
      const T* s = src.row(ys[std::size_t(y)]);
      T* d = dst.row(y);
      for (Index x = 0; x < dw; ++x)
        for (int c = 0; c < ch; ++c) d[x * ch + c] = s[xs[std::size_t(x)] * ch + c];
    }
    return;
  }
  const std::size_t pixel = std::size_t(ch) * sizeof(T);
  std::vector<Index> offsets(xs.size());
  for (std::size_t x = 0; x < xs.size(); ++x) offsets[x] = xs[x] * Index(pixel);
  parallel_rows(dh, dw * ch, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      auto* d = reinterpret_cast<std::byte*>(dst.row(y));
      if (y > y0 && ys[std::size_t(y)] == ys[std::size_t(y - 1)]) {
        std::memcpy(d, dst.row(y - 1), std::size_t(dw) * pixel);
        continue;
      }
      const auto* s = reinterpret_cast<const std::byte*>(src.row(ys[std::size_t(y)]));
      copy_row(s, offsets.data(), dw, pixel, d);
    }
  });
}

template void resize_nearest<u8>(ImageView<const u8>, ImageView<u8>, bool);
template void resize_nearest<u16>(ImageView<const u16>, ImageView<u16>, bool);
template void resize_nearest<f32>(ImageView<const f32>, ImageView<f32>, bool);

}  // namespace vc::imgproc::detail
