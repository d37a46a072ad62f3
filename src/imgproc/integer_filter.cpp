// The small integer correlation's plan: padded-row ring per band of rows, taps of the nonzero
// weights, and the row kernel of integer_filter_hwy.cpp.
#include "integer_filter.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {

bool is_small_integer_kernel(const Kernel& k) {
  if (k.width > 5 || k.height > 5 || k.ax() != k.width / 2 || k.ay() != k.height / 2) return false;
  double total = 0;
  for (float v : k.values) {
    if (v != std::nearbyint(v)) return false;
    total += std::abs(double(v));
  }
  return total * 255 <= 32767;
}

template <PixelType D>
void correlate_small_integer(ImageView<const u8> src, ImageView<D> dst, const Kernel& k,
                             Border border) {
  const Index w = src.width(), h = src.height(), kw = k.width, kh = k.height;
  const Index ax = kw / 2, ay = kh / 2;
  const int ch = src.channels();
  const Index n = w * ch, pad_len = (w + kw - 1) * ch;
  std::vector<IntTap> taps;
  for (Index j = 0; j < kh; ++j)
    for (Index i = 0; i < kw; ++i)
      if (k.at(i, j) != 0) taps.push_back({int(j), int(i * ch), int(k.at(i, j))});
  std::vector<Index> col_map(static_cast<std::size_t>(w + kw - 1));
  for (Index j = 0; j < w + kw - 1; ++j) col_map[std::size_t(j)] = border_index(j - ax, w, border);
  parallel_for(0, h, std::max<Index>(8, (Index(1) << 15) / std::max<Index>(n, 1)),
               [&](Index y0, Index y1) {
                 std::vector<u8> ring(static_cast<std::size_t>(pad_len * kh));
                 std::vector<const u8*> rows(static_cast<std::size_t>(kh));
                 auto pad_row = [&](Index yy, u8* p) {
                   const Index sy = border_index(yy, h, border);
                   if (sy < 0) {  // Constant: zeros
                     std::memset(p, 0, std::size_t(pad_len));
                     return;
                   }
                   const u8* s = src.row(sy);
                   std::memcpy(p + ax * ch, s, std::size_t(n));
                   for (Index j = 0; j < w + kw - 1; ++j) {
                     if (j == ax) j = ax + w;
                     if (j >= w + kw - 1) break;
                     const Index sx = col_map[std::size_t(j)];
                     for (int c = 0; c < ch; ++c) p[j * ch + c] = sx < 0 ? u8(0) : s[sx * ch + c];
                   }
                 };
                 const Index shift = kh * (1 + (ay + kh) / kh);
                 auto slot = [&](Index yy) { return ring.data() + ((yy + shift) % kh) * pad_len; };
                 for (Index t = 0; t < kh - 1; ++t) pad_row(y0 - ay + t, slot(y0 - ay + t));
                 for (Index y = y0; y < y1; ++y) {
                   pad_row(y - ay + kh - 1, slot(y - ay + kh - 1));
                   for (Index j = 0; j < kh; ++j) rows[std::size_t(j)] = slot(y - ay + j);
                   int_filter_row_simd(rows.data(), dst.row(y), n, taps.data(), int(taps.size()));
                 }
               });
}

template void correlate_small_integer<s16>(ImageView<const u8>, ImageView<s16>, const Kernel&,
                                           Border);
template void correlate_small_integer<u8>(ImageView<const u8>, ImageView<u8>, const Kernel&,
                                          Border);

}  // namespace vc::imgproc::detail
