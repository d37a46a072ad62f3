// box_filter by running sums (constant time per pixel) and its direct reference.
#include "vc/imgproc/box.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "box_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

namespace {

void check_box(Index kw, Index kh, const char* op) {
  check_arg(kw >= 1 && kh >= 1, op, "ksize", "must be >= 1");
  check_arg(kw <= (1 << 16) && kh <= (1 << 16), op, "ksize", "must be at most 65536");
}

// Exact accumulator: 64-bit integers for integer pixels, double for f32.
template <class S>
using Acc = std::conditional_t<std::is_integral_v<S>, std::int64_t, double>;

template <PixelType S>
Image<S> copy_if_aliased(ImageView<const S>& src, const void* dst) {
  Image<S> c;
  if (static_cast<const void*>(src.data()) != dst) return c;
  c = Image<S>(src.width(), src.height(), src.channels());
  for (Index y = 0; y < src.height(); ++y)
    std::copy(src.row(y), src.row(y) + src.row_elements(), c.row(y));
  src = c.view();
  return c;
}

// saturate<D>(v) for |v| < 2^51 without a library call, so the output loop vectorises:
// adding and subtracting 1.5·2^52 rounds to an integer with ties to even (the FPU's mode).
template <PixelType D>
inline D round_saturate(double v) {
  if constexpr (std::is_same_v<D, f32>) {
    return f32(v);
  } else {
    constexpr double lo = double(std::numeric_limits<D>::min());
    constexpr double hi = double(std::numeric_limits<D>::max());
    v = v < lo ? lo : v > hi ? hi : v;
    return D((v + 0x1.8p52) - 0x1.8p52);
  }
}

template <class A, PixelType S, PixelType D>
void box_running(ImageView<const S> src, ImageView<D> dst, Index kw, Index kh, bool normalise,
                 Border border, double border_value) {
  const Index width = src.width(), height = src.height();
  const int ch = src.channels();
  const Index n = width * ch;
  const Index ax = kw / 2, ay = kh / 2;
  const double scale = normalise ? 1.0 / double(kw * kh) : 1.0;
  const A bval = std::is_integral_v<S> ? A(std::llrint(border_value)) : A(border_value);
  std::vector<Index> col_map(static_cast<std::size_t>(width + kw - 1));
  for (Index j = 0; j < width + kw - 1; ++j)
    col_map[std::size_t(j)] = border_index(j - ax, width, border);

  const Index grain = std::max({Index(16), 2 * kh, (Index(1) << 16) / n});
  parallel_for(0, height, grain, [&](Index y0, Index y1) {
    std::vector<A> pad(static_cast<std::size_t>((width + kw - 1) * ch));
    std::vector<A> ring(static_cast<std::size_t>(n * kh));  // row sums of the window's rows
    std::vector<A> col(static_cast<std::size_t>(n), A(0));
    auto row_sum = [&](Index r, A* out) {
      const Index sr = border_index(r, height, border);
      if (sr < 0) {
        std::fill(pad.begin(), pad.end(), bval);
      } else {
        const S* s = src.row(sr);
        for (Index j = 0; j < width + kw - 1; ++j) {
          const Index sc = col_map[std::size_t(j)];
          for (int c = 0; c < ch; ++c)
            pad[std::size_t(j * ch + c)] = sc < 0 ? bval : A(s[sc * ch + c]);
        }
      }
      for (int c = 0; c < ch; ++c) {
        A sum = 0;
        for (Index i = 0; i < kw; ++i) sum += pad[std::size_t(i * ch + c)];
        out[c] = sum;
        for (Index x = 1; x < width; ++x) {
          sum += pad[std::size_t((x + kw - 1) * ch + c)] - pad[std::size_t((x - 1) * ch + c)];
          out[x * ch + c] = sum;
        }
      }
    };
    auto slot = [&](Index t) { return ring.data() + (t % kh) * n; };  // t: index in the band
    // Window of output row y0: source rows y0 - ay .. y0 - ay + kh - 1.
    for (Index t = 0; t < kh; ++t) {
      A* r = slot(t);
      row_sum(y0 - ay + t, r);
      for (Index i = 0; i < n; ++i) col[std::size_t(i)] += r[i];
    }
    for (Index y = y0; y < y1; ++y) {
      const Index t = y - y0;
      if (t > 0) {  // slide: drop row t - 1 of the band's sequence, add row t + kh - 1
        A* old = slot(t - 1);
        for (Index i = 0; i < n; ++i) col[std::size_t(i)] -= old[i];
        row_sum(y - ay + kh - 1, old);
        for (Index i = 0; i < n; ++i) col[std::size_t(i)] += old[i];
      }
      D* d = dst.row(y);
      const A* cs = col.data();
      for (Index i = 0; i < n; ++i) d[i] = round_saturate<D>(double(cs[i]) * scale);
    }
  });
}

// The u8 → u8 fast path: u16 column sums slid down the band a vector at a time, then kw
// shifted loads per output vector and a fixed-point division (s · mul + bias) >> shift.
// Taken only when it provably gives the reference's bytes: the window fits u16 sums and
// the division is checked against round_saturate(s · scale) for every reachable sum s.
struct BoxU8Plan {
  std::uint32_t mul = 1, bias = 0;
  int shift = 0;
};

std::optional<BoxU8Plan> plan_box_u8(Index kw, Index kh, bool normalise, Border border,
                                     double border_value) {
  if (kw > 15 || kh * 255 > 65535 || kw * kh * 255 > 65535) return std::nullopt;
  if (border == Border::Constant &&
      !(border_value >= 0 && border_value <= 255 && border_value == std::floor(border_value)))
    return std::nullopt;
  BoxU8Plan p;
  const Index area = kw * kh;
  const double scale = normalise ? 1.0 / double(area) : 1.0;
  if (normalise && area > 1) {
    p.shift = 22;
    p.mul = std::uint32_t(std::llround(double(1 << 22) / double(area)));
    p.bias = 1u << 21;
  }
  for (std::uint32_t s = 0; s <= std::uint32_t(255 * area); ++s)
    if (std::min<std::uint32_t>(255, (s * p.mul + p.bias) >> p.shift) !=
        round_saturate<u8>(double(s) * scale))
      return std::nullopt;
  return p;
}

void box_u8_fast(ImageView<const u8> src, ImageView<u8> dst, Index kw, Index kh, Border border,
                 double border_value, const BoxU8Plan& p) {
  const Index width = src.width(), height = src.height();
  const int ch = src.channels();
  const Index n = width * ch, ax = kw / 2, ay = kh / 2;
  const u8 bval = u8(border_value);
  const Index grain = std::max({Index(16), 2 * kh, (Index(1) << 16) / n});
  parallel_for(0, height, grain, [&](Index y0, Index y1) {
    std::vector<std::uint16_t> col(static_cast<std::size_t>((width + kw - 1) * ch), 0);
    std::vector<u8> constant_row(static_cast<std::size_t>(n), bval);
    std::uint16_t* mid = col.data() + ax * ch;  // column sums of the image columns
    auto row_at = [&](Index r) {
      const Index sr = border_index(r, height, border);
      return sr < 0 ? constant_row.data() : src.row(sr);
    };
    for (Index t = 0; t < kh; ++t)
      detail::box_col_update_simd(mid, row_at(y0 - ay + t), nullptr, n);
    for (Index y = y0; y < y1; ++y) {
      if (y > y0) detail::box_col_update_simd(mid, row_at(y - ay + kh - 1), row_at(y - ay - 1), n);
      // Border columns: a column outside the image is the sum of the mapped column.
      for (Index j = 0; j < width + kw - 1; ++j) {
        if (j >= ax && j < ax + width) {
          j = ax + width - 1;
          continue;
        }
        const Index sc = border_index(j - ax, width, border);
        for (int c = 0; c < ch; ++c)
          col[std::size_t(j * ch + c)] = sc < 0 ? std::uint16_t(bval * kh) : mid[sc * ch + c];
      }
      detail::box_row_u8_simd(col.data(), dst.row(y), n, ch, kw, p.mul, p.bias, p.shift);
    }
  });
}
}  // namespace

