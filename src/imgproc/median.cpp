// median_blur: validation and path choice; padded-row ring for the SIMD networks; the
// constant-time histogram median for u8; the nth_element reference.
#include "vc/imgproc/median.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <hwy/cache_control.h>

#include "median_kernels.hpp"
#include "point_rows.hpp"
#include "vc/core/border.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

namespace {

template <PixelType T>
Image<T> copy_if_aliased(ImageView<const T>& src, const void* dst) {
  Image<T> c;
  if (static_cast<const void*>(src.data()) != dst) return c;
  c = Image<T>(src.width(), src.height(), src.channels());
  for (Index y = 0; y < src.height(); ++y)
    std::copy(src.row(y), src.row(y) + src.row_elements(), c.row(y));
  src = c.view();
  return c;
}

template <PixelType T>
void median_network(ImageView<const T> src, ImageView<T> dst, int k) {
  const Index w = src.width(), h = src.height(), r = k / 2;
  const int ch = src.channels();
  const Index n = w * ch, pad_len = (w + 2 * r) * ch;
  // 3 × 3 into a large destination is bound by memory at one thread: streaming stores skip
  // reading each destination line into the cache (as the point operations do,
  // point_rows.hpp), fenced once per chunk of about 1 MiB of output.
  const bool stream = k == 3 && !std::is_same_v<T, f32> && detail::use_stream_stores(dst);
  const Index grain =
      stream ? (Index(1) << 20) / (n * Index(sizeof(T))) : (Index(1) << 15) / std::max<Index>(n, 1);
  parallel_for(0, h, std::max<Index>(8, grain), [&](Index y0, Index y1) {
    // k + 1 slots: the 3 × 3 integer path writes two rows from four.
    const Index slots = k + 1;
    std::vector<T> ring(static_cast<std::size_t>(pad_len * slots));
    std::vector<const T*> rows(static_cast<std::size_t>(slots));
    auto pad_row = [&](Index yy, T* p) {
      const T* s = src.row(border_index(yy, h, Border::Replicate));
      std::memcpy(p + r * ch, s, std::size_t(n) * sizeof(T));
      for (Index x = 0; x < r; ++x)
        for (int c = 0; c < ch; ++c) {
          p[x * ch + c] = s[c];
          p[(r + w + x) * ch + c] = s[(w - 1) * ch + c];
        }
    };
    const Index shift = slots * (1 + r / slots);
    auto slot = [&](Index yy) { return ring.data() + ((yy + shift) % slots) * pad_len; };
    for (Index t = 0; t < k - 1; ++t) pad_row(y0 - r + t, slot(y0 - r + t));
    for (Index y = y0; y < y1;) {
      if constexpr (!std::is_same_v<T, f32>) {
        if (k == 3 && y + 1 < y1) {
          pad_row(y + 1, slot(y + 1));
          pad_row(y + 2, slot(y + 2));
          for (Index j = 0; j < 4; ++j) rows[std::size_t(j)] = slot(y - 1 + j);
          detail::median3_rows2_simd(rows.data(), dst.row(y), dst.row(y + 1), n, ch, stream);
          y += 2;
          continue;
        }
      }
      pad_row(y + r, slot(y + r));
      for (Index j = 0; j < k; ++j) rows[std::size_t(j)] = slot(y - r + j);
      detail::median_row_simd(rows.data(), dst.row(y), n, ch, k);
      ++y;
    }
    if (stream) hwy::FlushStream();
  });
}

// Perreault & Hébert: one 256-bin histogram per column (and channel) covering the k rows of
// the current output row, and a window histogram that slides along the row; a 16-bin coarse
// level makes the median search at most 16 + 16 steps.
void median_histogram_u8(ImageView<const u8> src, ImageView<u8> dst, int k) {
  const Index w = src.width(), h = src.height(), r = k / 2;
  const int ch = src.channels();
  const Index cols = w * ch;
  const int half = (k * k) / 2;
  parallel_for(0, h, std::max<Index>(16, 2 * k), [&](Index y0, Index y1) {
    std::vector<std::uint16_t> fine(static_cast<std::size_t>(cols * 256), 0);
    std::vector<std::uint16_t> coarse(static_cast<std::size_t>(cols * 16), 0);
    auto add_row = [&](Index yy, int sign) {
      const u8* s = src.row(border_index(yy, h, Border::Replicate));
      for (Index i = 0; i < cols; ++i) {
        fine[std::size_t(i * 256 + s[i])] += std::uint16_t(sign);
        coarse[std::size_t(i * 16 + (s[i] >> 4))] += std::uint16_t(sign);
      }
    };
    for (Index j = -r; j <= r; ++j) add_row(y0 + j, 1);
    std::uint16_t wf[256], wc[16];
    for (Index y = y0; y < y1; ++y) {
      if (y > y0) {
        add_row(y - r - 1, -1);
        add_row(y + r, 1);
      }
      u8* d = dst.row(y);
      for (int c = 0; c < ch; ++c) {
        std::memset(wf, 0, sizeof wf);
        std::memset(wc, 0, sizeof wc);
        auto col_add = [&](Index x, int sign) {
          const Index i = std::clamp<Index>(x, 0, w - 1) * ch + c;
          const std::uint16_t* f = &fine[std::size_t(i * 256)];
          const std::uint16_t* q = &coarse[std::size_t(i * 16)];
          if (sign > 0) {
            for (int b = 0; b < 256; ++b) wf[b] = std::uint16_t(wf[b] + f[b]);
            for (int b = 0; b < 16; ++b) wc[b] = std::uint16_t(wc[b] + q[b]);
          } else {
            for (int b = 0; b < 256; ++b) wf[b] = std::uint16_t(wf[b] - f[b]);
            for (int b = 0; b < 16; ++b) wc[b] = std::uint16_t(wc[b] - q[b]);
          }
        };
        for (Index x = -r; x <= r; ++x) col_add(x, 1);
        for (Index x = 0; x < w; ++x) {
          if (x > 0) {
            col_add(x - r - 1, -1);
            col_add(x + r, 1);
          }
          int acc = 0, b = 0;
          while (acc + wc[b] <= half) acc += wc[b++];
          int v = b * 16;
          while (acc + wf[v] <= half) acc += wf[v++];
          d[x * ch + c] = u8(v);
        }
      }
    }
  });
}

void check_median(int k, const char* op) {
  check_arg(k >= 1 && k % 2 == 1, op, "ksize", "must be odd and >= 1");
  check_arg(k <= 255, op, "ksize", "must be at most 255");
}

}  // namespace

