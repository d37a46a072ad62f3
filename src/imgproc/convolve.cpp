// correlate / convolve: validation and method choice; the direct path (a ring of padded f32
// rows, one SIMD multiply-add pass per kernel row); the scalar reference.
#include "vc/imgproc/convolve.hpp"

#include <algorithm>
#include <vector>

#include "fft_filter.hpp"
#include "separable_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/separable.hpp"

namespace vc::imgproc {

namespace {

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

template <PixelType S, PixelType D>
void correlate_direct(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                      const FilterOptions& o) {
  const Index width = src.width(), height = src.height();
  const int ch = src.channels();
  const Index n = width * ch, kw = k.width, kh = k.height, ax = k.ax(), ay = k.ay();
  const Index pad_len = (width + kw - 1) * ch;
  std::vector<Index> col_map(static_cast<std::size_t>(width + kw - 1));
  for (Index j = 0; j < width + kw - 1; ++j)
    col_map[std::size_t(j)] = border_index(j - ax, width, o.border);
  const float bval = float(o.border_value), scale = float(o.scale), delta = float(o.delta);
  const Index grain = std::max({Index(16), 4 * kh, (Index(1) << 16) / std::max(n, Index(1))});
  parallel_for(0, height, grain, [&](Index y0, Index y1) {
    std::vector<float> ring(static_cast<std::size_t>(pad_len * kh));
    std::vector<float> acc(static_cast<std::size_t>(n));
    auto pad_row = [&](Index r, float* pad) {
      const Index sr = border_index(r, height, o.border);
      if (sr < 0) {
        std::fill(pad, pad + pad_len, bval);
        return;
      }
      // The image columns straight into place, then only the border columns by the map.
      const S* s = src.row(sr);
      float* mid = pad + ax * ch;
      if constexpr (std::is_same_v<S, u8>)
        detail::u8_to_f32_simd(s, mid, n);
      else
        for (Index i = 0; i < n; ++i) mid[i] = float(s[i]);
      for (Index j = 0; j < width + kw - 1; ++j) {
        if (j == ax) j = ax + width;
        if (j >= width + kw - 1) break;
        const Index sc = col_map[std::size_t(j)];
        for (int c = 0; c < ch; ++c) pad[j * ch + c] = sc < 0 ? bval : mid[sc * ch + c];
      }
    };
    const Index shift = kh * (1 + (ay + kh) / kh);
    auto slot = [&](Index r) { return ring.data() + ((r + shift) % kh) * pad_len; };
    for (Index t = 0; t < kh - 1; ++t) pad_row(y0 - ay + t, slot(y0 - ay + t));
    const float one_scale[1] = {scale};
    std::vector<const float*> rows(static_cast<std::size_t>(kh));
    for (Index y = y0; y < y1; ++y) {
      pad_row(y - ay + kh - 1, slot(y - ay + kh - 1));
      if (kw * kh <= 49) {  // small kernels: every tap in registers, one pass per row
        for (Index j = 0; j < kh; ++j) rows[std::size_t(j)] = slot(y - ay + j);
        detail::fir2d_simd(rows.data(), dst.row(y), n, ch, k.values.data(), kw, kh, scale, delta);
        continue;
      }
      std::fill(acc.begin(), acc.end(), 0.f);
      for (Index j = 0; j < kh; ++j)
        detail::fir_row_acc_simd(slot(y - ay + j), acc.data(), n, ch,
                                 &k.values[std::size_t(j * kw)], kw);
      const float* rows[1] = {acc.data()};
      detail::fir_col_simd(rows, dst.row(y), n, one_scale, 1, delta);
    }
  });
}

}  // namespace

template <PixelType S, PixelType D>
void correlate(ImageView<const S> src, ImageView<D> dst, const Kernel& k, const FilterOptions& o) {
  const char* op = "correlate";
  check_kernel(k, op);
  check_same_shape(op, src, dst);
  check_arg(std::isfinite(o.scale) && std::isfinite(o.delta), op, "scale", "must be finite");
  if (src.empty()) return;
  Image<S> keep = copy_if_aliased(src, dst.data());
  FilterMethod m = o.method;
  std::optional<SeparableKernel> sep;
  if (m == FilterMethod::Auto || m == FilterMethod::Separable) {
    sep = separate_kernel(k);
    if (m == FilterMethod::Separable)
      check_arg(sep.has_value(), op, "kernel", "is not separable (rank > 1)");
    if (sep && k.width > 1 && k.height > 1)
      m = FilterMethod::Separable;
    else if (m == FilterMethod::Auto)
      m = k.width * k.height >= kFftMinTaps ? FilterMethod::Fft : FilterMethod::Direct;
  }
  if (m == FilterMethod::Separable) {
    if (o.scale != 1)
      for (float& v : sep->y) v = float(v * o.scale);
    SeparableOptions so{o.border, o.border_value, o.delta, k.ax(), k.ay()};
    separable_filter<S, D>(src, dst, sep->x, sep->y, so);
  } else if (m == FilterMethod::Fft) {
    detail::correlate_fft<S, D>(src, dst, k, o);
  } else {
    correlate_direct<S, D>(src, dst, k, o);
  }
}

template <PixelType S, PixelType D>
void convolve(ImageView<const S> src, ImageView<D> dst, const Kernel& k, const FilterOptions& o) {
  check_kernel(k, "convolve");
  correlate<S, D>(src, dst, flipped(k), o);
}

template <PixelType S, PixelType D>
void correlate_reference(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                         const FilterOptions& o) {
  const char* op = "correlate";
  check_kernel(k, op);
  check_same_shape(op, src, dst);
  if (src.empty()) return;
  Image<S> keep = copy_if_aliased(src, dst.data());
  const int ch = src.channels();
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        float acc = 0;
        for (Index j = 0; j < k.height; ++j) {
          const Index sy = border_index(y + j - k.ay(), src.height(), o.border);
          for (Index i = 0; i < k.width; ++i) {
            const Index sx = border_index(x + i - k.ax(), src.width(), o.border);
            const float v = sx < 0 || sy < 0 ? float(o.border_value) : float(src.at(sx, sy, c));
            acc = acc + k.at(i, j) * v;
          }
        }
        dst.at(x, y, c) = saturate<D>(float(o.scale) * acc + float(o.delta));
      }
}

#define VC_CORR(S, D)                                                                      \
  template void correlate<S, D>(ImageView<const S>, ImageView<D>, const Kernel&,           \
                                const FilterOptions&);                                     \
  template void convolve<S, D>(ImageView<const S>, ImageView<D>, const Kernel&,            \
                               const FilterOptions&);                                      \
  template void correlate_reference<S, D>(ImageView<const S>, ImageView<D>, const Kernel&, \
                                          const FilterOptions&);
#define VC_CORR_FROM(S) VC_CORR(S, u8) VC_CORR(S, u16) VC_CORR(S, s16) VC_CORR(S, f32)
VC_CORR_FROM(u8)
VC_CORR_FROM(u16)
VC_CORR_FROM(s16)
VC_CORR_FROM(f32)

}  // namespace vc::imgproc
