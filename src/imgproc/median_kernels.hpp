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
// 3 × 3 over two rows at once (integer types): rows[0..4) are the padded source rows
// y - 1 .. y + 2 (as above); out0 = row y, out1 = row y + 1, the same values as two
// median_row_simd calls. Neither output may overlap the rows. stream: streaming stores
// where both rows align (hn::Stream); the caller fences (hwy::FlushStream).
void median3_rows2_simd(const u8* const* rows, u8* out0, u8* out1, Index n, Index step,
                        bool stream);
void median3_rows2_simd(const u16* const* rows, u16* out0, u16* out1, Index n, Index step,
                        bool stream);
void median3_rows2_simd(const s16* const* rows, s16* out0, s16* out1, Index n, Index step,
                        bool stream);
}  // namespace vc::imgproc::detail
