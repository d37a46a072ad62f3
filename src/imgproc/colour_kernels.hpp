#pragma once
// Row kernels of the u8 colour conversions with SIMD paths (colour_hwy.cpp). Private to
// vc::imgproc. The fixed-point weights are cvtColor's; colour.cpp's per-pixel references
// use the same constants (checked there by static_assert).
#include <cmath>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// Grey: round((R 9798 + G 19235 + B 3735) / 2^15), 15-bit weights summing to 2^15.
inline constexpr int kGreyR = 9798, kGreyG = 19235, kGreyB = 3735, kGreyBits = 15;
// YCrCb: Y = round((R 4899 + G 9617 + B 1868) / 2^14), Cr = round((R - Y) 11682 / 2^14) + 128,
// Cb = round((B - Y) 9241 / 2^14) + 128, saturated (rounding by adding 2^13 and shifting,
// so halves of negative values round up, as OpenCV).
inline constexpr int kYR = 4899, kYG = 9617, kYB = 1868, kCr = 11682, kCb = 9241, kYBits = 14;

// w pixels of src_channels (3: RGB, 4: RGBA, alpha ignored) into w grey values.
void rgb_to_grey_u8_row(const u8* s, u8* d, Index w, int src_channels);
// w RGB pixels (3 channels) into w YCrCb pixels.
void rgb_to_ycrcb_u8_row(const u8* s, u8* d, Index w);
// w RGB pixels (3 channels) into w HSV pixels, H in 0..179 (OpenCV's u8 HSV).
void rgb_to_hsv_u8_row(const u8* s, u8* d, Index w);

// The constants of the u8 RGB -> Lab row, from colour.cpp (the single source of them):
// the sRGB decoding of each u8 value, the linear RGB -> XYZ matrix (row major) and the
// white point's X and Z.
struct LabConstants {
  const double* linear;  // 256 entries
  double m[9];
  double white_x, white_z;
};
// w pixels of src_channels (3 or 4, alpha ignored) into w Lab pixels: L × 255 / 100,
// a + 128, b + 128, rounded and saturated: colour.cpp's u8 formula, with a SIMD cube root
// (the result is held to the formula's over all 2^24 colours by a test).
void rgb_to_lab_u8_row(const u8* s, u8* d, Index w, int src_channels, const LabConstants& k);

// The reciprocal tables of the u8 HSV conversion, entry i (i in 1..255; 0 gives 0):
// round(255 × 2^12 / i) and round(180 × 2^12 / (6 i)), computed in float as the SIMD
// row does (the same values as the double formula: see colour_hwy.cpp).
inline int hsv_sdiv(int i) {
  return i == 0 ? 0 : int(std::nearbyint(float(255 << 12) / float(i)));
}
inline int hsv_hdiv(int i) {
  return i == 0 ? 0 : int(std::nearbyint(float((180 << 12) / 6) / float(i)));
}

}  // namespace vc::imgproc::detail
