#include "grey.hpp"

#include <type_traits>

#include "vc/core/parallel.hpp"

namespace vc::cli {

template <PixelType T>
static Image<T> grey_of(const Image<T>& src) {
  const int ch = src.channels();
  Image<T> out(src.width(), src.height(), 1);
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      T* d = out.row(y);
      for (Index x = 0; x < src.width(); ++x, s += ch) {
        if (ch < 3) {
          d[x] = s[0];
        } else if constexpr (std::is_integral_v<T>) {
          constexpr int kShift = 14, kR = 4899, kG = 9617, kB = 1868;
          const std::int64_t v =
              std::int64_t(s[0]) * kR + std::int64_t(s[1]) * kG + std::int64_t(s[2]) * kB;
          d[x] = T((v + (1 << (kShift - 1))) >> kShift);
        } else {
          d[x] = s[0] * 0.299f + s[1] * 0.587f + s[2] * 0.114f;
        }
      }
    }
  });
  return out;
}

AnyImage to_grey(const AnyImage& image) {
  return image.visit([](const auto& img) { return AnyImage(grey_of(img)); });
}

}  // namespace vc::cli
