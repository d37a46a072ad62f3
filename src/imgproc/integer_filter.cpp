// The small integer correlation's plan: padded-row ring per band of rows, taps of the nonzero
// weights, and the row kernel of integer_filter_hwy.cpp.
#include "integer_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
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
  const Index n = w * ch;
  std::vector<IntTap> taps;
  for (Index j = 0; j < kh; ++j)
    for (Index i = 0; i < kw; ++i)
      if (k.at(i, j) != 0) taps.push_back({int(j), int(i * ch), int(k.at(i, j))});
  std::vector<Index> col_map(static_cast<std::size_t>(w + kw - 1));
  for (Index j = 0; j < w + kw - 1; ++j) col_map[std::size_t(j)] = border_index(j - ax, w, border);
  // No padded copies: the vector kernel reads the source rows in place for the pixels whose
  // window lies inside the row; border rows are chosen by pointer (a zero row for Constant),
  // and the few border pixels at each end are summed here through border_index.
  const std::vector<u8> zeros(static_cast<std::size_t>(n), 0);
  const Index inner = std::max<Index>(0, w - (kw - 1));
  parallel_for(
      0, h, std::max<Index>(8, (Index(1) << 15) / std::max<Index>(n, 1)), [&](Index y0, Index y1) {
        const u8* rows[5];
        for (Index y = y0; y < y1; ++y) {
          for (Index j = 0; j < kh; ++j) {
            const Index sy = border_index(y - ay + j, h, border);
            rows[j] = sy < 0 ? zeros.data() : src.row(sy);
          }
          D* d = dst.row(y);
          if (inner > 0)
            int_filter_row_simd(rows, d + ax * ch, inner * ch, taps.data(), int(taps.size()));
          for (Index x = 0; x < w; ++x) {
            if (x == ax && inner > 0) x = ax + inner;
            if (x >= w) break;
            for (int c = 0; c < ch; ++c) {
              int acc = 0;
              for (Index j = 0; j < kh; ++j)
                for (Index i = 0; i < kw; ++i) {
                  const Index sx = col_map[std::size_t(x + i)];
                  if (sx >= 0) acc += int(k.at(i, j)) * rows[j][sx * ch + c];
                }
              if constexpr (std::is_same_v<D, s16>)
                d[x * ch + c] = s16(acc);  // fits: Σ|w| · 255 ≤ 32767
              else
                d[x * ch + c] = u8(std::clamp(acc, 0, 255));
            }
          }
        }
      });
}

template void correlate_small_integer<s16>(ImageView<const u8>, ImageView<s16>, const Kernel&,
                                           Border);
template void correlate_small_integer<u8>(ImageView<const u8>, ImageView<u8>, const Kernel&,
                                          Border);

}  // namespace vc::imgproc::detail
