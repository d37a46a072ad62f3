// Remap with f32 maps: positions rounded to 1/32 pixel as cv::remap, then the shared sampler
// (bilinear u8: the SIMD kernel of warp_hwy.cpp first).
#include "vc/imgproc/remap.hpp"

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

// simd = false: the reference (positions by the scalar formula, every pixel by the sampler).
template <class T>
void remap_as(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
              ImageView<const f32> map_y, const RemapOptions& o, bool simd) {
  constexpr std::string_view op = "remap";
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 4);
  detail::check_not_empty(op, map_x, "map_x");
  detail::check_channels(op, map_x, 1, 1, "map_x");
  detail::check_channels(op, map_y, 1, 1, "map_y");
  check_arg(map_x.size() == map_y.size(), op, "map_y", "must have the size of map_x");
  check_arg(dst.size() == map_x.size() && dst.channels() == src.channels(), op, "dst",
            "must have the maps' size and the source's channels");
  check_arg(o.interp != Interpolation::Area, op, "interp", "area is for resize only");
  check_arg(src.data() != dst.data(), op, "dst", "must not be the source (not in place)");
  const detail::SampleParams p{o.interp, o.border, o.border_value};
  const Index w = dst.width();
  const bool nearest = o.interp == Interpolation::Nearest;
  // The SIMD bilinear u8 kernel (warp_hwy.cpp).
  const bool fast = std::is_same_v<T, u8> && simd && o.interp == Interpolation::Linear &&
                    detail::gathers_fit(src.stride_bytes(), src.height(), w);
  const auto border = detail::border_bytes(o.border_value);
  parallel_rows(dst.height(), w * 4, [&](Index y0, Index y1) {
    std::vector<int> xy(std::size_t(2 * w)), alpha(static_cast<std::size_t>(w));
    std::vector<Index> runs(fast ? std::size_t(w + 2) : 0);
    for (Index y = y0; y < y1; ++y) {
      const f32* mx = map_x.row(y);
      const f32* my = map_y.row(y);
      if constexpr (std::is_same_v<T, u8>) {
        if (fast) {
          // The SIMD kernel, then the pixels near the edges by the sampler.
          const int ch = src.channels();
          u8* d = dst.row(y);
          const Index nruns =
              detail::remap_linear_u8_row(detail::linear_source(src, o.border, border.data()), mx,
                                          my, w, {d, xy.data(), alpha.data(), runs.data()});
          for (Index r = 0; r < nruns; ++r) {
            const Index x = runs[std::size_t(2 * r)], e = runs[std::size_t(2 * r + 1)];
            detail::sample_row(src, d + x * ch, xy.data() + 2 * x, alpha.data() + x, e - x, p);
          }
          continue;
        }
      }
      for (Index x = 0; x < w; ++x) {
        // NaN positions land far outside (at -32768), as in OpenCV on x86.
        if (nearest) {
          xy[std::size_t(2 * x)] = saturate<s16>(double(detail::remap_round(mx[x])));
          xy[std::size_t(2 * x + 1)] = saturate<s16>(double(detail::remap_round(my[x])));
        } else {
          const int X = detail::remap_round(mx[x] * float(kInterTabSize));
          const int Y = detail::remap_round(my[x] * float(kInterTabSize));
          xy[std::size_t(2 * x)] = saturate<s16>(X >> kInterBits);
          xy[std::size_t(2 * x + 1)] = saturate<s16>(Y >> kInterBits);
          alpha[std::size_t(x)] =
              (Y & (kInterTabSize - 1)) * kInterTabSize + (X & (kInterTabSize - 1));
        }
      }
      detail::sample_row(src, dst.row(y), xy.data(), alpha.data(), w, p);
    }
  });
}

}  // namespace

