#pragma once
// Integral images (summed-area tables, Crow 1984; Viola & Jones 2001), as cv::integral:
//     S(x, y, c) = Σ_{y' < y} Σ_{x' < x} src(x', y', c),   0 ≤ x ≤ width, 0 ≤ y ≤ height
// so S has a zero first row and column and (width + 1) × (height + 1) entries per channel, and
// the sum over any rectangle is four look-ups: window_sum(). A is the sum type: std::int32_t
// (cv's CV_32S default for 8-bit input; the caller makes sure it cannot overflow), std::int64_t
// or double. integral_squared sums src² in double (cv's sqsum, CV_64F).

#include <cstdint>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <class A>
struct SumTable {
  Index width = 0;   // source width + 1
  Index height = 0;  // source height + 1
  int channels = 1;
  std::vector<A> data;  // row-major, channels interleaved

  A at(Index x, Index y, int c = 0) const {
    return data[std::size_t((y * width + x) * channels + c)];
  }
  // Sum over the w × h rectangle with top-left (x, y) of the source.
  A window_sum(Index x, Index y, Index w, Index h, int c = 0) const {
    return at(x + w, y + h, c) - at(x, y + h, c) - at(x + w, y, c) + at(x, y, c);
  }
};

template <class A, PixelType T>
SumTable<A> integral(ImageView<const T> src);
template <PixelType T>
SumTable<double> integral_squared(ImageView<const T> src);

}  // namespace vc::imgproc
