// Affine and perspective warps: OpenCV's fixed-point position arithmetic feeding the shared
// sampler (sampler.hpp).
#include "vc/imgproc/warp.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "checks.hpp"
#include "sampler.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "warp_kernels.hpp"

namespace vc::imgproc {
namespace {

constexpr int kAbBits = 10;  // fixed-point bits of the affine row accumulation
constexpr int kAbScale = 1 << kAbBits;

inline int round_int(double v) {
  return detail::round_to_int(v);
}
inline int clamp_short(int v) {
  return std::clamp(v, -32768, 32767);
}

bool finite(const math::Mat3d& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(m(r, c))) return false;
  return true;
}

template <class T>
void check_warp(std::string_view op, ImageView<const T> src, ImageView<T> dst,
                const WarpOptions& o) {
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 4);
  check_arg(o.interp != Interpolation::Area, op, "interp", "area is for resize only");
  check_arg(!dst.empty() && dst.channels() == src.channels(), op, "dst",
            "must be non-empty with the source's channels");
  check_arg(src.data() != dst.data(), op, "dst", "must not be the source (not in place)");
  for (double v : o.border_value) detail::check_finite(op, "border_value", v);
}

detail::SampleParams params(const WarpOptions& o) {
  return {o.interp, o.border, o.border_value};
}

// simd = false: the reference (positions by the scalar loop, every pixel by the sampler).
template <class T>
void warp_affine_as(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                    const WarpOptions& o, bool simd) {
  check_warp("warp_affine", src, dst, o);
  check_arg(finite(m), "warp_affine", "m", "must be finite");
  double a[6] = {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2)};
  const double det = a[0] * a[4] - a[1] * a[3];
  check_arg(det != 0 && std::isfinite(1.0 / det), "warp_affine", "m", "matrix is singular");
  if (!o.inverse_map) {
    // The 2 × 2 inverse and the translation that goes with it.
    const double d = 1.0 / det;
    const double a11 = a[4] * d, a22 = a[0] * d;
    a[0] = a11;
    a[1] *= -d;
    a[3] *= -d;
    a[4] = a22;
    const double b1 = -a[0] * a[2] - a[1] * a[5];
    const double b2 = -a[3] * a[2] - a[4] * a[5];
    a[2] = b1;
    a[5] = b2;
  }
  const Index w = dst.width();
  const bool nearest = o.interp == Interpolation::Nearest;
  const int round_delta = nearest ? kAbScale / 2 : kAbScale / kInterTabSize / 2;
  const int shift = nearest ? kAbBits : kAbBits - kInterBits;
  std::vector<int> adelta(static_cast<std::size_t>(w)), bdelta(static_cast<std::size_t>(w));
  for (Index x = 0; x < w; ++x) {
    adelta[std::size_t(x)] = round_int(a[0] * double(x) * kAbScale);
    bdelta[std::size_t(x)] = round_int(a[3] * double(x) * kAbScale);
  }
  const auto p = params(o);
  // The SIMD row kernel (warp_hwy.cpp) for bilinear u8.
  const bool fast = std::is_same_v<T, u8> && simd && o.interp == Interpolation::Linear &&
                    detail::gathers_fit(src.stride_bytes(), src.height(), w);
  const auto border = detail::border_bytes(o.border_value);
  parallel_rows(dst.height(), w * 4, [&](Index y0, Index y1) {
    std::vector<int> xy(std::size_t(2 * w)), alpha(static_cast<std::size_t>(w));
    std::vector<Index> runs(fast ? std::size_t(w + 2) : 0);
    for (Index y = y0; y < y1; ++y) {
      const int X0 = round_int((a[1] * double(y) + a[2]) * kAbScale) + round_delta;
      const int Y0 = round_int((a[4] * double(y) + a[5]) * kAbScale) + round_delta;
      if constexpr (std::is_same_v<T, u8>) {
        if (fast) {
          T* d = dst.row(y);
          const int ch = src.channels();
          const Index nruns = detail::warp_affine_linear_u8_row(
              detail::linear_source(src, o.border, border.data()), X0, Y0, shift, adelta.data(),
              bdelta.data(), w, {d, xy.data(), alpha.data(), runs.data()});
          // The pixels near the edges, by the sampler.
          for (Index r = 0; r < nruns; ++r) {
            const Index x = runs[std::size_t(2 * r)], e = runs[std::size_t(2 * r + 1)];
            detail::sample_row(src, d + x * ch, xy.data() + 2 * x, alpha.data() + x, e - x, p);
          }
          continue;
        }
      }
      for (Index x = 0; x < w; ++x) {
        // Wrapping int addition as OpenCV's (only reached for positions ~2^21 px away).
        const int X = int(unsigned(X0) + unsigned(adelta[std::size_t(x)])) >> shift;
        const int Y = int(unsigned(Y0) + unsigned(bdelta[std::size_t(x)])) >> shift;
        if (nearest) {
          xy[std::size_t(2 * x)] = clamp_short(X);
          xy[std::size_t(2 * x + 1)] = clamp_short(Y);
        } else {
          xy[std::size_t(2 * x)] = clamp_short(X >> kInterBits);
          xy[std::size_t(2 * x + 1)] = clamp_short(Y >> kInterBits);
          alpha[std::size_t(x)] =
              (Y & (kInterTabSize - 1)) * kInterTabSize + (X & (kInterTabSize - 1));
        }
      }
      detail::sample_row(src, dst.row(y), xy.data(), alpha.data(), w, p);
    }
  });
}