template <class T>
void remap(ImageView<const T> src, ImageView<T> dst, ImageView<const s16> map_xy,
           ImageView<const u16> map_frac, const RemapOptions& o) {
  constexpr std::string_view op = "remap";
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 4);
  detail::check_not_empty(op, map_xy, "map_xy");
  detail::check_channels(op, map_xy, 2, 2, "map_xy");
  const bool nearest = o.interp == Interpolation::Nearest;
  // Nearest may go without the fractions (then the integer positions are used as they are).
  const bool has_frac = !nearest || !map_frac.empty();
  if (has_frac) {
    detail::check_channels(op, map_frac, 1, 1, "map_frac");
    check_arg(map_frac.size() == map_xy.size(), op, "map_frac", "must have the size of map_xy");
  }
  check_arg(dst.size() == map_xy.size() && dst.channels() == src.channels(), op, "dst",
            "must have the maps' size and the source's channels");
  check_arg(o.interp != Interpolation::Area, op, "interp", "area is for resize only");
  check_arg(src.data() != dst.data(), op, "dst", "must not be the source (not in place)");
  const detail::SampleParams p{o.interp, o.border, o.border_value};
  const Index w = dst.width();
  parallel_rows(dst.height(), w * 4, [&](Index y0, Index y1) {
    std::vector<int> xy(std::size_t(2 * w)), alpha(static_cast<std::size_t>(w));
    for (Index y = y0; y < y1; ++y) {
      const s16* m = map_xy.row(y);
      const u16* f = has_frac ? map_frac.row(y) : nullptr;
      for (Index x = 0; x < w; ++x) {
        const int a = f ? int(f[x] & (kInterTabSize * kInterTabSize - 1)) : 0;
        // Nearest rounds: a fraction of half a pixel or more moves to the next pixel.
        const int dx = nearest ? (a & (kInterTabSize - 1)) >> (kInterBits - 1) : 0;
        const int dy = nearest ? a >> (2 * kInterBits - 1) : 0;
        xy[std::size_t(2 * x)] = m[2 * x] + dx;
        xy[std::size_t(2 * x + 1)] = m[2 * x + 1] + dy;
        alpha[std::size_t(x)] = a;
      }
      detail::sample_row(src, dst.row(y), xy.data(), alpha.data(), w, p);
    }
  });
}

template <class T>
Image<T> remap(ImageView<const T> src, ImageView<const s16> map_xy, ImageView<const u16> map_frac,
               const RemapOptions& o) {
  Image<T> out(map_xy.width(), map_xy.height(), src.channels());
  remap<T>(src, out.view(), map_xy, map_frac, o);
  return out;
}

template <class T>
void remap(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
           ImageView<const f32> map_y, const RemapOptions& o) {
  remap_as<T>(src, dst, map_x, map_y, o, true);
}

namespace detail {
template <class T>
void remap_reference(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
                     ImageView<const f32> map_y, const RemapOptions& o) {
  remap_as<T>(src, dst, map_x, map_y, o, false);
}
}  // namespace detail

template <class T>
Image<T> remap(ImageView<const T> src, ImageView<const f32> map_x, ImageView<const f32> map_y,
               const RemapOptions& o) {
  Image<T> out(map_x.width(), map_x.height(), src.channels());
  remap<T>(src, out.view(), map_x, map_y, o);
  return out;
}

#define VC_INSTANTIATE_REMAP(T)                                                                    \
  template void remap<T>(ImageView<const T>, ImageView<T>, ImageView<const f32>,                   \
                         ImageView<const f32>, const RemapOptions&);                               \
  template Image<T> remap<T>(ImageView<const T>, ImageView<const f32>, ImageView<const f32>,       \
                             const RemapOptions&);                                                 \
  template void detail::remap_reference<T>(ImageView<const T>, ImageView<T>, ImageView<const f32>, \
                                           ImageView<const f32>, const RemapOptions&);             \
  template void remap<T>(ImageView<const T>, ImageView<T>, ImageView<const s16>,                   \
                         ImageView<const u16>, const RemapOptions&);                               \
  template Image<T> remap<T>(ImageView<const T>, ImageView<const s16>, ImageView<const u16>,       \
                             const RemapOptions&);
VC_INSTANTIATE_REMAP(u8)
VC_INSTANTIATE_REMAP(u16)
VC_INSTANTIATE_REMAP(f32)

}  // namespace vc::imgproc
