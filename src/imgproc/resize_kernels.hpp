#pragma once
// Row kernels of resize with SIMD paths (resize_hwy.cpp). Private to vc::imgproc.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The exact 2 × 2 area average of u8 rows a and b (2 × dw pixels of ch channels each) into
// dw pixels: d = (a0 + a1 + b0 + b1 + 2) >> 2 per channel, as cv::resize's INTER_AREA (and
// INTER_LINEAR at exactly half size) rounds it. ch in 1..4.
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch);

// The horizontal pass of u8 with 2 or 4 taps and ch channels (1..4), output element j being
// channel j % ch of output pixel j / ch: sum_j = sum over t of s[off[j] + t ch] × w[t][j]
// (weights planar, one array per tap). taps 2 stores out16[j] = sum >> 4, taps 4
// out32[j] = sum. The plan covers elements [lo, hi), whose sources lie inside the row with
// 4 (((taps - 1) ch) / 4 + 1) bytes to spare (so 32-bit gathers stay in it), cut from lo
// into `blocks` blocks of 32 / (2 taps) elements: block b loads the 16 bytes at base[b]
// and, when ok[b], picks each element's tap bytes by the byte shuffle masks[32 b ..] (u16
// lanes: byte index, 0x80) and multiplies them pairwise by wpairs[16 b ..] (int16). Blocks
// that are not ok and the elements after the last block are gathered.
struct HorizontalPlan {
  const int32_t* off = nullptr;
  const int32_t* const* w = nullptr;
  Index lo = 0, hi = 0, blocks = 0;
  const int32_t* base = nullptr;
  const u8* masks = nullptr;
  const int16_t* wpairs = nullptr;
  const u8* ok = nullptr;
};
void horizontal_u8_row(const u8* s, const HorizontalPlan& plan, int taps, int ch, int32_t* out32,
                       int16_t* out16);
// The 2-tap vertical pass from horizontal sums already shifted right by 4 (int16):
// n values of clamp((((r0 b0) >> 16) + ((r1 b1) >> 16) + 2) >> 2, 0, 255).
void vertical2_s16_u8_row(const int16_t* r0, const int16_t* r1, int b0, int b1, Index n, u8* d);

// The 4-tap (cubic) vertical pass in float as OpenCV's vector code sums it: n values of
// saturate(float(r0) f0 + (float(r1) f1 + (float(r2) f2 + float(r3) f3))), rounded to
// nearest even. The caller passes the columns OpenCV's vector loop covers.
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d);

}  // namespace vc::imgproc::detail
