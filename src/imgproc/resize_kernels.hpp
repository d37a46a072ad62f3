#pragma once
// Row kernels of resize with SIMD paths (resize_hwy.cpp). Private to vc::imgproc.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The exact 2 × 2 area average of u8 rows a and b (2 × dw pixels of ch channels each) into
// dw pixels: d = (a0 + a1 + b0 + b1 + 2) >> 2 per channel, as cv::resize's INTER_AREA (and
// INTER_LINEAR at exactly half size) rounds it. ch in 1..4.
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch);

}  // namespace vc::imgproc::detail
