#pragma once
// Row kernels of the u8 and u16 table look-ups, in lut_hwy.cpp for every Highway target, chosen at
// run time. Private to vc::imgproc. The scalar reference is apply_lut_reference (lut.cpp).
// A kernel sees n contiguous bytes; s and d may be the same buffer (in place).
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// d[i] = table[s[i]], table of 256 entries. stream: write by streaming stores where the
// target has the vector look-up, unfenced (for_each_span_streamed, point_rows.hpp); the same
// results.
void lut_u8_row(const u8* s, u8* d, Index n, const u8* table, bool stream);

// d[i] = tables[c * 256 + s[i]] with c = i mod ch, ch in 2..4: one 256-entry table per
// channel, planar; the row starts at channel 0.
void lut_u8_channels_row(const u8* s, u8* d, Index n, const u8* tables, int ch);

// d[i] = table[s[i]], table of 65536 entries. prefetch: request the source ahead (for
// images larger than the cache); the same results.
void lut_u16_row(const u16* s, u16* d, Index n, const u16* table, bool prefetch);

// Whether the chosen target looks bytes up as vectors (AVX-512 VBMI): then a u8 point
// operation is fastest as its table, whatever the operation's own arithmetic.
bool lut_u8_is_vector();

}  // namespace vc::imgproc::detail
