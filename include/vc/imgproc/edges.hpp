#pragma once
// The course's way of finding all edges: compute the horizontal and vertical edge maps (the x
// and y derivatives of an operator), threshold each by magnitude, combine with OR:
//   edge(x, y) = 255 if |gx(x, y)| > threshold or |gy(x, y)| > threshold, else 0.
// A higher threshold keeps only the stronger edges. Operators: Roberts (2×2), Prewitt, Sobel
// (any aperture), Scharr — derivatives in f32 of the grey (per channel: the maximum) values.

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class EdgeOperator { Roberts, Prewitt, Sobel, Scharr };

template <PixelType T>
Image<u8> edge_map(ImageView<const T> src, EdgeOperator op, double threshold, int ksize = 3);

}  // namespace vc::imgproc
