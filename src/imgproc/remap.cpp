// Remap with f32 maps: positions rounded to 1/32 pixel as cv::remap, then the shared sampler.
#include "vc/imgproc/remap.hpp"

#include <climits>
#include <cmath>
#include <vector>

#include "checks.hpp"
#include "sampler.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {
namespace {
// cvRound of a float with saturation; NaN -> 0.
inline int round_int(float v) {
  if (!(v == v)) return INT_MIN;  // x86's cvtss2si answer for NaN, which OpenCV inherits
  if (v >= 2147483520.f) return INT_MAX;
  if (v <= -2147483648.f) return INT_MIN;
  return int(std::nearbyint(v));
}
}  // namespace

template <class T>
void remap(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
           ImageView<const f32> map_y, const RemapOptions& o) {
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
  parallel_rows(dst.height(), w * 4, [&](Index y0, Index y1) {
    std::vector<int> xy(std::size_t(2 * w)), alpha(static_cast<std::size_t>(w));
    for (Index y = y0; y < y1; ++y) {
      const f32* mx = map_x.row(y);
      const f32* my = map_y.row(y);
      for (Index x = 0; x < w; ++x) {
        // NaN positions land far outside (at -32768), as in OpenCV on x86.
        if (nearest) {
          xy[std::size_t(2 * x)] = saturate<s16>(double(round_int(mx[x])));
          xy[std::size_t(2 * x + 1)] = saturate<s16>(double(round_int(my[x])));
        } else {
          const int X = round_int(mx[x] * float(kInterTabSize));
          const int Y = round_int(my[x] * float(kInterTabSize));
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

template <class T>
Image<T> remap(ImageView<const T> src, ImageView<const f32> map_x, ImageView<const f32> map_y,
               const RemapOptions& o) {
  Image<T> out(map_x.width(), map_x.height(), src.channels());
  remap<T>(src, out.view(), map_x, map_y, o);
  return out;
}

#define VC_INSTANTIATE_REMAP(T)                                                              \
  template void remap<T>(ImageView<const T>, ImageView<T>, ImageView<const f32>,             \
                         ImageView<const f32>, const RemapOptions&);                         \
  template Image<T> remap<T>(ImageView<const T>, ImageView<const f32>, ImageView<const f32>, \
                             const RemapOptions&);
VC_INSTANTIATE_REMAP(u8)
VC_INSTANTIATE_REMAP(u16)
VC_INSTANTIATE_REMAP(f32)

}  // namespace vc::imgproc