template <PixelType S, PixelType D>
void box_filter(ImageView<const S> src, ImageView<D> dst, Index kw, Index kh, bool normalise,
                Border border, double border_value) {
  const char* op = "box_filter";
  check_box(kw, kh, op);
  check_same_shape(op, src, dst);
  check_arg(std::isfinite(border_value), op, "border_value", "must be finite");
  if (src.empty()) return;
  Image<S> keep = copy_if_aliased(src, dst.data());
  // 32-bit sums when the window cannot overflow them (the common u8 case), else 64-bit/double.
  const double max_abs =
      std::max({std::abs(border_value), std::abs(double(std::numeric_limits<S>::max())),
                std::abs(double(std::numeric_limits<S>::lowest()))});
  if constexpr (std::is_same_v<S, u8> && std::is_same_v<D, u8>) {
    if (auto plan = plan_box_u8(kw, kh, normalise, border, border_value)) {
      box_u8_fast(src, dst, kw, kh, border, border_value, *plan);
      return;
    }
  }
  if constexpr (std::is_integral_v<S>) {
    if (max_abs * double(kw) * double(kh) < 2147483647.0) {
      box_running<std::int32_t, S, D>(src, dst, kw, kh, normalise, border, border_value);
      return;
    }
  }
  box_running<Acc<S>, S, D>(src, dst, kw, kh, normalise, border, border_value);
}

template <PixelType S, PixelType D>
void box_filter_reference(ImageView<const S> src, ImageView<D> dst, Index kw, Index kh,
                          bool normalise, Border border, double border_value) {
  const char* op = "box_filter";
  check_box(kw, kh, op);
  check_same_shape(op, src, dst);
  if (src.empty()) return;
  Image<S> keep = copy_if_aliased(src, dst.data());
  const double scale = normalise ? 1.0 / double(kw * kh) : 1.0;
  const int ch = src.channels();
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        Acc<S> sum = 0;
        for (Index j = 0; j < kh; ++j)
          for (Index i = 0; i < kw; ++i) {
            const Index sy = border_index(y + j - kh / 2, src.height(), border);
            const Index sx = border_index(x + i - kw / 2, src.width(), border);
            if (sx < 0 || sy < 0)
              sum +=
                  std::is_integral_v<S> ? Acc<S>(std::llrint(border_value)) : Acc<S>(border_value);
            else
              sum += Acc<S>(src.at(sx, sy, c));
          }
        dst.at(x, y, c) = saturate<D>(double(sum) * scale);
      }
}

#define VC_BOX(S, D)                                                                             \
  template void box_filter<S, D>(ImageView<const S>, ImageView<D>, Index, Index, bool, Border,   \
                                 double);                                                        \
  template void box_filter_reference<S, D>(ImageView<const S>, ImageView<D>, Index, Index, bool, \
                                           Border, double);
#define VC_BOX_FROM(S) VC_BOX(S, u8) VC_BOX(S, u16) VC_BOX(S, s16) VC_BOX(S, f32)
VC_BOX_FROM(u8)
VC_BOX_FROM(u16)
VC_BOX_FROM(s16)
VC_BOX_FROM(f32)

}  // namespace vc::imgproc
