#pragma once
// Interpolation kernels shared by resize, warps and remap.
//   Nearest   the closest sample
//   Linear    bilinear, 2 × 2 taps: weights 1 - t, t
//   Cubic     bicubic, 4 × 4 taps: Keys (1981) cubic convolution with a = -0.75 (OpenCV's)
//   Lanczos4  8 × 8 taps: sinc(t) sinc(t / 4) for |t| < 4, normalised to sum to 1
//   Area      (resize only) the average over the source footprint of each destination pixel
//
// Fixed point, as OpenCV: warps and remap quantise source coordinates to 1/32 pixel
// (kInterBits = 5) and, for u8, use weights in 15-bit fixed point (kRemapCoefBits); resize
// of u8 uses 11-bit weights (kResizeCoefBits).

#include <optional>
#include <string_view>

namespace vc::imgproc {

enum class Interpolation { Nearest, Linear, Cubic, Lanczos4, Area };
std::string_view to_string(Interpolation i);
// "nearest", "linear", "cubic", "lanczos" (or "lanczos4"), "area".
std::optional<Interpolation> parse_interpolation(std::string_view name);

inline constexpr int kInterBits = 5;
inline constexpr int kInterTabSize = 1 << kInterBits;
inline constexpr int kRemapCoefBits = 15;
inline constexpr int kResizeCoefBits = 11;

// The taps of a kernel (1, 2, 4, 8); weights for fraction t in [0, 1) of the tap at offset
// k - (taps / 2 - 1), k = 0 .. taps - 1, written to w[0 .. taps-1] (float, as OpenCV).
int kernel_taps(Interpolation i);
void linear_weights(float t, float* w);
void cubic_weights(float t, float* w);
void lanczos4_weights(float t, float* w);

}  // namespace vc::imgproc
