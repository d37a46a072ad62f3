// separable_filter: validation, then the separable engine with f32 row and column passes.
#include "vc/imgproc/separable.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

#include "separable_engine.hpp"
#include "separable_kernels.hpp"

namespace vc::imgproc {

namespace {

void check_taps(std::span<const float> k, const char* op, const char* arg) {
  check_arg(!k.empty(), op, arg, "kernel must not be empty");
  check_arg(k.size() <= (1u << 16), op, arg, "kernel has more than 65536 taps");
  for (float v : k) check_arg(std::isfinite(v), op, arg, "weights must be finite");
}

template <PixelType S, PixelType D, bool kSimd>
void separable_impl(ImageView<const S> src, ImageView<D> dst, std::span<const float> kx,
                    std::span<const float> ky, const SeparableOptions& o) {
  const char* op = "separable_filter";
  check_taps(kx, op, "kx");
  check_taps(ky, op, "ky");
  check_same_shape(op, src, dst);
  const Index ax = o.anchor_x < 0 ? Index(kx.size()) / 2 : o.anchor_x;
  const Index ay = o.anchor_y < 0 ? Index(ky.size()) / 2 : o.anchor_y;
  check_arg(ax < Index(kx.size()) && ay < Index(ky.size()), op, "anchor",
            "must be inside the kernel");
  if (src.empty()) return;
  Image<S> copy_of_src;
  if (static_cast<const void*>(src.data()) == static_cast<const void*>(dst.data())) {
    copy_of_src = Image<S>(src.width(), src.height(), src.channels());
    for (Index y = 0; y < src.height(); ++y)
      std::copy(src.row(y), src.row(y) + src.row_elements(), copy_of_src.row(y));
    src = copy_of_src.view();
  }
  detail::SeparableGeometry g{Index(kx.size()), Index(ky.size()), ax, ay, o.border};
  const Index step = src.channels();
  const float delta = float(o.delta);
  const Index taps_x = g.kw, taps_y = g.kh;
  auto to_pad = [](const S* s, float* p, Index n) {
    if constexpr (kSimd && std::is_same_v<S, u8>) {
      detail::u8_to_f32_simd(s, p, n);
    } else {
      for (Index i = 0; i < n; ++i) p[i] = float(s[i]);
    }
  };
  auto row_op = [&](const float* pad, float* out, Index n) {
    if constexpr (kSimd)
      detail::fir_row_simd(pad, out, n, step, kx.data(), taps_x);
    else
      detail::fir_row_reference(pad, out, n, step, kx.data(), taps_x);
  };
  auto col_op = [&](const float* const* rows, D* out, Index n) {
    if constexpr (kSimd)
      detail::fir_col_simd(rows, out, n, ky.data(), taps_y, delta);
    else
      detail::fir_col_reference<D>(rows, out, n, ky.data(), taps_y, delta);
  };
  detail::run_separable<S, float, float, D>(src, dst, g, float(o.border_value), to_pad, row_op,
                                            col_op);
}

}  // namespace

template <PixelType S, PixelType D>
void separable_filter(ImageView<const S> src, ImageView<D> dst, std::span<const float> kx,
                      std::span<const float> ky, const SeparableOptions& options) {
  separable_impl<S, D, true>(src, dst, kx, ky, options);
}

template <PixelType S, PixelType D>
void separable_filter_reference(ImageView<const S> src, ImageView<D> dst, std::span<const float> kx,
                                std::span<const float> ky, const SeparableOptions& options) {
  separable_impl<S, D, false>(src, dst, kx, ky, options);
}

#define VC_SEP(S, D)                                                                             \
  template void separable_filter<S, D>(ImageView<const S>, ImageView<D>, std::span<const float>, \
                                       std::span<const float>, const SeparableOptions&);         \
  template void separable_filter_reference<S, D>(ImageView<const S>, ImageView<D>,               \
                                                 std::span<const float>, std::span<const float>, \
                                                 const SeparableOptions&);
#define VC_SEP_FROM(S) VC_SEP(S, u8) VC_SEP(S, u16) VC_SEP(S, s16) VC_SEP(S, f32)
VC_SEP_FROM(u8)
VC_SEP_FROM(u16)
VC_SEP_FROM(s16)
VC_SEP_FROM(f32)

}  // namespace vc::imgproc
