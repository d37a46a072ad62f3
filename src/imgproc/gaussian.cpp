// gaussian_blur: kernel sizes and sigmas as OpenCV derives them; the u8 fixed-point path
// (bit-exact with OpenCV 4) or f32 weights through separable_filter.
#include "vc/imgproc/gaussian.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaussian_kernels.hpp"
#include "separable_engine.hpp"
#include "vc/imgproc/kernel.hpp"
#include "vc/imgproc/separable.hpp"

namespace vc::imgproc {

namespace {

struct Resolved {
  int kx, ky;
  double sx, sy;
};

Resolved resolve(const GaussianParams& p, Depth depth) {
  const char* op = "gaussian_blur";
  check_arg(std::isfinite(p.sigma_x) && std::isfinite(p.sigma_y), op, "sigma", "must be finite");
  check_arg(p.ksize_x >= 0 && p.ksize_y >= 0, op, "ksize", "must be >= 0");
  check_arg(p.ksize_x == 0 || p.ksize_x % 2 == 1, op, "ksize", "must be odd");
  check_arg(p.ksize_y == 0 || p.ksize_y % 2 == 1, op, "ksize", "must be odd");
  check_arg(p.sigma_x > 0 || p.ksize_x > 0, op, "sigma",
            "must be > 0 when the kernel size is not given");
  check_arg(p.sigma_x >= 0 && p.sigma_y >= 0, op, "sigma", "must not be negative");
  Resolved r{};
  r.sx = p.sigma_x;
  r.sy = p.sigma_y > 0 ? p.sigma_y : p.sigma_x;
  r.kx = p.ksize_x > 0 ? p.ksize_x : gaussian_ksize(r.sx, depth);
  r.ky = p.ksize_y > 0
             ? p.ksize_y
             : (p.ksize_x > 0 && p.sigma_y <= 0 ? r.kx
                                                : gaussian_ksize(r.sy > 0 ? r.sy : r.sx, depth));
  check_arg(r.kx <= 4095 && r.ky <= 4095, op, "ksize", "must be at most 4095");
  return r;
}

// The largest s with 2^s dividing every weight (zeros divide by anything; 8 at most, the
// weights being ≤ 256).
int common_twos(const std::vector<u16>& q) {
  int s = 8;
  for (u16 v : q)
    while (s > 0 && v % (1u << s) != 0) --s;
  return s;
}

// The reference: u16 padded rows, the scalar row and column passes.
void blur_u8_fixed_reference(ImageView<const u8> src, ImageView<u8> dst, const Resolved& r,
                             Border border) {
  std::vector<u16> qx, qy;
  for (int v : gaussian_kernel_q8(r.kx, r.sx)) qx.push_back(u16(v));
  for (int v : gaussian_kernel_q8(r.ky, r.sy)) qy.push_back(u16(v));
  detail::SeparableGeometry g{r.kx, r.ky, r.kx / 2, r.ky / 2, border};
  const Index step = src.channels();
  auto to_pad = [](const u8* s, u16* p, Index n) {
    for (Index i = 0; i < n; ++i) p[i] = s[i];
  };
  auto row_op = [&](const u16* pad, u16* out, Index n) {
    detail::q8_row_reference(pad, out, n, step, qx.data(), r.kx);
  };
  auto col_op = [&](const u16* const* rows, u8* out, Index n) {
    detail::q8_col_reference(rows, out, n, qy.data(), r.ky);
  };
  detail::run_separable<u8, u16, u16, u8>(src, dst, g, u16(0), to_pad, row_op, col_op);
}

// SIMD: u8 padded rows (copied, widened by the row pass as it reads them), Q8 row pass into
// u16, column pass in 32-bit sums (two rows per multiply-add) or 16-bit lanes.
void blur_u8_fixed(ImageView<const u8> src, ImageView<u8> dst, const Resolved& r, Border border) {
  std::vector<u16> qx, qy;
  for (int v : gaussian_kernel_q8(r.kx, r.sx)) qx.push_back(u16(v));
  for (int v : gaussian_kernel_q8(r.ky, r.sy)) qy.push_back(u16(v));
  detail::SeparableGeometry g{r.kx, r.ky, r.kx / 2, r.ky / 2, border};
  const Index step = src.channels();
  auto to_pad = [](const u8* s, u8* p, Index n) { std::copy(s, s + n, p); };
  // Weights sharing 2^s with s ≥ 8 (the binomial 3 × 3 and 5 × 5): the same sums scaled down
  // by 2^s fit 16 bits, so the column pass runs in 16-bit lanes (q8_col16_reference says why
  // that is exact).
  const int sx = common_twos(qx), sy = common_twos(qy);
  const bool col16 = sx + sy >= 8 && sx + sy <= 15;
  if (col16) {
    for (u16& v : qx) v = u16(v >> sx);
    for (u16& v : qy) v = u16(v >> sy);
  }
  const int shift = 16 - sx - sy;
  auto row_op = [&](const u8* pad, u16* out, Index n) {
    detail::q8_row_u8_simd(pad, out, n, step, qx.data(), r.kx);
  };
  auto col_op = [&](const u16* const* rows, u8* out, Index n) {
    if (col16)
      detail::q8_col16_simd(rows, out, n, qy.data(), r.ky, shift);
    else
      detail::q8_col_simd(rows, out, n, qy.data(), r.ky);
  };
  detail::run_separable<u8, u8, u16, u8>(src, dst, g, u8(0), to_pad, row_op, col_op);
}

// A copy of src when it shares memory with dst (the engine reads rows around each output).
template <PixelType T>
Image<T> copy_if_aliased(ImageView<const T>& src, ImageView<T> dst) {
  Image<T> c;
  if (static_cast<const void*>(src.data()) != static_cast<const void*>(dst.data())) return c;
  c = Image<T>(src.width(), src.height(), src.channels());
  for (Index y = 0; y < src.height(); ++y)
    std::copy(src.row(y), src.row(y) + src.row_elements(), c.row(y));
  src = c.view();
  return c;
}

}  // namespace

template <PixelType T>
void gaussian_blur(ImageView<const T> src, ImageView<T> dst, const GaussianParams& params) {
  check_same_shape("gaussian_blur", src, dst);
  const Resolved r = resolve(params, depth_of<T>());
  if (src.empty()) return;
  if constexpr (std::is_same_v<T, u8>) {
    Image<u8> keep = copy_if_aliased(src, dst);
    blur_u8_fixed(src, dst, r, params.border);
  } else {
    std::vector<float> kx, ky;
    for (double v : gaussian_kernel(r.kx, r.sx)) kx.push_back(float(v));
    for (double v : gaussian_kernel(r.ky, r.sy)) ky.push_back(float(v));
    SeparableOptions o;
    o.border = params.border;
    separable_filter<T, T>(src, dst, kx, ky, o);
  }
}

void gaussian_blur_u8_reference(ImageView<const u8> src, ImageView<u8> dst,
                                const GaussianParams& params) {
  check_same_shape("gaussian_blur", src, dst);
  const Resolved r = resolve(params, Depth::U8);
  if (src.empty()) return;
  Image<u8> keep = copy_if_aliased(src, dst);
  blur_u8_fixed_reference(src, dst, r, params.border);
}

template void gaussian_blur<u8>(ImageView<const u8>, ImageView<u8>, const GaussianParams&);
template void gaussian_blur<u16>(ImageView<const u16>, ImageView<u16>, const GaussianParams&);
template void gaussian_blur<s16>(ImageView<const s16>, ImageView<s16>, const GaussianParams&);
template void gaussian_blur<f32>(ImageView<const f32>, ImageView<f32>, const GaussianParams&);

}  // namespace vc::imgproc
