#pragma once
// SIMD median of k × k windows (k = 3 or 5) over one row (median_hwy.cpp): rows[j] is the
// padded source row y + j - k/2, starting k/2 pixels left of column 0; step = channels;
// out[i] = median over j, t of rows[j][i + t·step], for i in [0, n); out must not
// overlap the rows (the last vector may rewrite outputs it already wrote).
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {
void median_row_simd(const u8* const* rows, u8* out, Index n, Index step, int k);
void median_row_simd(const u16* const* rows, u16* out, Index n, Index step, int k);
void median_row_simd(const s16* const* rows, s16* out, Index n, Index step, int k);
void median_row_simd(const f32* const* rows, f32* out, Index n, Index step, int k);
}  // namespace vc::imgproc::detail
