#pragma once
// Non-maximum suppression along the gradient and hysteresis thresholding: the thinning and
// linking stages of Canny (canny.hpp), usable on their own.
//
// non_maximum_suppression keeps magnitude(x, y) where it is a local maximum across the edge:
// the gradient direction is quantised to 0°, 45°, 90°, 135° by comparing |gy| with
// tan(22.5°)·|gx| and tan(67.5°)·|gx|, and the pixel must be > its neighbour on one side and
// ≥ on the other (so a plateau keeps one pixel, as OpenCV's Canny). Outside the image the
// magnitude counts as 0. Others become 0. One channel.
//
// hysteresis_threshold marks pixels > high as edges, and pixels > low that are 8-connected to
// an edge through pixels > low (Canny 1986). Output 255 / 0.

#include "vc/core/image.hpp"

namespace vc::imgproc {

Image<f32> non_maximum_suppression(ImageView<const f32> magnitude, ImageView<const f32> gx,
                                   ImageView<const f32> gy);

Image<u8> hysteresis_threshold(ImageView<const f32> strength, double low, double high);

}  // namespace vc::imgproc
