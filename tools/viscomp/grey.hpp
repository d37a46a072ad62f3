#pragma once
// RGB(A) to grey for `viscomp convert --grey`, private to the CLI until vc::imgproc's
// rgb_to_grey is available to it.
#include "vc/core/any_image.hpp"

namespace vc::cli {

// Y = 0.299 R + 0.587 G + 0.114 B (ITU-R BT.601 luma weights), computed as OpenCV's
// cvtColor(RGB2GRAY) does: for u8 and u16 in 14-bit fixed point with the weights
// round(w * 2^14) = 4899, 9617, 1868 (they sum to 2^14) and rounding (+2^13, >> 14); for f32
// in float, R*0.299f + G*0.587f + B*0.114f. Alpha is dropped; 1-channel images are returned
// as they are and 2-channel (grey + alpha) images lose the alpha.
AnyImage to_grey(const AnyImage& image);

}  // namespace vc::cli