// simd = false: the reference (every pixel's position by the scalar formula and sampler).
template <class T>
void warp_perspective_as(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                         const WarpOptions& o, bool simd) {
  check_warp("warp_perspective", src, dst, o);
  check_arg(finite(m), "warp_perspective", "m", "must be finite");
  check_arg(!math::is_singular(m), "warp_perspective", "m", "matrix is singular");
  const math::Mat3d inv = o.inverse_map ? m : math::inverse(m);
  double M[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M[r * 3 + c] = inv(r, c);
  const Index w = dst.width(), h = dst.height();
  // OpenCV's blocks: positions are computed from each block's first column.
  constexpr Index kBlock = 32;
  const Index bh0 = std::min(kBlock / 2, h);
  const Index bw0 = std::min(kBlock * kBlock / bh0, w);
  const bool nearest = o.interp == Interpolation::Nearest;
  const auto p = params(o);
  const bool fast = std::is_same_v<T, u8> && simd && o.interp == Interpolation::Linear &&
                    detail::gathers_fit(src.stride_bytes(), src.height(), w);
  const auto border = detail::border_bytes(o.border_value);
  parallel_rows(h, w * 4, [&](Index y0, Index y1) {
    std::vector<int> xy(std::size_t(2 * w)), alpha(static_cast<std::size_t>(w));
    std::vector<Index> runs(fast ? std::size_t(bw0 + 2) : 0);
    for (Index y = y0; y < y1; ++y) {
      for (Index xb = 0; xb < w; xb += bw0) {
        const Index bw = std::min(bw0, w - xb);
        const detail::PerspectiveBlock b{M[0] * double(xb) + M[1] * double(y) + M[2],
                                         M[3] * double(xb) + M[4] * double(y) + M[5],
                                         M[6] * double(xb) + M[7] * double(y) + M[8],
                                         M[0],
                                         M[3],
                                         M[6]};
        if constexpr (std::is_same_v<T, u8>) {
          if (fast) {
            // The block by the SIMD kernel, the pixels near the edges by the sampler.
            const int ch = src.channels();
            u8* d = dst.row(y) + xb * ch;
            int* bxy = xy.data() + 2 * xb;
            int* balpha = alpha.data() + xb;
            const Index nruns = detail::warp_perspective_linear_u8_row(
                detail::linear_source(src, o.border, border.data()), b, bw,
                {d, bxy, balpha, runs.data()});
            for (Index r = 0; r < nruns; ++r) {
              const Index x = runs[std::size_t(2 * r)], e = runs[std::size_t(2 * r + 1)];
              detail::sample_row(src, d + x * ch, bxy + 2 * x, balpha + x, e - x, p);
            }
            continue;
          }
        }
        for (Index x1 = 0; x1 < bw; ++x1) {
          const std::size_t x = std::size_t(xb + x1);
          int X, Y;
          detail::perspective_position(b, x1, nearest ? 1.0 : double(kInterTabSize), X, Y);
          if (nearest) {
            xy[2 * x] = clamp_short(X);
            xy[2 * x + 1] = clamp_short(Y);
          } else {
            xy[2 * x] = clamp_short(X >> kInterBits);
            xy[2 * x + 1] = clamp_short(Y >> kInterBits);
            alpha[x] = (Y & (kInterTabSize - 1)) * kInterTabSize + (X & (kInterTabSize - 1));
          }
        }
      }
      if (!fast) detail::sample_row(src, dst.row(y), xy.data(), alpha.data(), w, p);
    }
  });
}

}  // namespace