template <PixelType T>
void median_blur(ImageView<const T> src, ImageView<T> dst, int k) {
  const char* op = "median_blur";
  check_median(k, op);
  check_same_shape(op, src, dst);
  if (src.empty()) return;
  Image<T> keep = copy_if_aliased(src, dst.data());
  if (k == 1) {
    for (Index y = 0; y < src.height(); ++y)
      std::copy(src.row(y), src.row(y) + src.row_elements(), dst.row(y));
  } else if (k <= 5) {
    median_network<T>(src, dst, k);
  } else if constexpr (std::is_same_v<T, u8>) {
    median_histogram_u8(src, dst, k);
  } else {
    median_blur_reference<T>(src, dst, k);
  }
}

template <PixelType T>
void median_blur_reference(ImageView<const T> src, ImageView<T> dst, int k) {
  const char* op = "median_blur";
  check_median(k, op);
  check_same_shape(op, src, dst);
  if (src.empty()) return;
  Image<T> keep = copy_if_aliased(src, dst.data());
  const Index r = k / 2;
  const int ch = src.channels();
  std::vector<T> win(static_cast<std::size_t>(k * k));
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        std::size_t i = 0;
        for (Index j = -r; j <= r; ++j)
          for (Index t = -r; t <= r; ++t)
            win[i++] = src.at(border_index(x + t, src.width(), Border::Replicate),
                              border_index(y + j, src.height(), Border::Replicate), c);
        std::nth_element(win.begin(), win.begin() + k * k / 2, win.end());
        dst.at(x, y, c) = win[std::size_t(k * k / 2)];
      }
}

#define VC_MEDIAN(T)                                                   \
  template void median_blur<T>(ImageView<const T>, ImageView<T>, int); \
  template void median_blur_reference<T>(ImageView<const T>, ImageView<T>, int);
VC_MEDIAN(u8)
VC_MEDIAN(u16)
VC_MEDIAN(s16)
VC_MEDIAN(f32)

}  // namespace vc::imgproc
