#pragma once
// Row kernels of resize with SIMD paths (resize_hwy.cpp). Private to vc::imgproc. Each
// equals the scalar loop it replaces in resize_separable.cpp / resize_area.cpp, bit for bit.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The exact 2 × 2 area average of u8 rows a and b (2 × dw pixels of ch channels each) into
// dw pixels: d = (a0 + a1 + b0 + b1 + 2) >> 2 per channel, as cv::resize's INTER_AREA (and
// INTER_LINEAR at exactly half size) rounds it. ch in 1..4.
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch);

// The horizontal pass of u8 with `taps` (2, 4 or 8) taps and ch channels (1..4) over the
// blocks of a row, output element j being channel j % ch of output pixel j / ch:
// sum_j = sum over t of s[off[j] + t ch] × w[t n + j] (weights planar, n elements a row).
// taps 2 stores out16[j] = sum >> 4, the others out32[j] = sum. Elements
// [lo, lo + 8 blocks) are covered, block b as two halves of 4 elements: when bit h of
// ok[b] is set, half h loads the 16 bytes at base[2 b + h] + 2 p ch for each pair of taps
// p, picks each element's two tap bytes by the byte shuffle masks[32 b + 16 h ..] (u16
// lanes: byte index, 0x80) and multiplies them pairwise by wpairs[(b taps/2 + p) 16 + 8 h ..]
// (int16); otherwise its elements are summed one by one.
struct HorizontalPlan {
  int taps = 2, ch = 1;
  Index n = 0, lo = 0, blocks = 0;
  const int32_t* off = nullptr;
  const int32_t* w = nullptr;
  const int32_t* base = nullptr;
  const u8* masks = nullptr;
  const int16_t* wpairs = nullptr;
  const u8* ok = nullptr;
};
void horizontal_u8_blocks(const u8* s, const HorizontalPlan& plan, int32_t* out32, int16_t* out16);

// The float horizontal pass of 1-, 3- or 4-channel pixels [d0, d1) with k taps (2, 4, 8):
// out[d ch + c] = s[x0 ch + c] w[d k] + s[(x0 + 1) ch + c] w[d k + 1] + ... from the left,
// x0 = start[d]: all channels of a pixel in one vector (3, 4), or four pixels a vector (1).
// The caller keeps every tap (and for 3 channels the 4 values loaded from it) inside the
// row; out has room for one value after the last pixel.
void horizontal_float_pixels(const u16* s, int ch, int k, const Index* start, const float* w,
                             Index d0, Index d1, float* out);
void horizontal_float_pixels(const f32* s, int ch, int k, const Index* start, const float* w,
                             Index d0, Index d1, float* out);

// The 2-tap vertical pass from horizontal sums already shifted right by 4 (int16):
// n values of clamp((((r0 b0) >> 16) + ((r1 b1) >> 16) + 2) >> 2, 0, 255).
void vertical2_s16_u8_row(const int16_t* r0, const int16_t* r1, int b0, int b1, Index n, u8* d);

// The 4-tap (cubic) vertical pass in float as OpenCV's vector code sums it: n values of
// saturate(float(r0) f0 + (float(r1) f1 + (float(r2) f2 + float(r3) f3))), rounded to
// nearest even. The caller passes the columns OpenCV's vector loop covers.
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d);

// The 8-tap (Lanczos4) u8 vertical pass: n values of
// saturate((sum over t of rows[t] b[t] + 2^21) >> 22), the sums in 32 bits.
void vertical8_i32_u8_row(const int* const* rows, const int* b, Index n, u8* d);

// The vertical pass in float (u16, f32) over k rows: for k = 4, the first n / 8 × 8 values
// are r0 b0 + (r1 b1 + (r2 b2 + r3 b3)) (OpenCV's vector order) and the rest, as for every
// other k, r0 b0 + r1 b1 + ... from the left; then saturate<T> (u16: rounded to nearest
// even, clamped, NaN to 0).
void vertical_float_row(const float* const* rows, const float* b, int k, Index n, u16* d);
void vertical_float_row(const float* const* rows, const float* b, int k, Index n, f32* d);

// Area: sum = first ? beta × buf : sum + beta × buf, over n values.
void area_accumulate_row(const float* buf, float beta, bool first, Index n, float* sum);
// saturate<T>(v) of n values (u8, u16: rounded to nearest even, clamped, NaN to 0).
void store_float_row(const float* v, Index n, u8* d);
void store_float_row(const float* v, Index n, u16* d);
void store_float_row(const float* v, Index n, f32* d);

}  // namespace vc::imgproc::detail
