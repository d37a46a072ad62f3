// edge_map: two derivative images, thresholded and OR-ed.
#include "vc/imgproc/edges.hpp"

#include <cmath>

#include "vc/imgproc/gradient.hpp"

namespace vc::imgproc {

template <PixelType T>
Image<u8> edge_map(ImageView<const T> src, EdgeOperator op, double threshold, int ksize) {
  check_arg(std::isfinite(threshold), "edge_map", "threshold", "must be finite");
  Image<f32> gx, gy;
  switch (op) {
    case EdgeOperator::Roberts:
      gx = roberts<f32, T>(src, 1, 0), gy = roberts<f32, T>(src, 0, 1);
      break;
    case EdgeOperator::Prewitt:
      gx = prewitt<f32, T>(src, 1, 0), gy = prewitt<f32, T>(src, 0, 1);
      break;
    case EdgeOperator::Sobel:
      gx = sobel<f32, T>(src, 1, 0, ksize), gy = sobel<f32, T>(src, 0, 1, ksize);
      break;
    case EdgeOperator::Scharr:
      gx = scharr<f32, T>(src, 1, 0), gy = scharr<f32, T>(src, 0, 1);
      break;
  }
  Image<u8> out(src.width(), src.height(), 1);
  const int ch = src.channels();
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) {
      bool edge = false;
      for (int c = 0; c < ch; ++c)
        edge = edge || std::abs(gx.at(x, y, c)) > threshold || std::abs(gy.at(x, y, c)) > threshold;
      out.at(x, y) = edge ? 255 : 0;
    }
  return out;
}

template Image<u8> edge_map<u8>(ImageView<const u8>, EdgeOperator, double, int);
template Image<u8> edge_map<u16>(ImageView<const u16>, EdgeOperator, double, int);
template Image<u8> edge_map<s16>(ImageView<const s16>, EdgeOperator, double, int);
template Image<u8> edge_map<f32>(ImageView<const f32>, EdgeOperator, double, int);

}  // namespace vc::imgproc
