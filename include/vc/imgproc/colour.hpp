#pragma once
// Colour-space conversions, RGB order throughout (OpenCV's cvtColor takes BGR; the same
// numbers come out here for the channels in RGB order). Every conversion reads 3-channel
// RGB or 4-channel RGBA (alpha ignored) and writes 3 channels, or 1 for grey.
//
// Value ranges, as cv::cvtColor gives them:
//   space  u8                                      f32 (RGB in [0, 1])
//   Grey   Y = 0.299 R + 0.587 G + 0.114 B (BT.601) same
//   Hsv    H/2 in 0..180, S, V in 0..255            H in 0..360, S, V in 0..1
//   Hls    H/2 in 0..180, L, S in 0..255            H in 0..360, L, S in 0..1
//   YCrCb  Y, Cr = (R-Y)0.713+128, Cb = (B-Y)0.564+128   same with 0.5 for 128
//   Xyz    sRGB primaries, D65, linear RGB (no gamma), clipped to 0..255   unclipped
//   Lab    L×255/100, a+128, b+128 (sRGB gamma, D65)       L 0..100, a, b about -127..127
// u16 is supported for Grey, YCrCb and Xyz (the same integer arithmetic as u8, 128 read as
// 32768); Hsv, Hls and Lab take u8 or f32 (Unsupported otherwise).
//
// Integer arithmetic reproduces cvtColor's: grey and YCrCb in 14-bit fixed point
// (round(c × 2^14) coefficients, +2^13 then >> 14), XYZ in 12-bit, RGB→HSV u8 with 12-bit
// reciprocal tables; HLS u8 and all inverse conversions go through float as OpenCV does.
// Lab u8 is computed exactly from the definition (CIE 1976, sRGB IEC 61966-2-1) and
// rounded; OpenCV approximates it with interpolated tables, see the tests.

#include <optional>
#include <string_view>

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class ColourSpace { Rgb, Grey, Hsv, Hls, YCrCb, Lab, Xyz };
std::string_view to_string(ColourSpace s);
// "rgb", "grey"/"gray", "hsv", "hls", "ycrcb", "lab", "xyz".
std::optional<ColourSpace> parse_colour_space(std::string_view name);

// Converts src from space `from` to space `to`; one of them must be Rgb (convert in two steps
// otherwise), or from == to (a copy). dst must have src's size and the target's channel
// count (1 for Grey, 3 otherwise); not in place. From Grey, src must have 1 channel; from
// Rgb, 3 or 4; from the others, 3.
template <class T>
void convert_colour(ImageView<const T> src, ImageView<T> dst, ColourSpace from, ColourSpace to);
template <class T>
Image<T> convert_colour(ImageView<const T> src, ColourSpace from, ColourSpace to);

// Shorthands: RGB(A) -> grey and grey -> RGB (the value copied to all three).
template <class T>
Image<T> rgb_to_grey(ImageView<const T> src);
template <class T>
Image<T> grey_to_rgb(ImageView<const T> src);

// The scalar reference (one pixel at a time, one thread) of convert_colour.
template <class T>
void convert_colour_reference(ImageView<const T> src, ImageView<T> dst, ColourSpace from,
                              ColourSpace to);

}  // namespace vc::imgproc
