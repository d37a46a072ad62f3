#pragma once
// Row kernels of resize with SIMD paths (resize_hwy.cpp). Private to vc::imgproc.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The exact 2 × 2 area average of u8 rows a and b (2 × dw pixels of ch channels each) into
// dw pixels: d = (a0 + a1 + b0 + b1 + 2) >> 2 per channel, as cv::resize's INTER_AREA (and
// INTER_LINEAR at exactly half size) rounds it. ch in 1..4.
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch);

// The 2-tap vertical pass of u8 resize from 11-bit horizontal sums r0, r1 and 11-bit
// weights b0, b1 (cv::resize's bit-exact INTER_LINEAR): n values of
// clamp((((r0 >> 4) b0 >> 16) + ((r1 >> 4) b1 >> 16) + 2) >> 2, 0, 255).
void vertical2_u8_row(const int* r0, const int* r1, int b0, int b1, Index n, u8* d);
// The 4-tap (cubic) vertical pass in float as OpenCV's vector code sums it: n values of
// saturate(float(r0) f0 + (float(r1) f1 + (float(r2) f2 + float(r3) f3))), rounded to
// nearest even. The caller passes the columns OpenCV's vector loop covers.
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d);

}  // namespace vc::imgproc::detail
