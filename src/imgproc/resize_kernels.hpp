#pragma once
// Row kernels of resize with SIMD paths (resize_hwy.cpp). Private to vc::imgproc.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The exact 2 × 2 area average of u8 rows a and b (2 × dw pixels of ch channels each) into
// dw pixels: d = (a0 + a1 + b0 + b1 + 2) >> 2 per channel, as cv::resize's INTER_AREA (and
// INTER_LINEAR at exactly half size) rounds it. ch in 1..4.
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch);

// The horizontal pass of one-channel u8 with 2 or 4 taps over outputs [d0, d1):
// out[d] = sum over t of s[x0[d] + t] × w[t][d] (weights planar, one array per tap).
// Requires 0 <= x0[d] and x0[d] + 4 <= the row's length for every d in the range.
void horizontal_u8_c1_row(const u8* s, const int32_t* x0, const int32_t* const* w, int taps,
                          Index d0, Index d1, int32_t* out);

// The 2-tap vertical pass of u8 resize from 11-bit horizontal sums r0, r1 and 11-bit
// weights b0, b1 (cv::resize's bit-exact INTER_LINEAR): n values of
// clamp((((r0 >> 4) b0 >> 16) + ((r1 >> 4) b1 >> 16) + 2) >> 2, 0, 255).
void vertical2_u8_row(const int* r0, const int* r1, int b0, int b1, Index n, u8* d);
// The 4-tap (cubic) vertical pass in float as OpenCV's vector code sums it: n values of
// saturate(float(r0) f0 + (float(r1) f1 + (float(r2) f2 + float(r3) f3))), rounded to
// nearest even. The caller passes the columns OpenCV's vector loop covers.
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d);

}  // namespace vc::imgproc::detail
