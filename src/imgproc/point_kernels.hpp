#pragma once
// Row kernels of the point operations and fixed thresholds, with SIMD paths in
// point_hwy.cpp (Highway, dynamic dispatch). Private to vc::imgproc. A kernel sees n
// contiguous elements; src and dst may be the same buffer (in place), so nothing is
// declared restrict. The scalar references are the loops in point_ops.cpp / threshold.cpp.
// stream: write the vectors by streaming stores, unfenced (for_each_span_streamed, point_rows.hpp);
// the results are the same.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// d = 255 - s.
void negate_u8_row(const u8* s, u8* d, Index n, bool stream);
// d = 65535 - s.
void negate_u16_row(const u16* s, u16* d, Index n, bool stream);

// d = clamp(round_half_even(float(s) * gain + bias), 0, 255), the product and the sum each
// rounded to float (no fused multiply-add): the same as scale_add_u8_value. |gain| and
// |bias| at most 1e30, so every intermediate is finite.
void scale_add_u8_row(const u8* s, u8* d, Index n, float gain, float bias);
u8 scale_add_u8_value(u8 v, float gain, float bias);

// The five cv::threshold modes, as ThresholdMode's order: 0 binary, 1 inverse,
// 2 truncate, 3 to-zero, 4 to-zero inverse. For integer types 0 <= t < full scale
// (the caller handles t = -1 and t = full scale, which make the compare constant).
void threshold_u8_row(const u8* s, u8* d, Index n, u8 t, u8 max_value, int mode, bool stream);
void threshold_u16_row(const u16* s, u16* d, Index n, u16 t, u16 max_value, int mode, bool stream);
// f32: v > t as a float compare (NaN is never above); truncate writes max(t, 0).
void threshold_f32_row(const f32* s, f32* d, Index n, f32 t, f32 max_value, int mode, bool stream);

// Per channel minimum and maximum of `rows` rows of n elements (row y at s + y ·
// stride_bytes, any sign), ch channels (1..4, each row starts at channel 0):
// lo[c] = min(lo[c], every element of channel c), hi[c] likewise.
void min_max_rows(const u8* s, Index stride_bytes, Index rows, Index n, int ch, u8* lo, u8* hi);
void min_max_rows(const u16* s, Index stride_bytes, Index rows, Index n, int ch, u16* lo, u16* hi);

// The compare of adaptive_threshold against its local mean m: above = s - m > -delta;
// d = above ? on : 0 (binary) or above ? 0 : on (inverse). Any int delta. d may be m.
void adaptive_compare_u8_row(const u8* s, const u8* m, u8* d, Index n, int delta, bool binary,
                             u8 on);
inline u8 adaptive_compare_u8_value(u8 s, u8 m, int delta, bool binary, u8 on) {
  const bool above = int(s) - int(m) > -delta;
  return above == binary ? on : u8(0);
}

}  // namespace vc::imgproc::detail
