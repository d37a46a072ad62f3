// EXIF/TIFF orientation (TIFF 6.0 tag 274): which corner the stored first row and column
// are. Turning the image upright is a mirror, a half turn, or a transpose followed by a
// mirror — the same eight transforms as cv::imread's ApplyExifOrientation (flip, transpose +
// flip) and Pillow's ImageOps.exif_transpose. Output pixel (X, Y) of a stored W×H image:
//   1 (X, Y)              2 (W-1-X, Y)          3 (W-1-X, H-1-Y)      4 (X, H-1-Y)
//   5 (Y, X)              6 (Y, H-1-X)          7 (W-1-Y, H-1-X)      8 (W-1-Y, X)
// with the output H×W for 5..8.

#include "orientation.hpp"

#include <algorithm>

#include "vc/core/error.hpp"
#include "vc/io/exif.hpp"

namespace vc::io {
namespace detail {
namespace {

template <class T>
Image<T> transform(const Image<T>& in, int o) {
  const Index w = in.width(), h = in.height();
  const int ch = in.channels();
  const bool swap = o >= 5;
  Image<T> out(swap ? h : w, swap ? w : h, ch);
  for (Index Y = 0; Y < out.height(); ++Y) {
    T* dst = out.row(Y);
    for (Index X = 0; X < out.width(); ++X) {
      Index x = X, y = Y;
      switch (o) {
        case 2:
          x = w - 1 - X;
          break;
        case 3:
          x = w - 1 - X, y = h - 1 - Y;
          break;
        case 4:
          y = h - 1 - Y;
          break;
        case 5:
          x = Y, y = X;
          break;
        case 6:
          x = Y, y = h - 1 - X;
          break;
        case 7:
          x = w - 1 - Y, y = h - 1 - X;
          break;
        case 8:
          x = w - 1 - Y, y = X;
          break;
        default:
          break;
      }
      std::copy_n(in.row(y) + x * ch, ch, dst + X * ch);
    }
  }
  return out;
}

}  // namespace

AnyImage orient_upright(AnyImage image, int orientation) {
  if (orientation < 2 || orientation > 8 || image.empty()) return image;
  return image.visit([&](const auto& img) { return AnyImage(transform(img, orientation)); });
}

}  // namespace detail

AnyImage apply_orientation(AnyImage image, int orientation) {
  check_arg(orientation >= 1 && orientation <= 8, "apply_orientation", "orientation",
            "must be in 1..8, not " + std::to_string(orientation));
  return detail::orient_upright(std::move(image), orientation);
}

}  // namespace vc::io
