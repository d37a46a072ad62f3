// in_range: the per-channel box test of cv::inRange.
#include "vc/imgproc/in_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "checks.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

namespace {

// The bounds of one channel in the pixel type's own arithmetic. Integer types compare
// v - lo <= hi - lo in the unsigned type of the same width: one compare per element, which
// the compiler vectorises, and exactly lo <= v <= hi when lo <= hi.
template <class T>
struct Unsigned {
  using type = T;
};
template <class T>
requires std::is_integral_v<T>
struct Unsigned<T> {
  using type = std::make_unsigned_t<T>;
};

template <class T>
struct Box {
  using U = typename Unsigned<T>::type;
  T lo{}, hi{};
  U span{};  // hi - lo, for the integer test
  bool empty = false;
  bool contains(T v) const {
    if constexpr (std::is_integral_v<T>)
      return U(U(v) - U(lo)) <= span;
    else
      return v >= lo && v <= hi;
  }
};

template <class T>
Box<T> make_box(double lower, double upper) {
  Box<T> b;
  if constexpr (std::is_integral_v<T>) {
    // saturate_cast<int>: to nearest, ties to even; then compare against the type's range.
    const double lo = std::nearbyint(lower), hi = std::nearbyint(upper);
    constexpr double tmin = double(std::numeric_limits<T>::min());
    constexpr double tmax = double(std::numeric_limits<T>::max());
    if (lo > hi || lo > tmax || hi < tmin) {
      b.empty = true;
      return b;
    }
    const T l = T(std::max(lo, tmin)), h = T(std::min(hi, tmax));
    b.lo = l;
    b.hi = h;
    b.span = typename Box<T>::U(typename Box<T>::U(h) - typename Box<T>::U(l));
  } else {
    const float lo = float(lower), hi = float(upper);
    if (!(lo <= hi)) {
      b.empty = true;
      return b;
    }
    b.lo = lo;
    b.hi = hi;
  }
  return b;
}

template <class T, int kCh>
void in_range_rows(ImageView<const T> src, ImageView<u8> dst, const Box<T>* box, Index y0,
                   Index y1) {
  const Index w = src.width();
  for (Index y = y0; y < y1; ++y) {
    const T* s = src.row(y);
    u8* d = dst.row(y);
    for (Index x = 0; x < w; ++x) {
      bool in = true;
      for (int c = 0; c < kCh; ++c) in &= box[c].contains(s[x * kCh + c]);
      d[x] = in ? 255 : 0;
    }
  }
}

}  // namespace

template <PixelType T>
void in_range(ImageView<const T> src, ImageView<u8> dst, std::span<const double> lower,
              std::span<const double> upper) {
  const char* op = "in_range";
  detail::check_not_empty(op, src);
  detail::check_dst(op, src, dst, 1);
  const int ch = src.channels();
  check_arg(lower.size() == 1 || int(lower.size()) == ch, op, "lower",
            "needs one bound or one per channel");
  check_arg(upper.size() == 1 || int(upper.size()) == ch, op, "upper",
            "needs one bound or one per channel");
  Box<T> box[4];
  bool empty = false;
  for (int c = 0; c < ch; ++c) {
    const double lo = lower[lower.size() == 1 ? 0 : std::size_t(c)];
    const double hi = upper[upper.size() == 1 ? 0 : std::size_t(c)];
    if constexpr (std::is_integral_v<T>) {
      check_arg(std::isfinite(lo), op, "lower", "must be finite");
      check_arg(std::isfinite(hi), op, "upper", "must be finite");
    } else {
      check_arg(!std::isnan(lo), op, "lower", "must not be NaN");
      check_arg(!std::isnan(hi), op, "upper", "must not be NaN");
    }
    box[c] = make_box<T>(lo, hi);
    empty |= box[c].empty;
  }
  parallel_rows(src.height(), src.width() * ch, [&](Index y0, Index y1) {
    if (empty) {
      for (Index y = y0; y < y1; ++y) std::fill(dst.row(y), dst.row(y) + dst.width(), u8(0));
      return;
    }
    switch (ch) {
      case 1:
        in_range_rows<T, 1>(src, dst, box, y0, y1);
        break;
      case 2:
        in_range_rows<T, 2>(src, dst, box, y0, y1);
        break;
      case 3:
        in_range_rows<T, 3>(src, dst, box, y0, y1);
        break;
      default:
        in_range_rows<T, 4>(src, dst, box, y0, y1);
        break;
    }
  });
}

template <PixelType T>
Image<u8> in_range(ImageView<const T> src, std::span<const double> lower,
                   std::span<const double> upper) {
  detail::check_not_empty("in_range", src);
  Image<u8> out(src.width(), src.height(), 1);
  in_range<T>(src, out.view(), lower, upper);
  return out;
}

#define VC_IN_RANGE(T)                                                                  \
  template void in_range<T>(ImageView<const T>, ImageView<u8>, std::span<const double>, \
                            std::span<const double>);                                   \
  template Image<u8> in_range<T>(ImageView<const T>, std::span<const double>,           \
                                 std::span<const double>);
VC_IN_RANGE(u8)
VC_IN_RANGE(u16)
VC_IN_RANGE(s16)
VC_IN_RANGE(f32)

}  // namespace vc::imgproc