template <class T>
void warp_affine(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                 const WarpOptions& o) {
  warp_affine_as<T>(src, dst, m, o, true);
}
template <class T>
void warp_perspective(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                      const WarpOptions& o) {
  warp_perspective_as<T>(src, dst, m, o, true);
}

namespace detail {
template <class T>
void warp_affine_reference(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                           const WarpOptions& o) {
  warp_affine_as<T>(src, dst, m, o, false);
}
template <class T>
void warp_perspective_reference(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                                const WarpOptions& o) {
  warp_perspective_as<T>(src, dst, m, o, false);
}
}  // namespace detail

template <class T>
Image<T> warp_affine(ImageView<const T> src, const math::Mat3d& m, const WarpOptions& o) {
  const Size2 s = o.size.width > 0 ? o.size : src.size();
  check_arg(s.width > 0 && s.height > 0, "warp_affine", "size", "must be positive");
  Image<T> out(s.width, s.height, src.channels());
  warp_affine<T>(src, out.view(), m, o);
  return out;
}
template <class T>
Image<T> warp_perspective(ImageView<const T> src, const math::Mat3d& m, const WarpOptions& o) {
  const Size2 s = o.size.width > 0 ? o.size : src.size();
  check_arg(s.width > 0 && s.height > 0, "warp_perspective", "size", "must be positive");
  Image<T> out(s.width, s.height, src.channels());
  warp_perspective<T>(src, out.view(), m, o);
  return out;
}

#define VC_INSTANTIATE_WARP(T)                                                                  \
  template void warp_affine<T>(ImageView<const T>, ImageView<T>, const math::Mat3d&,            \
                               const WarpOptions&);                                             \
  template Image<T> warp_affine<T>(ImageView<const T>, const math::Mat3d&, const WarpOptions&); \
  template void warp_perspective<T>(ImageView<const T>, ImageView<T>, const math::Mat3d&,       \
                                    const WarpOptions&);                                        \
  template Image<T> warp_perspective<T>(ImageView<const T>, const math::Mat3d&,                 \
                                        const WarpOptions&);                                    \
  template void detail::warp_affine_reference<T>(ImageView<const T>, ImageView<T>,              \
                                                 const math::Mat3d&, const WarpOptions&);       \
  template void detail::warp_perspective_reference<T>(ImageView<const T>, ImageView<T>,         \
                                                      const math::Mat3d&, const WarpOptions&);
VC_INSTANTIATE_WARP(u8)
VC_INSTANTIATE_WARP(u16)
VC_INSTANTIATE_WARP(f32)

}  // namespace vc::imgproc
